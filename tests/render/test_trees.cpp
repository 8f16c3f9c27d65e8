// Trees on lavapipe (validation on): a tree's crown and trunk land where the
// CPU projects them, in the tone of the palette row "tree" their faces'
// normals pick; its strokes outline only the crown's silhouette; the cull
// pass drops it outside the view and beyond the generalization distance
// (trees are no landmarks).
#include "test_support.hpp"

#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/object_buffer.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

using namespace vedute;

namespace {

constexpr uint32_t W = 320, H = 240;

city::Tree oneTree() {
    city::Tree t;
    t.pos = {0.0f, 0.0f};
    t.height = 12.0f;
    t.crownRadius = 3.5f;
    return t;
}

// The tree as object 0, standing in patch 0 (centred on the tree).
city::CityMesh treeMesh() {
    const city::Tree t = oneTree();
    city::CityMesh m;
    city::meshTrees(std::span<const city::Tree>(&t, 1), 0, 0, m);
    m.patchCentres = {glm::vec3(t.pos, 0.0f)};
    return m;
}

render::Camera treeCamera() {
    render::Camera cam;
    cam.eye = {30.0f, -30.0f, 18.0f};
    cam.target = {0.0f, 0.0f, 7.0f};
    cam.fovYDeg = 30.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 500.0f;
    return cam;
}

render::Style treeStyle() {
    render::Style s = test::testStyle();
    s.light = {250.0f, 35.0f, render::LightSpace::World};
    s.tone = {3, 0.1f, 0.5f};
    s.palette[int(render::PaletteRow::Tree)] = {glm::vec3(0.05f, 0.20f, 0.08f), glm::vec3(0.12f, 0.40f, 0.15f),
                                                 glm::vec3(0.30f, 0.65f, 0.25f)};
    return s;
}

// The nearest triangle the view ray through a pixel's centre hits: its
// normal, whether it is a crown face, and how far inside it the ray passes
// (the smallest barycentric coordinate).
struct Hit {
    glm::vec3 normal;
    bool crown;
    float margin;
};

std::optional<Hit> castRay(const city::CityMesh& m, const render::Camera& cam, uint32_t x, uint32_t y) {
    const glm::mat4 inv = glm::inverse(cam.viewProjection(float(W) / float(H)));
    const glm::vec2 ndc((float(x) + 0.5f) / float(W) * 2.0f - 1.0f, (float(y) + 0.5f) / float(H) * 2.0f - 1.0f);
    glm::vec4 p = inv * glm::vec4(ndc, 0.5f, 1.0f);
    const glm::vec3 o = cam.eye, d = glm::normalize(glm::vec3(p) / p.w - cam.eye);
    std::optional<Hit> best;
    float bestT = INFINITY;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.vertices[m.indices[t]].pos, b = m.vertices[m.indices[t + 1]].pos,
                        c = m.vertices[m.indices[t + 2]].pos;
        const glm::vec3 e1 = b - a, e2 = c - a, q = glm::cross(d, e2);
        const float det = glm::dot(e1, q);
        if (std::abs(det) < 1e-9f) continue;
        const glm::vec3 s = o - a;
        const float u = glm::dot(s, q) / det, v = glm::dot(d, glm::cross(s, e1)) / det;
        const float dist = glm::dot(e2, glm::cross(s, e1)) / det;
        if (u < 0.0f || v < 0.0f || u + v > 1.0f || dist <= 0.0f || dist >= bestT) continue;
        bestT = dist;
        best = Hit{m.vertices[m.indices[t]].normal, t < 60, std::min({u, v, 1.0f - u - v})};
    }
    return best;
}

bool near(const float* px, glm::vec3 want, float tolerance = 2e-3f) {
    return std::abs(px[0] - want.r) < tolerance && std::abs(px[1] - want.g) < tolerance &&
           std::abs(px[2] - want.b) < tolerance;
}

class Trees : public test::GpuTest {};

