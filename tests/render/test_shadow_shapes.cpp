// Ground shadows of shapes other than boxes (lavapipe, validation on),
// against the CPU's geometry: a sloped roof's shadow is the hull of its
// vertices moved along the light, whether the sun stands above the roof's
// pitch (both roof planes lit: the ridge casts nothing) or below it (the
// ridge is on the outline); a tree casts its crown's ellipse and its trunk's
// line, one quad a tree, and its edges are laid out as the shadow pass reads them.
#include "shadow_test_util.hpp"

#include "city/mesh.hpp"
#include "shared_types.h"
#include "vk/pipeline_stats.hpp"

#include <algorithm>
#include <string>

using namespace vedute;

namespace {

using namespace test;

class ShadowShapes : public test::GpuTest {};

// IoU of the shadowed ground pixels and the CPU region `want`, over the
// pixels `skip` leaves (what the object itself covers from above).
template <class Want, class Skip>
double shadowIoU(const Frame& f, const render::Camera& cam, uint32_t W, uint32_t H, float opacity, Want want,
                 Skip skip, size_t& expected) {
    const glm::vec3 lit = rgb(f.img, 1, 1);  // a corner, lit ground (asserted by the caller's layout)
    const glm::vec3 dark = lit * (1.0f - opacity);
    size_t both = 0, either = 0;
    expected = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const glm::vec2 g = groundAt(cam, W, H, float(x), float(y));
            if (skip(g)) continue;
            const bool w = want(g), got = difference(rgb(f.img, int(x), int(y)), dark) < 0.01f;
            both += w && got;
            either += w || got;
            expected += w;
        }
    return either ? double(both) / double(either) : 0.0;
}

TEST_F(ShadowShapes, ASlopedRoofsShadowIsTheHullOfItsVerticesMovedAlongTheLight) {
    const uint32_t W = 240, H = 200;
    const render::Camera cam = topCamera({14, 10}, H, 0.4f);
    for (city::RoofStyle roof : {city::RoofStyle::Gable, city::RoofStyle::Hip, city::RoofStyle::Pyramid})
        for (float elevation : {22.0f, 62.0f}) {  // below and above the roofs' 35 degree pitch
            SCOPED_TRACE(std::string(city::roofStyleName(roof)) + ", elevation " + std::to_string(elevation));
            const city::Building b = test::boxBuilding({0, 0}, {20, 12}, 10.0f, roof);
            const city::CityMesh mesh = boxesOnGround({b});
            std::vector<glm::vec3> vertices;
            for (const city::MeshVertex& v : mesh.vertices)
                if (v.building == 0) vertices.push_back(v.pos);
            // From the south, across the ridge (it runs east-west, along the
            // longer side): under the pitch the north roof plane is unlit and
            // the ridge is on the outline; above it both planes are lit.
            const render::Style style = shadowStyle(render::ShadowType::Hard, 190.0f, elevation);
            const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(style.light, cam));
            const std::vector<glm::vec2> shadow = solidShadow(vertices, off);
            ASSERT_GT(polygonDistance(shadow, groundAt(cam, W, H, 1, 1)), 3.0f) << "the corner is lit";
            size_t expected = 0;
            const double iou = shadowIoU(
                render1(mesh, cam, style, W, H), cam, W, H, style.shadows.opacity,
                [&](glm::vec2 g) { return polygonDistance(shadow, g) < 0.0f; },
                [&](glm::vec2 g) { return inFootprint(b, g); }, expected);
            EXPECT_GT(expected, 400u) << "the shadow is in view";
            EXPECT_GE(iou, 0.95);
        }
}

// One tree at the origin on the ground, as the generator meshes it.
city::CityMesh treeOnGround(const city::Tree& t) {
    city::CityMesh m = boxesOnGround({});
    city::meshTrees(std::vector<city::Tree>{t}, 0, 0, m);
    return m;
}

TEST_F(ShadowShapes, ATreesEdgesAreLaidOutAsTheShadowPassReadsThem) {
    static_assert(city::kTreeEdges == TREE_EDGES);
    const std::vector<city::Tree> trees = {{{3, 4}, 12.0f, 3.5f}, {{-20, 7}, 9.0f, 2.5f}};
    city::CityMesh m;
    city::meshTrees(trees, 0, 0, m);
    ASSERT_EQ(m.edges.size(), trees.size() * TREE_EDGES);
    for (size_t i = 0; i < trees.size(); ++i) {
        const city::MeshEdge& top = m.edges[i * TREE_EDGES];
        const city::MeshEdge& bottom = m.edges[i * TREE_EDGES + TREE_EDGE_BOTTOM];
        EXPECT_NEAR(glm::distance(glm::vec2(top.p0), trees[i].pos), 0.0f, 1e-4f) << "the crown's top";
        EXPECT_NEAR(top.p0.z, trees[i].height, 1e-4f);
        EXPECT_NEAR(glm::distance(glm::vec2(top.p1), trees[i].pos), trees[i].crownRadius, 1e-4f) << "its widest ring";
        EXPECT_NEAR(glm::distance(glm::vec2(bottom.p0), trees[i].pos), 0.0f, 1e-4f) << "the crown's bottom";
        EXPECT_LT(bottom.p0.z, top.p0.z - trees[i].crownRadius);
        float lowest = 1e9f;  // the bottom is the crown's lowest point
        for (size_t k = 0; k < TREE_EDGES; ++k)
            lowest = std::min({lowest, m.edges[i * TREE_EDGES + k].p0.z, m.edges[i * TREE_EDGES + k].p1.z});
        EXPECT_NEAR(bottom.p0.z, lowest, 1e-4f);
    }
}

