// The cull pass against its CPU reference: the same visible objects and the
// same edge LOD tiers for 1,000 random cameras (half of them with geometry
// LOD: coarse ranges and generalization by projected size); culling never
// changes the picture; landmarks keep their full strokes.
#include "test_support.hpp"
#include "test_random.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/style_file.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/geometry_lod.hpp"
#include "render/object_buffer.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/buffer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

using namespace vedute;

namespace {

using test::Rng;

const city::City& testCity() {
    static city::City c = [] {
        city::GeneratorConfig cfg;
        cfg.buildings = 2000;
        cfg.seed = 21;
        return city::generateCity(cfg);
    }();
    return c;
}

render::Camera randomCamera(Rng& r, const city::City& c) {
    glm::vec2 lo = c.bounds.min, hi = c.bounds.max;
    render::Camera cam;
    cam.orthographic = r.next() < 0.15f;
    cam.eye = {r.range(lo.x - 300, hi.x + 300), r.range(lo.y - 300, hi.y + 300), r.range(2.0f, 900.0f)};
    cam.target = {r.range(lo.x, hi.x), r.range(lo.y, hi.y), r.range(0.0f, 40.0f)};
    if (glm::length(cam.target - cam.eye) < 5.0f) cam.target += glm::vec3(50, 0, 0);
    cam.fovYDeg = r.range(15.0f, 90.0f);
    cam.orthoHeight = r.range(50.0f, 1500.0f);
    cam.nearPlane = cam.orthographic ? -2000.0f : r.range(0.3f, 5.0f);
    cam.farPlane = r.range(500.0f, 4000.0f);
    return cam;
}

class Cull : public test::GpuTest {};

TEST_F(Cull, GpuMatchesTheCpuReferenceOnAThousandRandomCameras) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = city::meshCity(testCity());
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    render::EdgeLodStyle lod;  // defaults: tiers on
    lod.generalizeDistance = 900.0f;  // and far patches generalized
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    Rng rng{12345};
    size_t compared = 0, borderline = 0, visibleTotal = 0, middleTotal = 0;
    size_t coarseTotal = 0, fullRangeTotal = 0, prismTotal = 0;  // with geometry LOD
    vk::Buffer lodCopy(ctx, objects.size() * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "lod copy");
    for (int k = 0; k < 1000; ++k) {
        render::Camera cam = randomCamera(rng, testCity());
        const uint32_t w = 640, h = 360;
        bool deterministic = (k % 2) == 0;  // both compaction modes
        lod.tierByEdge = (k / 2) % 2 == 0;  // both tier modes (per edge: the cull pass's bound)
        gpu::CullUniforms u = render::cullUniforms(cam, w, h, lod, scene.objects().count(), true, deterministic);
        const bool geometryLod = k % 4 >= 2;  // coarse ranges below 30 px, prisms below 80 px
        if (geometryLod) render::setGeometryLod(u, render::GeometryLodStyle{30.0f, 80.0f});
        ctx.submitAndWait([&](VkCommandBuffer cmd) {
            pass.record(cmd, 0, u);
            pass.copyObjectLod(cmd, 0, lodCopy.get());
        });
        lodCopy.invalidate();
        const auto* lodWords = static_cast<const uint32_t*>(lodCopy.mapped());
        render::CullCounts counts = pass.counts(0);
        // The commands themselves (read back for every 25th camera).
        std::vector<uint32_t> drawn;
        const bool checkCommands = k % 25 == 0;
        if (checkCommands) drawn = pass.drawnObjects(0);
        // The index range of each face command (geometry LOD's choice).
        std::vector<render::CullPass::FaceDraw> ranges(objects.size());
        if (geometryLod)
            for (const auto& d : pass.faceDraws(0)) ranges.at(d.object) = d;
        std::vector<uint32_t> expected;
        uint32_t full = 0, middle = 0, fullEdges = 0;
        for (uint32_t i = 0; i < objects.size(); ++i) {
            render::CullResult r = render::cullObject(objects[i], u);
            bool gpuVisible = (lodWords[i] & OBJECT_LOD_FACES) != 0;
            if (checkCommands) {
                ASSERT_EQ(gpuVisible, std::binary_search(drawn.begin(), drawn.end(), i)) << "object " << i;
            }
            if (r.borderline) {
                ++borderline;
                continue;
            }
            ++compared;
            ASSERT_EQ(gpuVisible, r.visible) << "camera " << k << " object " << i;
            if (r.visible) {
                expected.push_back(i);
                ASSERT_EQ(lodWords[i] & OBJECT_LOD_TIER_MASK, r.tier)
                    << "camera " << k << " object " << i << " edge tier";
                full += r.tier == TIER_FULL;
                middle += r.tier == TIER_MIDDLE;
                if (r.tier == TIER_FULL) fullEdges += objects[i].edgeCount;
                if (geometryLod) {
                    const gpu::GpuObject& o = objects[i];
                    ASSERT_EQ(ranges[i].firstIndex, r.coarse ? o.coarseFirstIndex : o.firstIndex)
                        << "camera " << k << " object " << i << " coarse " << r.coarse;
                    ASSERT_EQ(ranges[i].indexCount, r.coarse ? o.coarseIndexCount : o.indexCount)
                        << "camera " << k << " object " << i;
                    (r.coarse ? coarseTotal : fullRangeTotal)++;
                    prismTotal += (o.flags & OBJECT_FLAG_GENERALIZED) != 0;
                }
            }
        }
        if (borderline == 0) {
            EXPECT_EQ(counts.faceDraws, expected.size());
            EXPECT_EQ(counts.fullTier, full);
            EXPECT_EQ(counts.middleTier, middle);
            EXPECT_EQ(counts.edgesFull, fullEdges);
        }
        EXPECT_LE(counts.edgesFull, counts.edgesDrawn);
        EXPECT_EQ(counts.fullTier + counts.middleTier, counts.edgeDraws);
        EXPECT_EQ(counts.faceDraws + counts.frustumCulled + counts.generalizedAway, objects.size());
        visibleTotal += expected.size();
        middleTotal += middle;
    }
    // The cameras exercised both outcomes and all tiers.
    EXPECT_GT(visibleTotal, 1000u);
    EXPECT_LT(double(visibleTotal), 0.9 * 1000.0 * double(objects.size()));  // and many were culled
    EXPECT_GT(middleTotal, 100u);
    EXPECT_GT(coarseTotal, 1000u);  // geometry LOD chose both ranges, and prisms by size
    EXPECT_GT(fullRangeTotal, 1000u);
    EXPECT_GT(prismTotal, 10u);
    EXPECT_LT(borderline, compared / 200 + 50);  // rounding-sensitive cases stay rare
}