TEST_F(Trees, CrownAndTrunkLandWhereTheyProjectInTheTreeTones) {
    const city::CityMesh mesh = treeMesh();
    const render::Camera cam = treeCamera();
    const render::Style style = treeStyle();
    const auto img = test::renderMesh(mesh, cam, style, W, H);
    const glm::vec3 L = render::lightDirection(style.light, cam);
    const auto& tones = style.palette[int(render::PaletteRow::Tree)];
    int crownPixels = 0, trunkPixels = 0, skyPixels = 0;
    std::array<int, 3> toneCount{};
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const std::optional<Hit> hit = castRay(mesh, cam, x, y);
            if (!hit) {
                // Off the tree by more than a pixel or two: the sky.
                bool clear = true;
                for (int dy = -2; dy <= 2 && clear; ++dy)
                    for (int dx = -2; dx <= 2 && clear; ++dx)
                        clear = !castRay(mesh, cam, uint32_t(std::clamp(int(x) + dx, 0, int(W) - 1)),
                                         uint32_t(std::clamp(int(y) + dy, 0, int(H) - 1)));
                if (clear) {
                    ASSERT_TRUE(near(img.at(x, y), style.sky)) << "sky at " << x << ", " << y;
                    ++skyPixels;
                }
                continue;
            }
            if (hit->margin < (hit->crown ? 0.08f : 0.2f)) continue;  // too close to a face's border
            const float d = glm::dot(hit->normal, L);
            if (std::abs(d - style.tone.darkBelow) < 0.02f || std::abs(d - style.tone.lightAbove) < 0.02f) continue;
            const int tone = d < style.tone.darkBelow ? 0 : (d < style.tone.lightAbove ? 1 : 2);
            ASSERT_TRUE(near(img.at(x, y), tones[tone]))
                << (hit->crown ? "crown" : "trunk") << " pixel " << x << ", " << y << " tone " << tone << " got "
                << img.at(x, y)[0] << " " << img.at(x, y)[1] << " " << img.at(x, y)[2];
            (hit->crown ? crownPixels : trunkPixels)++;
            ++toneCount[tone];
        }
    EXPECT_GT(crownPixels, 500);
    EXPECT_GT(trunkPixels, 5);
    EXPECT_GT(skyPixels, int(W * H) / 2);
    EXPECT_GE(int(toneCount[0] > 0) + int(toneCount[1] > 0) + int(toneCount[2] > 0), 2) << "facets in several tones";
}

TEST_F(Trees, StrokesOutlineOnlyTheCrownsSilhouette) {
    const city::CityMesh mesh = treeMesh();
    const render::Camera cam = treeCamera();
    render::Style style = treeStyle();
    const auto faces = test::renderMesh(mesh, cam, style, W, H);
    style.edges = render::loadStyle("panorama").edges;
    style.edges.enabled = true;
    style.edges.lod.enabled = false;
    const auto strokes = test::renderMesh(mesh, cam, style, W, H);
    // Pixels where the tree's coverage changes within a few pixels: the outline band.
    std::vector<uint8_t> covered(W * H);
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) covered[y * W + x] = castRay(mesh, cam, x, y).has_value();
    auto inBand = [&](int x, int y) {
        const int r = 6;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                const int u = std::clamp(x + dx, 0, int(W) - 1), v = std::clamp(y + dy, 0, int(H) - 1);
                if (covered[size_t(v) * W + size_t(u)] != covered[size_t(y) * W + size_t(x)]) return true;
            }
        return false;
    };
    int changed = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            if (near(strokes.at(x, y), glm::vec3(faces.at(x, y)[0], faces.at(x, y)[1], faces.at(x, y)[2]), 0.02f)) continue;
            ASSERT_TRUE(inBand(int(x), int(y))) << "a stroke inside the crown or off the tree at " << x << ", " << y;
            ++changed;
        }
    EXPECT_GT(changed, 150) << "the outline is drawn";
}

TEST_F(Trees, CulledOutsideTheView) {
    vk::Context& ctx = test::gpu();
    const city::CityMesh mesh = treeMesh();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, W, H, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    const render::Style style = treeStyle();
    render::Camera cam = treeCamera();
    render::FrameStats seen = renderer.renderOffscreen(target, scene, cam, style);
    ASSERT_TRUE(seen.gpuDriven);
    EXPECT_EQ(seen.cull.faceDraws, 1u);
    EXPECT_EQ(seen.cull.frustumCulled, 0u);
    cam.target = cam.eye + (cam.eye - cam.target);  // looking away
    render::FrameStats away = renderer.renderOffscreen(target, scene, cam, style);
    EXPECT_EQ(away.cull.faceDraws, 0u);
    EXPECT_EQ(away.cull.frustumCulled, 1u);
    const auto img = target.read();
    for (uint32_t y = 0; y < H; y += 4)
        for (uint32_t x = 0; x < W; x += 4) ASSERT_TRUE(near(img.at(x, y), style.sky)) << x << ", " << y;
}