// Against the tree's own mesh, not the shader's formula: the crown (a
// convex icosahedron) and the trunk (a convex prism) each cast the hull of
// their vertices moved along the light; the ellipse approximates the first.
TEST_F(ShadowShapes, ATreeCastsItsCrownsEllipseAndItsTrunksLine) {
    const uint32_t W = 200, H = 200;
    const city::Tree tree{{0, 0}, 12.0f, 3.5f};
    const city::CityMesh mesh = treeOnGround(tree);
    std::vector<glm::vec3> crown, trunk;
    for (const city::MeshVertex& v : mesh.vertices) {
        if (v.building != 0) continue;  // the ground
        const float fromAxis = glm::distance(glm::vec2(v.pos), tree.pos);
        (std::abs(fromAxis - city::kTreeTrunkRadius) < 0.05f ? trunk : crown).push_back(v.pos);
    }
    ASSERT_EQ(trunk.size(), 12u) << "three walls of four corners";
    const render::Camera cam = topCamera({6, 6}, H, 0.15f);
    const render::Style style = shadowStyle(render::ShadowType::Hard, 225.0f, 45.0f);  // toward the north-east
    const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(style.light, cam));
    const std::vector<glm::vec2> crownShadow = solidShadow(crown, off), trunkShadow = solidShadow(trunk, off);
    auto inShadow = [&](glm::vec2 g) {
        return polygonDistance(crownShadow, g) < 0.0f || polygonDistance(trunkShadow, g) < 0.0f;
    };
    ASSERT_FALSE(inShadow(groundAt(cam, W, H, 1, 1))) << "the corner is lit";
    size_t expected = 0;
    const Frame f = render1(mesh, cam, style, W, H);
    const double iou = shadowIoU(
        f, cam, W, H, style.shadows.opacity, inShadow,
        [&](glm::vec2 g) { return glm::distance(g, tree.pos) < tree.crownRadius + 0.2f; }, expected);
    EXPECT_GT(expected, 1500u) << "the shadow is in view";
    // 0.897 measured: the ellipse passes through the crown's ring vertices, so it
    // also covers what lies outside the facets' chords.
    EXPECT_GE(iou, 0.85) << "an ellipse for a faceted crown";
    if (!f.stats.pipeline.empty()) {  // the device counts: one quad, and the composite's triangle
        EXPECT_LE(vk::passCounts(f.stats.pipeline, "shadows").vertexInvocations, 6u + 3u);
    }
}

// Soft: the tree's penumbra ramps out to lit ground inside its quad, also
// at the far end along the light (the long axis), where a ramp measured by
// the short axis would still be dark at the quad's edge: a hard step.
TEST_F(ShadowShapes, ASoftTreeShadowFadesOutBeforeItsQuadEnds) {
    const uint32_t W = 240, H = 240;
    const city::Tree tree{{0, 0}, 12.0f, 3.5f};
    const render::Camera cam = topCamera({9, 0}, H, 0.12f);
    render::Style style = shadowStyle(render::ShadowType::Soft, 270.0f, 35.0f);  // from the west: shadows east
    style.shadows.softnessDeg = 12.0f;  // a wide penumbra
    const Frame f = render1(treeOnGround(tree), cam, style, W, H);
    const glm::vec3 lit = rgb(f.img, 1, 1);
    // Along the light from the crown's shadow outward (east, the image's x), on the axis.
    const int y = int(std::lround(test::toPixel(cam, glm::vec3(0, 0, 0), W, H).y));
    float darkest = 0.0f, last = 0.0f, biggestStep = 0.0f;
    const int x0 = int(std::lround(test::toPixel(cam, glm::vec3(tree.crownRadius + 1.0f, 0, 0), W, H).x));
    for (int x = x0; x < int(W) - 1; ++x) {
        const float dark = 1.0f - rgb(f.img, x, y).g / lit.g;
        darkest = std::max(darkest, dark);
        if (x > x0) biggestStep = std::max(biggestStep, std::abs(dark - last));
        last = dark;
    }
    EXPECT_GT(darkest, 0.3f) << "the shadow is on the axis";
    EXPECT_LT(last, 0.01f) << "lit again before the view's edge";
    EXPECT_LT(biggestStep, 0.08f) << "no step anywhere along the ramp";
}

}  // namespace