TEST_F(Cull, CullingDoesNotChangeThePicture) {
    vk::Context& ctx = test::gpu();
    const city::City& c = testCity();
    city::CityMesh mesh = city::meshCity(c);
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, 200, 150, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Style style = render::loadStyle("panorama");
    style.edges.lod.enabled = false;  // LOD changes strokes on purpose; culling must not
    render::Framing fr = render::framingOf(c);
    for (auto preset : {render::CameraPreset::Birdseye, render::CameraPreset::Oblique, render::CameraPreset::Street,
                        render::CameraPreset::Top}) {
        render::Camera cam = render::presetCamera(preset, fr, 4.0f / 3.0f);
        renderer.settings().culling = true;
        render::FrameStats on = renderer.renderOffscreen(target, scene, cam, style);
        auto a = target.read();
        renderer.settings().culling = false;
        render::FrameStats off = renderer.renderOffscreen(target, scene, cam, style);
        auto b = target.read();
        EXPECT_TRUE(on.gpuDriven);
        EXPECT_FALSE(off.gpuDriven);
        size_t differing = 0, firstDiff = 0;
        for (size_t i = 0; i < a.pixels.size(); i += 4)
            if (a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2])
                if (differing++ == 0) firstDiff = i / 4;
        EXPECT_EQ(differing, 0u) << render::cameraPresetName(preset) << ": first at x=" << firstDiff % 200
                                 << " y=" << firstDiff / 200;
        if (preset == render::CameraPreset::Street) {
            EXPECT_LT(on.cull.faceDraws, scene.objects().count() / 2);  // street level: most buildings culled
        }
    }
}

TEST_F(Cull, FramesAreBitIdenticalRunToRunInDeterministicMode) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = city::meshCity(testCity());
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, 200, 150, VK_SAMPLE_COUNT_4_BIT);
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(testCity()), 4.0f / 3.0f);
    render::Style style = render::loadStyle("pencil");
    std::vector<float> first;
    for (int run = 0; run < 3; ++run) {
        render::Renderer renderer(ctx, target.formats());
        renderer.renderOffscreen(target, scene, cam, style);
        auto img = target.read();
        if (run == 0) {
            first = img.pixels;
        } else {
            EXPECT_EQ(img.pixels, first) << "run " << run;
        }
    }
}