TEST_F(Trees, DroppedBeyondTheGeneralizationDistance) {
    vk::Context& ctx = test::gpu();
    const city::CityMesh mesh = treeMesh();
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const render::Camera cam = treeCamera();
    const float distance = glm::length(cam.eye - mesh.patchCentres[0]);
    render::EdgeLodStyle lod;
    for (float limit : {0.0f, distance + 5.0f, distance - 5.0f}) {
        lod.generalizeDistance = limit;
        const gpu::CullUniforms u = render::cullUniforms(cam, W, H, lod, 1, true);
        ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
        const render::CullCounts counts = pass.counts(0);
        const bool far = limit > 0.0f && distance > limit;
        EXPECT_EQ(counts.faceDraws, far ? 0u : 1u) << "limit " << limit;
        EXPECT_EQ(counts.generalizedAway, far ? 1u : 0u) << "limit " << limit;
        EXPECT_EQ(counts.prismsDrawn, 0u);
    }
}

// A row of ten trees 100 m long: its bounding sphere is much larger than a tree.
city::CityMesh treeRow() {
    std::vector<city::Tree> row(10, oneTree());
    for (size_t i = 0; i < row.size(); ++i) row[i].pos.x = float(i) * 11.0f;
    city::CityMesh m;
    city::meshTrees(row, 0, 0, m);
    m.patchCentres = {glm::vec3(50.0f, 0.0f, 0.0f)};
    return m;
}

TEST_F(Trees, StrokeTiersFollowOneTreesSizeAndTinyTreesAreLeftOut) {
    vk::Context& ctx = test::gpu();
    const city::CityMesh mesh = treeRow();
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const gpu::GpuObject row = render::objectRecords(mesh)[0];
    ASSERT_NE(row.flags & OBJECT_FLAG_TREES, 0u);
    const render::EdgeLodStyle lod;  // full from 60 px, middle from 14 px
    struct Case {
        float distance;
        bool drawn;
        uint32_t tier;
    };
    // A tree (8 m) at the row's nearest point: full strokes close by, none
    // at 400 m (where the row's sphere alone would ask for full strokes),
    // and nothing drawn at all far away.
    for (const Case& k : {Case{100.0f, true, TIER_FULL}, Case{400.0f, true, TIER_CULLED}, Case{6000.0f, false, TIER_CULLED}}) {
        render::Camera cam;
        cam.target = {50.0f, 0.0f, 6.0f};
        cam.eye = cam.target + glm::normalize(glm::vec3(0.0f, -1.0f, 0.4f)) * k.distance;
        cam.fovYDeg = 30.0f;
        cam.nearPlane = 1.0f;
        cam.farPlane = 3.0f * k.distance;
        const gpu::CullUniforms u = render::cullUniforms(cam, W, H, lod, 1, true);
        if (k.tier == TIER_CULLED && k.drawn) {
            ASSERT_GT(2.0f * row.sphere.w * u.pixelsPerMetre / k.distance, lod.fullPx) << "the sphere alone: full strokes";
        }
        ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
        const render::CullCounts counts = pass.counts(0);
        const uint32_t word = pass.objectLod(0)[0];
        EXPECT_EQ(counts.faceDraws, k.drawn ? 1u : 0u) << k.distance << " m";
        EXPECT_EQ(counts.generalizedAway, k.drawn ? 0u : 1u) << k.distance << " m";
        if (k.drawn) {
            EXPECT_EQ(word & OBJECT_LOD_TIER_MASK, k.tier) << k.distance << " m";
        }
        const render::CullResult ref = render::cullObject(row, u);  // the CPU reference agrees
        EXPECT_EQ(ref.visible, k.drawn) << k.distance << " m";
        if (k.drawn) {
            EXPECT_EQ(ref.tier, k.tier) << k.distance << " m";
        }
    }
}

}  // namespace
