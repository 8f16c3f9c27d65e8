// Hierarchical culling: clusters (a patch's run of buildings) are culled
// first and only the objects of visible clusters are tested. The clusters
// partition the objects, their bounds hold their objects, and the visible
// set, edge tiers and command order equal those of the flat per-object test.
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/object_buffer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/buffer.hpp"

#include <algorithm>

using namespace vedute;

namespace {

const city::City& testCity() {
    static city::City c = [] {
        city::GeneratorConfig cfg;
        cfg.buildings = 3000;
        cfg.seed = 8;
        return city::generateCity(cfg);
    }();
    return c;
}

TEST(Clusters, PartitionTheObjectsByPatchAndHoldTheirBounds) {
    city::CityMesh mesh = city::meshCity(testCity());
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    const std::vector<gpu::GpuCluster> clusters = render::clusterRecords(objects);
    ASSERT_FALSE(clusters.empty());
    uint32_t next = 0;
    for (const gpu::GpuCluster& c : clusters) {
        ASSERT_EQ(c.firstObject, next) << "clusters are consecutive runs";
        ASSERT_GE(c.objectCount, 1u);
        ASSERT_LE(c.objectCount, uint32_t(CULL_GROUP_SIZE));
        const gpu::GpuObject& first = objects[c.firstObject];
        bool landmark = false;
        for (uint32_t i = c.firstObject; i < c.firstObject + c.objectCount; ++i) {
            const gpu::GpuObject& o = objects[i];
            bool prism = (o.flags & OBJECT_FLAG_GENERALIZED) != 0;
            EXPECT_EQ(prism, (first.flags & OBJECT_FLAG_GENERALIZED) != 0) << "object " << i;
            if (!prism) {
                EXPECT_EQ(o.patchIndex, first.patchIndex) << "object " << i << ": one patch per cluster";
            }
            for (int a = 0; a < 3; ++a) {
                EXPECT_LE(c.boxMin[a], std::min(o.boxMin[a], o.sphere[a] - o.sphere.w)) << "object " << i;
                EXPECT_GE(c.boxMax[a], std::max(o.boxMax[a], o.sphere[a] + o.sphere.w)) << "object " << i;
            }
            EXPECT_GE(c.maxObjectRadius, o.sphere.w);
            landmark |= (o.flags & OBJECT_FLAG_LANDMARK) != 0;
        }
        EXPECT_EQ(c.hasLandmark, landmark ? 1u : 0u);
        // Generalizable as a whole: buildings of one patch, whose centre it carries.
        bool buildingsOfOnePatch = true;
        for (uint32_t i = c.firstObject; i < c.firstObject + c.objectCount; ++i)
            buildingsOfOnePatch &= (objects[i].flags & OBJECT_FLAG_IN_PATCH) != 0 &&
                                   (objects[i].flags & OBJECT_FLAG_GENERALIZED) == 0 &&
                                   objects[i].patchCentre == c.patchCentre;
        EXPECT_EQ(c.wholePatch, buildingsOfOnePatch ? 1u : 0u) << "cluster at " << c.firstObject;
        next += c.objectCount;
    }
    EXPECT_EQ(next, objects.size());
    // The synthetic city's patches hold a few to a few dozen buildings: far
    // fewer clusters than objects.
    EXPECT_LT(clusters.size(), objects.size() / 3);
}

class HierarchicalCull : public test::GpuTest {};

TEST_F(HierarchicalCull, SameVisibleSetTiersAndCommandsAsTheFlatTest) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = city::meshCity(testCity());
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass flat(ctx, scene), tree(ctx, scene);
    flat.setHierarchical(false);
    const uint32_t n = scene.objects().count();
    render::EdgeLodStyle lod;
    lod.generalizeDistance = 800.0f;
    render::Framing fr = render::framingOf(testCity());
    uint32_t streetClusters = 0;
    for (auto preset : {render::CameraPreset::Birdseye, render::CameraPreset::Oblique, render::CameraPreset::Street,
                        render::CameraPreset::Top}) {
        render::Camera cam = render::presetCamera(preset, fr, 16.0f / 9.0f);
        for (bool deterministic : {true, false}) {
            gpu::CullUniforms u = render::cullUniforms(cam, 640, 360, lod, n, true, deterministic, 6.0f, 3.0f);
            ctx.submitAndWait([&](VkCommandBuffer cmd) {
                flat.record(cmd, 0, u);
                tree.record(cmd, 0, u);
            });
            const char* name = render::cameraPresetName(preset);
            EXPECT_EQ(tree.drawnObjects(0), flat.drawnObjects(0)) << name;
            // LOD words of every object: visited ones equal, skipped ones "culled".
            EXPECT_EQ(tree.objectLod(0), flat.objectLod(0)) << name;
            render::CullCounts a = flat.counts(0), b = tree.counts(0);
            EXPECT_EQ(a.faceDraws, b.faceDraws) << name;
            EXPECT_EQ(a.edgeDraws, b.edgeDraws) << name;
            EXPECT_EQ(a.fullTier, b.fullTier) << name;
            EXPECT_EQ(a.middleTier, b.middleTier) << name;
            EXPECT_EQ(a.edgesDrawn, b.edgesDrawn) << name;
            EXPECT_EQ(a.prismsDrawn, b.prismsDrawn) << name;
            EXPECT_EQ(b.faceDraws + b.frustumCulled + b.generalizedAway, n) << name;
            EXPECT_EQ(a.clustersVisible, 0u);
            EXPECT_GT(b.clustersVisible, 0u) << name;
            EXPECT_LE(b.clustersVisible, tree.clusterCount());
            if (preset == render::CameraPreset::Street) streetClusters = b.clustersVisible;
            if (preset == render::CameraPreset::Birdseye) {
                EXPECT_GT(b.generalizedAway, 0u) << "far patches generalized (whole clusters skipped)";
            }
        }
    }
    // At street level most patches are behind or beside the camera.
    EXPECT_LT(streetClusters, tree.clusterCount() / 2);
}

}  // namespace

namespace {

// Deterministic compaction: commands in strictly increasing object order,
// the same with subgroup ranks and the shared-memory fallback, flat or not.
TEST_F(HierarchicalCull, DeterministicCommandsAreInObjectOrderWithEitherRanking) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = city::meshCity(testCity());
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass subgroup(ctx, scene, true), fallback(ctx, scene, false);
    render::EdgeLodStyle lod;
    lod.generalizeDistance = 800.0f;
    render::Framing fr = render::framingOf(testCity());
    for (auto preset : {render::CameraPreset::Birdseye, render::CameraPreset::Street}) {
        render::Camera cam = render::presetCamera(preset, fr, 16.0f / 9.0f);
        gpu::CullUniforms u = render::cullUniforms(cam, 640, 360, lod, scene.objects().count(), true, true, 6.0f, 3.0f);
        for (bool hierarchical : {true, false}) {
            subgroup.setHierarchical(hierarchical);
            fallback.setHierarchical(hierarchical);
            ctx.submitAndWait([&](VkCommandBuffer cmd) {
                subgroup.record(cmd, 0, u);
                fallback.record(cmd, 0, u);
            });
            const std::vector<uint32_t> a = subgroup.faceCommandOrder(0), b = fallback.faceCommandOrder(0);
            ASSERT_GT(a.size(), 10u);
            EXPECT_EQ(a, b) << render::cameraPresetName(preset);
            EXPECT_TRUE(std::is_sorted(a.begin(), a.end()) && std::adjacent_find(a.begin(), a.end()) == a.end())
                << render::cameraPresetName(preset) << (hierarchical ? " hierarchical" : " flat");
        }
    }
}

}  // namespace
