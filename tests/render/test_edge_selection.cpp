// Which edges are drawn for general meshes: creases by dihedral angle,
// silhouettes decided per frame from the two stored face normals, hidden
// edges faint instead of removed.
#include "edge_test_util.hpp"

#include "city/feature_edges.hpp"

#include <cmath>

using namespace vedute;
using test::isMagenta;
using test::projectPx;

namespace {

constexpr float kPi = 3.14159265f;

// A triangle soup (flat faces, own vertices per face) as a CityMesh with
// feature edges computed from it.
city::CityMesh meshFromTriangles(const std::vector<glm::vec3>& tris, float creaseDeg) {
    city::CityMesh m;
    std::vector<glm::vec3> pos;
    std::vector<uint32_t> idx;
    for (size_t t = 0; t + 2 < tris.size(); t += 3) {
        glm::vec3 n = glm::normalize(glm::cross(tris[t + 1] - tris[t], tris[t + 2] - tris[t]));
        for (int k = 0; k < 3; ++k) {
            idx.push_back(uint32_t(m.vertices.size()));
            m.vertices.push_back({tris[t + k], n, city::SurfaceClass::Wall, false, 0});
            pos.push_back(tris[t + k]);
        }
    }
    m.indices = idx;
    city::FeatureEdgeOptions o;
    o.creaseAngleDeg = creaseDeg;
    city::appendFeatureEdges(pos, idx, 0, o, m.edges);
    return m;
}

std::vector<glm::vec3> sphereTriangles(float r, int slices, int stacks) {
    auto at = [&](int i, int j) {
        float th = kPi * float(j) / float(stacks), ph = 2.0f * kPi * float(i) / float(slices);
        return glm::vec3(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    };
    std::vector<glm::vec3> t;
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            glm::vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (j > 0) t.insert(t.end(), {a, d, b});            // outward: counter-clockwise from outside
            if (j < stacks - 1) t.insert(t.end(), {b, d, c});
        }
    return t;
}

std::vector<glm::vec3> cubeTriangles(float h) {
    std::vector<glm::vec3> t;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a)
        for (float sgn : {-1.0f, 1.0f}) {
            glm::vec3 n = axes[a] * sgn, u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
            if (sgn < 0) std::swap(u, v);  // keep counter-clockwise seen from outside
            glm::vec3 c = n * h;
            glm::vec3 p00 = c - u * h - v * h, p10 = c + u * h - v * h, p11 = c + u * h + v * h, p01 = c - u * h + v * h;
            t.insert(t.end(), {p00, p10, p11, p00, p11, p01});
        }
    return t;
}

class EdgeSelection : public test::GpuTest {};

TEST(FeatureEdges, CubeHasTwelveCreasesAndSmoothDiagonals) {
    city::CityMesh m = meshFromTriangles(cubeTriangles(5.0f), 30.0f);
    int creases = 0, smooth = 0, other = 0;
    for (const auto& e : m.edges) {
        if (e.cls == city::EdgeClass::Crease) {
            ++creases;
            EXPECT_NEAR(glm::dot(e.n0, e.n1), 0.0f, 1e-5f);
        } else if (e.cls == city::EdgeClass::Smooth) {
            ++smooth;
        } else {
            ++other;
        }
    }
    EXPECT_EQ(creases, 12);
    EXPECT_EQ(smooth, 6);  // one diagonal per face
    EXPECT_EQ(other, 0);
}

TEST(FeatureEdges, OpenMeshesHaveBoundaryEdges) {
    // One square of two triangles: 4 boundary edges and 1 smooth diagonal.
    std::vector<glm::vec3> t = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    city::CityMesh m = meshFromTriangles(t, 30.0f);
    int boundary = 0;
    for (const auto& e : m.edges) boundary += e.cls == city::EdgeClass::Boundary;
    EXPECT_EQ(boundary, 4);
    EXPECT_EQ(m.edges.size(), 5u);
}

render::Camera cubeCamera() {
    render::Camera cam;
    cam.eye = {22.0f, -13.0f, 17.0f};
    cam.target = {0.0f, 0.0f, 0.0f};
    cam.fovYDeg = 35.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 200.0f;
    return cam;
}

bool frontFacingEdge(const city::MeshEdge& e, glm::vec3 eye) {
    glm::vec3 mid = 0.5f * (e.p0 + e.p1);
    return glm::dot(e.n0, eye - mid) > 0.0f || glm::dot(e.n1, eye - mid) > 0.0f;
}

