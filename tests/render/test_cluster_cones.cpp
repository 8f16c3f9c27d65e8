// Normal cones of the culled records (issue 14's back-facing clusters): a
// cone says "faces away" only when every face of its record does, narrow
// cones (a flat roof) can face away, and the synthetic city's closed
// buildings never can (which is why the cull pass has no such test).
#include "test_support.hpp"
#include "test_random.hpp"
#include "small_city.hpp"

#include "city/mesh.hpp"
#include "render/cluster_cones.hpp"
#include "render/object_clusters.hpp"

#include <glm/geometric.hpp>

#include <cmath>

using namespace vedute;

namespace {

// One object of `n` small quads on a grid, each tilted up to `tiltDeg` from
// straight up in a random direction (a rough terrain, or a field of roofs).
city::CityMesh tiltedQuads(uint32_t count, float tiltDeg, test::Rng& rng) {
    city::CityMesh m;
    city::BuildingRange one;
    for (uint32_t q = 0; q < count; ++q) {
        const glm::vec3 c(float(q % 20) * 4.0f, float(q / 20) * 4.0f, 10.0f);
        const float tilt = rng.range(0.0f, tiltDeg) * 0.017453293f, dir = rng.range(0.0f, 6.2831853f);
        const glm::vec3 n(std::sin(tilt) * std::cos(dir), std::sin(tilt) * std::sin(dir), std::cos(tilt));
        const glm::vec3 u = glm::normalize(glm::cross(glm::vec3(0, 1, 0), n)), v = glm::cross(n, u);
        const uint32_t base = uint32_t(m.vertices.size());
        for (const glm::vec2 k : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            m.vertices.push_back({c + u * k.x + v * k.y, n, city::SurfaceClass::Roof, false, 0});
        for (const uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
    one.indexCount = uint32_t(m.indices.size());
    m.buildings.push_back(one);
    m.boundsMin = glm::vec3(-2, -2, 8);
    m.boundsMax = glm::vec3(82, 42, 12);
    return m;
}

// Every face of the record turns away from the eye (the brute-force truth).
bool everyFaceAway(const city::CityMesh& m, const render::ObjectCut& cut, const render::NormalCone& c, glm::vec3 eye) {
    for (uint32_t k = c.firstIndex; k < c.firstIndex + 3 * c.triangles; k += 3) {
        const glm::vec3 a = m.vertices[cut.index(m.indices, k)].pos, b = m.vertices[cut.index(m.indices, k + 1)].pos,
                        d = m.vertices[cut.index(m.indices, k + 2)].pos;
        const glm::vec3 n = glm::cross(b - a, d - a);  // the face's own normal, from its winding
        for (const glm::vec3 p : {a, b, d})
            if (glm::dot(n, eye - p) >= 0.0f) return false;
    }
    return true;
}

}  // namespace

TEST(ClusterCones, AFlatRoofFacesAwayFromBelowOnly) {
    test::Rng rng{3};
    const city::CityMesh m = tiltedQuads(1, 0.0f, rng);
    const render::ObjectCut cut = render::cutObjects(m);
    const std::vector<render::NormalCone> cones = render::recordCones(m, cut);
    ASSERT_EQ(cones.size(), 1u);
    EXPECT_NEAR(cones[0].halfAngle, 0.0f, 1e-3f);
    EXPECT_NEAR(cones[0].axis.z, 1.0f, 1e-5f);
    EXPECT_TRUE(render::coneFacesAway(cones[0], glm::vec3(0, 0, -20)));
    EXPECT_FALSE(render::coneFacesAway(cones[0], glm::vec3(0, 0, 40)));
    EXPECT_FALSE(render::coneFacesAway(cones[0], glm::vec3(0, 0, 9.5f)));  // below, but within its bounding sphere
}

// 1,000 random eyes above and below 400 tilted quads cut into parts: the
// test culls some parts from below, and never one with a face toward the eye.
TEST(ClusterCones, ACulledRecordHasNoFaceTowardTheEye) {
    test::Rng rng{11};
    const city::CityMesh m = tiltedQuads(400, 40.0f, rng);
    const render::ObjectCut cut = render::cutObjects(m);
    const std::vector<render::NormalCone> cones = render::recordCones(m, cut);
    ASSERT_GT(cones.size(), 10u);  // cut into parts of at most 32 triangles
    uint32_t culled = 0;
    for (int e = 0; e < 1000; ++e) {
        const glm::vec3 eye(rng.range(-100.0f, 180.0f), rng.range(-100.0f, 140.0f), rng.range(-200.0f, 200.0f));
        for (const render::NormalCone& c : cones) {
            if (!render::coneFacesAway(c, eye)) continue;
            ++culled;
            ASSERT_TRUE(everyFaceAway(m, cut, c, eye)) << "eye " << eye.x << "," << eye.y << "," << eye.z;
        }
    }
    EXPECT_GT(culled, 1000u);
}

// The generator's buildings are closed shells (walls all round, roof and
// bottom): no cone is narrower than a half-space, so none can face away.
TEST(ClusterCones, TheSyntheticCitysClosedBuildingsNeverFaceAway) {
    const city::CityMesh m = city::meshCity(test::generatedCity(200, 5));
    const render::ObjectCut cut = render::cutObjects(m);
    const std::vector<render::NormalCone> cones = render::recordCones(m, cut);
    ASSERT_GT(cones.size(), 200u);  // buildings and tree groups
    const render::ConeSurvey s = render::surveyCones(m, cones, 50);
    EXPECT_GE(s.medianHalfAngleDeg, 90.0f);
    EXPECT_EQ(s.narrowTriangleShare, 0.0);
    EXPECT_EQ(s.streetCulledShare, 0.0);
    EXPECT_EQ(s.aboveCulledShare, 0.0);
}
