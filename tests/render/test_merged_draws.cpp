// Merged draws (issue 14): runs of consecutive drawn records whose emitted
// ranges are contiguous (edges: and whose LOD words draw alike) are drawn
// as one command (on lavapipe every indirect draw costs a fixed few
// microseconds). The merged commands equal a CPU count of the runs (broken
// at workgroup boundaries), cover the same primitives in the same order as
// the per-record ones, and the images equal the unmerged ones exactly, on a
// generated city and on a one-mesh model cut into clusters.
#include "test_support.hpp"
#include "test_random.hpp"
#include "one_mesh_city.hpp"
#include "small_city.hpp"

#include "city/mesh.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

using namespace vedute;

namespace {

using Ranges = std::vector<std::pair<uint32_t, uint32_t>>;  // (firstIndex, indexCount)

Ranges rangesOf(const std::vector<VkDrawIndexedIndirectCommand>& commands) {
    Ranges r;
    for (const VkDrawIndexedIndirectCommand& c : commands) r.emplace_back(c.firstIndex, c.indexCount);
    return r;
}
Ranges rangesOf(const std::vector<VkDrawIndirectCommand>& commands) {
    Ranges r;
    for (const VkDrawIndirectCommand& c : commands) r.emplace_back(c.firstVertex, c.vertexCount);
    return r;
}

// Neighbours whose ranges touch joined, without bounds: the indices drawn, in order.
Ranges joined(const Ranges& in) {
    Ranges out;
    for (const auto& r : in) {
        if (!out.empty() && out.back().first + out.back().second == r.first) out.back().second += r.second;
        else out.push_back(r);
    }
    return out;
}

Ranges sorted(Ranges r) {
    std::sort(r.begin(), r.end());
    return r;
}

// Per-record commands (firstInstance: the record) in record order, at their
// position in a flat dispatch (the record), or all at 0 (no workgroup bounds).
std::vector<render::DrawnRange> drawnInOrder(std::vector<VkDrawIndexedIndirectCommand> perRecord, bool positions) {
    std::sort(perRecord.begin(), perRecord.end(),
              [](const auto& a, const auto& b) { return a.firstInstance < b.firstInstance; });
    std::vector<render::DrawnRange> d;
    for (const VkDrawIndexedIndirectCommand& c : perRecord)
        d.push_back({positions ? c.firstInstance : 0u, c.firstIndex, c.indexCount, 0u});
    return d;
}
// Edge commands likewise, keyed by what the stroke shaders make of the record's LOD word.
std::vector<render::DrawnRange> drawnInOrder(std::vector<VkDrawIndirectCommand> perRecord, bool positions,
                                             const std::vector<uint32_t>& lod) {
    std::sort(perRecord.begin(), perRecord.end(),
              [](const auto& a, const auto& b) { return a.firstInstance < b.firstInstance; });
    std::vector<render::DrawnRange> d;
    for (const VkDrawIndirectCommand& c : perRecord)
        d.push_back({positions ? c.firstInstance : 0u, c.firstVertex, c.vertexCount,
                     CULL_MERGE_EDGE_KEY(lod[c.firstInstance])});
    return d;
}

// Merged commands against the per-record ones: the same primitives (in the
// same order when deterministic); flat, the CPU's runs exactly; hierarchical
// (workgroups of listed objects), between the unbounded runs and one per record.
void expectRuns(const Ranges& got, const Ranges& each, const std::vector<render::DrawnRange>& drawn,
                bool deterministic, bool flat, const std::string& at) {
    if (deterministic) {
        EXPECT_EQ(joined(got), joined(each)) << at;
    } else {
        EXPECT_EQ(joined(sorted(got)), joined(sorted(each))) << at;
    }
    if (flat) {
        const Ranges want = render::mergedRuns(drawn);
        EXPECT_EQ(deterministic ? got : sorted(got), deterministic ? want : sorted(want)) << at;
    } else {
        std::vector<render::DrawnRange> unbounded = drawn;
        for (render::DrawnRange& d : unbounded) d.position = 0;
        EXPECT_GE(got.size(), render::mergedRuns(unbounded).size()) << at;
        EXPECT_LE(got.size(), each.size()) << at;
    }
}

struct TestScenes {
    city::City city = test::generatedCity(400, 5);
    city::CityMesh generated = city::meshCity(city);
    city::CityMesh oneMesh = test::oneMeshOf(city::meshCity(test::generatedCity(100, 7)));
};
const TestScenes& scenes() {
    static const TestScenes s;
    return s;
}

class MergedDraws : public test::GpuTest {};

}  // namespace