TEST_F(Cull, FarPatchesDrawOnePrismNearOnesTheirBuildings) {
    vk::Context& ctx = test::gpu();
    const city::City& c = testCity();
    city::CityMesh mesh = city::meshCity(c);
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    vk::Buffer lodCopy(ctx, objects.size() * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "lod copy");
    render::EdgeLodStyle lod;
    lod.generalizeDistance = 1500.0f;
    render::Camera cam = render::presetCamera(render::CameraPreset::Top, render::framingOf(c), 1.0f);
    cam.eye = glm::vec3(c.bounds.min, 0.0f) + glm::vec3(0, 0, 300);  // over one corner of the city
    cam.target = cam.eye - glm::vec3(0, 0, 300);
    gpu::CullUniforms u = render::cullUniforms(cam, 512, 512, lod, scene.objects().count(), false);  // no frustum test
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        pass.record(cmd, 0, u);
        pass.copyObjectLod(cmd, 0, lodCopy.get());
    });
    lodCopy.invalidate();
    const auto* words = static_cast<const uint32_t*>(lodCopy.mapped());
    auto drawn = [&](size_t i) { return (words[i] & OBJECT_LOD_FACES) != 0; };
    int nearPatches = 0, farPatches = 0;
    for (size_t i = 0; i < mesh.buildings.size(); ++i) {
        const city::BuildingRange& prism = mesh.buildings[i];
        if (!prism.generalized) continue;
        const city::Patch& p = c.patches[prism.patch];
        bool far = glm::length(mesh.patchCentres[prism.patch] - cam.eye) > lod.generalizeDistance;
        (far ? farPatches : nearPatches)++;
        EXPECT_EQ(drawn(i), far) << "prism of patch " << prism.patch;
        for (uint32_t b = p.firstBuilding; b < p.firstBuilding + p.buildingCount; ++b)
            EXPECT_EQ(drawn(b), !far || c.buildings[b].landmark) << "building " << b << " of patch " << prism.patch;
    }
    // A patch's trees go with its buildings (trees are no landmarks).
    size_t treeGroups = 0;
    for (size_t i = 0; i < mesh.buildings.size(); ++i) {
        const city::BuildingRange& r = mesh.buildings[i];
        if (!r.trees) continue;
        ++treeGroups;
        bool far = glm::length(mesh.patchCentres[r.patch] - cam.eye) > lod.generalizeDistance;
        EXPECT_EQ(drawn(i), !far) << "trees of patch " << r.patch;
    }
    EXPECT_GT(treeGroups, 0u);
    EXPECT_GT(nearPatches, 0);
    EXPECT_GT(farPatches, 0);
    render::CullCounts counts = pass.counts(0);
    EXPECT_EQ(counts.prismsDrawn, uint32_t(farPatches));
    // Off: no prism is ever drawn.
    lod.generalizeDistance = 0.0f;
    u = render::cullUniforms(cam, 512, 512, lod, scene.objects().count(), false);
    ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
    EXPECT_EQ(pass.counts(0).prismsDrawn, 0u);
    EXPECT_EQ(pass.counts(0).faceDraws, c.buildings.size() + treeGroups);  // every building and tree group
}

TEST_F(Cull, LandmarksKeepFullStrokesAtAnyDistance) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh;
    city::meshBuilding(test::boxBuilding({0, 0}, {10, 10}, 10.0f), 0, mesh);
    city::Building lm = test::boxBuilding({30, 0}, {10, 10}, 10.0f);
    lm.landmark = true;
    city::meshBuilding(lm, 1, mesh);
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    render::EdgeLodStyle lod;
    lod.maxDistance = 1000.0f;
    for (float dist : {200.0f, 3000.0f, 20000.0f}) {
        render::Camera cam;
        cam.eye = {15.0f, -dist, dist * 0.5f};
        cam.target = {15, 0, 0};
        cam.fovYDeg = 30.0f;
        cam.nearPlane = 1.0f;
        cam.farPlane = dist * 3.0f;
        gpu::CullUniforms u = render::cullUniforms(cam, 640, 360, lod, 2, true);
        ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
        auto words = pass.objectLod(0);
        EXPECT_EQ(words[1] & OBJECT_LOD_TIER_MASK, TIER_FULL) << "landmark at " << dist << " m";
        if (dist > 1000.0f) {
            EXPECT_EQ(words[0] & OBJECT_LOD_TIER_MASK, TIER_CULLED) << "ordinary building at " << dist << " m";
        }
    }
    // Just outside the frustum, within the landmark margin: still drawn.
    // Turn the view away from the landmark until it leaves the frustum proper.
    const gpu::GpuObject landmark = render::objectRecords(mesh)[1];
    render::EdgeLodStyle noMargin = lod;
    noMargin.landmarkMargin = 0.0f;
    bool found = false;
    for (float deg = 5.0f; deg < 80.0f && !found; deg += 0.5f) {
        render::Camera cam;
        cam.eye = {30, -200, 5};
        float a = glm::radians(deg);
        cam.target = cam.eye + glm::vec3(std::sin(a), std::cos(a), 0.0f) * 200.0f;
        cam.fovYDeg = 20.0f;
        cam.nearPlane = 1.0f;
        cam.farPlane = 1000.0f;
        gpu::CullUniforms strict = render::cullUniforms(cam, 640, 360, noMargin, 2, true);
        gpu::CullUniforms u = render::cullUniforms(cam, 640, 360, lod, 2, true);
        if (render::cullObject(landmark, strict).visible || !render::cullObject(landmark, u).visible) continue;
        found = true;
        ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
        auto drawn = pass.drawnObjects(0);
        EXPECT_TRUE(std::binary_search(drawn.begin(), drawn.end(), 1u)) << "landmark within the margin at " << deg << " deg";
    }
    EXPECT_TRUE(found) << "no view put the landmark just outside the frustum";
}

}  // namespace