TEST_F(EdgeSelection, CubeDrawsItsTwelveCreasesAndHiddenOnesOnlyWhenAsked) {
    const uint32_t W = 320, H = 240;
    city::CityMesh m = meshFromTriangles(cubeTriangles(5.0f), 30.0f);
    render::Camera cam = cubeCamera();
    render::Style s = test::exactEdgeStyle(3.0f, "cube");
    s.edges.selectFeatures = true;
    s.edges.creaseAngleDeg = 30.0f;
    auto plain = test::renderMesh(m, cam, s, W, H);
    s.edges.hiddenEnabled = true;
    s.edges.hiddenAlpha = 1.0f;
    s.edges.hiddenDashPx = 0.0f;
    auto withHidden = test::renderMesh(m, cam, s, W, H);
    int creases = 0, visible = 0;
    for (const auto& e : m.edges) {
        glm::vec2 mid = projectPx(cam, 0.5f * (e.p0 + e.p1), W, H);
        if (e.cls != city::EdgeClass::Crease) {
            // Face diagonals are coplanar: never drawn (their midpoint is the face centre).
            EXPECT_FALSE(isMagenta(plain, mid)) << "a smooth diagonal was drawn";
            continue;
        }
        ++creases;
        bool vis = frontFacingEdge(e, cam.eye);
        visible += vis;
        EXPECT_EQ(isMagenta(plain, mid), vis) << "crease drawn iff visible without hidden edges";
        EXPECT_TRUE(isMagenta(withHidden, mid)) << "with hidden edges on, every crease is drawn";
    }
    EXPECT_EQ(creases, 12);
    EXPECT_EQ(visible, 9);
}

TEST_F(EdgeSelection, HiddenEdgesAreFaintAndDashed) {
    const uint32_t W = 320, H = 240;
    city::CityMesh m = meshFromTriangles(cubeTriangles(5.0f), 30.0f);
    render::Camera cam = cubeCamera();
    render::Style s = test::exactEdgeStyle(3.0f, "dash");
    s.edges.selectFeatures = true;
    s.edges.hiddenEnabled = true;
    s.edges.hiddenAlpha = 0.5f;
    s.edges.hiddenDashPx = 8.0f;
    auto img = test::renderMesh(m, cam, s, W, H);
    std::vector<std::pair<glm::vec2, glm::vec2>> visibleSegments;
    for (const auto& e : m.edges)
        if (e.cls == city::EdgeClass::Crease && frontFacingEdge(e, cam.eye))
            visibleSegments.push_back({projectPx(cam, e.p0, W, H), projectPx(cam, e.p1, W, H)});
    int hiddenEdges = 0;
    for (const auto& e : m.edges) {
        if (e.cls != city::EdgeClass::Crease || frontFacingEdge(e, cam.eye)) continue;
        ++hiddenEdges;
        // Along a hidden crease: some samples half-tinted (alpha 0.5 over the face), some gaps.
        int tinted = 0, gaps = 0;
        glm::vec2 a = projectPx(cam, e.p0, W, H), b = projectPx(cam, e.p1, W, H);
        for (int k = 4; k <= 36; ++k) {
            glm::vec2 p = glm::mix(a, b, float(k) / 40.0f);
            bool nearVisible = false;
            for (const auto& v : visibleSegments) nearVisible |= test::distanceToSegment(p, v.first, v.second) < 4.0f;
            if (nearVisible) continue;
            const float* px = img.at(uint32_t(p.x), uint32_t(p.y));
            bool magentaish = px[0] > px[1] + 0.2f && px[2] > px[1] + 0.2f;
            EXPECT_FALSE(isMagenta(img, p)) << "hidden edges must be faint, not full strength";
            (magentaish ? tinted : gaps)++;
        }
        EXPECT_GT(tinted, 5);
        EXPECT_GT(gaps, 5);
    }
    EXPECT_EQ(hiddenEdges, 3);
}

TEST_F(EdgeSelection, SphereShowsOnlyItsSilhouette) {
    const uint32_t W = 300, H = 300;
    const float R = 10.0f, D = 60.0f;
    city::CityMesh m = meshFromTriangles(sphereTriangles(R, 48, 24), 30.0f);
    for (const auto& e : m.edges) ASSERT_EQ(e.cls, city::EdgeClass::Smooth);  // no creases on a fine sphere
    render::Camera cam;
    cam.eye = glm::normalize(glm::vec3(1.0f, -0.7f, 0.5f)) * D;
    cam.target = {0, 0, 0};
    cam.fovYDeg = 30.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 500.0f;
    render::Style s = test::exactEdgeStyle(2.0f, "sphere");
    s.edges.selectFeatures = true;
    s.edges.creaseAngleDeg = 30.0f;
    auto img = test::renderMesh(m, cam, s, W, H);
    // A sphere seen from its centre's direction projects to a circle.
    const float f = 0.5f * float(H) / std::tan(0.5f * cam.fovYDeg * kPi / 180.0f);
    const float rProj = f * std::tan(std::asin(R / D));
    const glm::vec2 c(0.5f * W, 0.5f * H);
    int stroke = 0, sectors[8] = {};
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
            if (!isMagenta(img, p)) continue;
            ++stroke;
            float d = glm::length(p - c);
            EXPECT_NEAR(d, rProj, 3.5f) << "stroke pixel off the silhouette at " << x << "," << y;
            float ang = std::atan2(p.y - c.y, p.x - c.x) + kPi;
            sectors[std::min(7, int(ang / (2.0f * kPi) * 8.0f))]++;
        }
    EXPECT_GT(stroke, int(2.0f * kPi * rProj));  // a closed outline ...
    for (int k = 0; k < 8; ++k) EXPECT_GT(sectors[k], 5) << "sector " << k;  // ... all the way round
}

}  // namespace