TEST(MergedRuns, JoinTouchingRangesOfOneKeyWithinAWorkgroupOnly) {
    const std::vector<render::DrawnRange> d = {
        {0, 0, 30}, {1, 30, 6}, {3, 36, 9},  // a gap in records, none in indices: one run
        {4, 60, 3},                          // a gap in indices
        {63, 64, 3}, {64, 67, 3},            // touching, but across a workgroup boundary
        {65, 70, 3},
        {66, 73, 3, 1}};                     // touching, but another LOD key
    const Ranges want = {{0, 45}, {60, 3}, {64, 3}, {67, 6}, {73, 3}};
    EXPECT_EQ(render::mergedRuns(d), want);
    EXPECT_TRUE(render::mergedRuns({}).empty());
}

TEST_F(MergedDraws, CommandsEqualTheCpuRunsOnRandomCameras) {
    vk::Context& ctx = test::gpu();
    const TestScenes& s = scenes();
    for (const city::CityMesh* mesh : {&s.generated, &s.oneMesh}) {
        const char* name = mesh == &s.generated ? "generated city" : "one mesh";
        render::SceneBuffers scene(ctx, *mesh);
        render::CullPass pass(ctx, scene);
        pass.setMerge(true);
        const uint32_t n = scene.objects().count();
        render::EdgeLodStyle lod;
        lod.generalizeDistance = 600.0f;
        test::Rng rng{31};
        const glm::vec3 lo = mesh->boundsMin, hi = mesh->boundsMax;
        size_t records = 0, merged = 0, edgeRecordsAll = 0, edgeMerged = 0;
        for (int k = 0; k < 160; ++k) {
            render::Camera cam;
            cam.eye = {rng.range(lo.x - 100, hi.x + 100), rng.range(lo.y - 100, hi.y + 100), rng.range(1.5f, 400.0f)};
            cam.target = {rng.range(lo.x, hi.x), rng.range(lo.y, hi.y), rng.range(0.0f, 20.0f)};
            cam.fovYDeg = rng.range(20.0f, 80.0f);
            cam.nearPlane = 0.5f;
            cam.farPlane = rng.range(200.0f, 2000.0f);
            const bool deterministic = k % 2 == 0, flat = k % 4 < 2;
            pass.setHierarchical(!flat);
            const gpu::CullUniforms u = render::cullUniforms(cam, 640, 360, lod, n, true, deterministic);
            ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
            const auto perRecord = pass.faceCommands(0, false), runs = pass.faceCommands(0, true);
            const auto edgeRecords = pass.edgeCommands(0, false), edgeRuns = pass.edgeCommands(0, true);
            const std::vector<uint32_t> lodWords = pass.objectLod(0);
            const render::CullCounts c = pass.counts(0);
            const std::string at = std::string(name) + ", camera " + std::to_string(k);
            ASSERT_EQ(perRecord.size(), c.faceDraws) << at;
            ASSERT_EQ(runs.size(), c.mergedFaceDraws) << at;
            ASSERT_EQ(edgeRecords.size(), c.edgeDraws) << at;
            ASSERT_EQ(edgeRuns.size(), c.mergedEdgeDraws) << at;
            expectRuns(rangesOf(runs), rangesOf(perRecord), drawnInOrder(perRecord, flat), deterministic, flat,
                       at + " faces");
            expectRuns(rangesOf(edgeRuns), rangesOf(edgeRecords), drawnInOrder(edgeRecords, flat, lodWords),
                       deterministic, flat, at + " edges");
            // A run's first record stands for all: its LOD word draws as theirs.
            for (const VkDrawIndirectCommand& r : edgeRuns)
                for (const VkDrawIndirectCommand& e : edgeRecords)
                    if (e.firstVertex >= r.firstVertex && e.firstVertex < r.firstVertex + r.vertexCount) {
                        ASSERT_EQ(CULL_MERGE_EDGE_KEY(lodWords[e.firstInstance]),
                                  CULL_MERGE_EDGE_KEY(lodWords[r.firstInstance])) << at;
                    }
            records += perRecord.size();
            merged += runs.size();
            edgeRecordsAll += edgeRecords.size();
            edgeMerged += edgeRuns.size();
        }
        EXPECT_GT(records, 1000u) << name;
        // Consecutive buildings (and a model's parts) lie one after the other in the index buffer.
        EXPECT_LT(merged * 3, records) << name << ": " << merged << " draws for " << records << " records";
        EXPECT_GT(edgeRecordsAll, 500u) << name;
        EXPECT_LT(edgeMerged, edgeRecordsAll) << name << ": " << edgeMerged << " edge draws for " << edgeRecordsAll;
    }
}

// Both phases (occlusion) of a flat renderer: each phase's runs as the CPU
// counts them. Each view follows another: the early phase draws what the
// last frame saw, the late one what came into view.
TEST_F(MergedDraws, EachPhaseOfAFrameDrawsTheCpuRuns) {
    vk::Context& ctx = test::gpu();
    const TestScenes& s = scenes();
    render::SceneBuffers scene(ctx, s.generated);
    render::OffscreenTarget target(ctx, 240, 160, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.settings().hierarchical = false;
    const render::Style style = render::loadStyle("panorama");
    const render::Framing fr = render::framingOf(s.city);
    uint32_t lateDraws = 0;
    for (auto preset : {render::CameraPreset::Street, render::CameraPreset::Oblique, render::CameraPreset::Birdseye,
                        render::CameraPreset::Street}) {
        const render::Camera cam = render::presetCamera(preset, fr, 1.5f);
        const render::FrameStats st = renderer.renderOffscreen(target, scene, cam, style);
        const char* name = render::cameraPresetName(preset);
        const render::CullPass& pass = *renderer.cullPass();
        const auto perRecord = pass.faceCommands(renderer.lastSlot(), false);
        const auto runs = pass.faceCommands(renderer.lastSlot(), true);
        const render::CullCounts& c = st.cull;
        ASSERT_EQ(perRecord.size(), c.faceDraws) << name;
        ASSERT_EQ(runs.size(), c.mergedFaceDraws) << name;
        const uint32_t early = c.faceDraws - c.lateFaceDraws;
        const std::vector<uint32_t> lodWords = pass.objectLod(renderer.lastSlot());
        EXPECT_EQ(rangesOf(pass.edgeCommands(renderer.lastSlot(), true)),
                  render::mergedRuns(drawnInOrder(pass.edgeCommands(renderer.lastSlot(), false), true, lodWords)))
            << name << " edges";
        const std::vector<VkDrawIndexedIndirectCommand> earlyRecords(perRecord.begin(), perRecord.begin() + early),
            lateRecords(perRecord.begin() + early, perRecord.end());
        Ranges want = render::mergedRuns(drawnInOrder(earlyRecords, true));
        const Ranges late = render::mergedRuns(drawnInOrder(lateRecords, true));
        EXPECT_EQ(c.mergedLateFaceDraws, late.size()) << name;
        want.insert(want.end(), late.begin(), late.end());
        EXPECT_EQ(rangesOf(runs), want) << name;
        EXPECT_LT(c.mergedFaceDraws, c.faceDraws) << name;
        lateDraws += c.lateFaceDraws;
    }
    EXPECT_GT(lateDraws, 0u) << "some view has a late phase";
}

TEST_F(MergedDraws, ImagesEqualTheUnmergedOnes) {
    vk::Context& ctx = test::gpu();
    const TestScenes& s = scenes();
    render::OffscreenTarget target(ctx, 240, 160, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer merged(ctx, target.formats()), unmerged(ctx, target.formats());
    ASSERT_TRUE(merged.settings().mergeDraws);
    ASSERT_TRUE(merged.settings().deterministic);
    unmerged.settings().mergeDraws = false;
    const render::SceneBuffers generated(ctx, s.generated), oneMesh(ctx, s.oneMesh);
    for (const render::SceneBuffers* scene : {&generated, &oneMesh}) {
        const render::Framing fr = render::framingOfBox(scene == &generated ? s.generated.boundsMin : s.oneMesh.boundsMin,
                                                        scene == &generated ? s.generated.boundsMax : s.oneMesh.boundsMax);
        for (const char* styleName : {"panorama", "pencil"}) {
            render::Style style = render::loadStyle(styleName);
            style.edges.lod.tierByEdge = std::string(styleName) == "pencil";
            for (auto preset : {render::CameraPreset::Street, render::CameraPreset::Oblique, render::CameraPreset::Birdseye}) {
                const render::Camera cam = render::presetCamera(preset, fr, 1.5f);
                const std::string at = std::string(scene == &generated ? "generated " : "one mesh ") + styleName + " " +
                                       render::cameraPresetName(preset);
                render::FrameStats st[2];
                std::vector<float> images[2];
                for (int k = 0; k < 2; ++k) {
                    render::Renderer& r = k == 0 ? merged : unmerged;
                    r.renderOffscreen(target, *scene, cam, style);  // history for the early phase
                    st[k] = r.renderOffscreen(target, *scene, cam, style);
                    images[k] = target.read().pixels;
                }
                EXPECT_EQ(images[0], images[1]) << at;
                EXPECT_EQ(st[0].cull.faceDraws, st[1].cull.faceDraws) << at;
                EXPECT_EQ(st[1].cull.mergedFaceDraws, st[1].cull.faceDraws) << at;
                EXPECT_EQ(st[1].cull.mergedEdgeDraws, st[1].cull.edgeDraws) << at;
                EXPECT_LE(st[0].cull.mergedEdgeDraws, st[0].cull.edgeDraws) << at;
                if (st[0].cull.faceDraws > 2) {
                    EXPECT_LT(st[0].cull.mergedFaceDraws, st[0].cull.faceDraws) << at;
                }
                EXPECT_GT(st[0].cull.mergedFaceDraws, 0u) << at;
            }
        }
    }
}
