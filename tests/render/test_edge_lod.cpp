// Per-edge LOD ("tier_by": "edge", paper section 5): each edge's tier from
// its own projected length and distance, on the GPU, against the CPU
// reference (cull_reference.hpp's edgeTier()): a long and a short edge of one
// building at the same distance get different tiers in the rendered
// pixels, the edge pass's tiers equal the reference on random cameras, and
// "tier_by": "object" draws the per-object images of before, bit for bit.
#include "edge_test_util.hpp"
#include "small_city.hpp"
#include "test_random.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "image/image_io.hpp"
#include "render/camera.hpp"
#include "render/style_file.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/edge_buffer.hpp"
#include "render/object_buffer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style.hpp"
#include "vk/buffer.hpp"
#include "vk/descriptors.hpp"
#include "vk/image.hpp"
#include "vk/pipeline.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

using namespace vedute;
using test::isMagenta;
using test::projectPx;

namespace {

constexpr uint32_t W = 320, H = 240;

// A long, low bar: 60 m walls and roof edges, 6 m ends and corners.
city::CityMesh barMesh() {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {60, 6}, 6.0f), 0, m);
    return m;
}

// From the south, far enough that the 60 m edges are long on screen and the
// 6 m ones short, the building's sphere well above full_px.
render::Camera barCamera() {
    render::Camera cam;
    cam.eye = {0.0f, -250.0f, 60.0f};
    cam.target = {0.0f, 0.0f, 3.0f};
    cam.fovYDeg = 30.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 1000.0f;
    return cam;
}

bool visibleEdge(const city::MeshEdge& e, glm::vec3 eye) {
    glm::vec3 mid = 0.5f * (e.p0 + e.p1);
    return glm::dot(e.n0, eye - mid) > 0.0f || glm::dot(e.n1, eye - mid) > 0.0f;
}

class EdgeLod : public test::GpuTest {};

TEST_F(EdgeLod, ALongAndAShortEdgeOfOneBuildingGetDifferentTiers) {
    const city::CityMesh mesh = barMesh();
    const render::Camera cam = barCamera();
    render::Style style = test::exactEdgeStyle(3.0f, "edgelod");
    style.edges.lod = render::EdgeLodStyle{};
    style.edges.lod.fullPx = 60.0f;
    style.edges.lod.middlePx = 14.0f;
    style.edges.lod.fadePx = 0.0f;
    const std::vector<gpu::GpuEdge> edges = render::packEdges(mesh);
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    ASSERT_EQ(edges.size(), mesh.edges.size());
    ASSERT_EQ(objects.size(), 1u);
    const gpu::CullUniforms u = render::cullUniforms(cam, W, H, style.edges.lod, 1, true);
    ASSERT_EQ(render::cullObject(objects[0], u).tier, TIER_FULL);  // the object's tier: full for all

    style.edges.lod.tierByEdge = true;
    const image::ImageRGBA perEdge = test::renderMesh(mesh, cam, style, W, H);
    style.edges.lod.tierByEdge = false;
    const image::ImageRGBA perObject = test::renderMesh(mesh, cam, style, W, H);
    std::vector<std::pair<glm::vec2, glm::vec2>> longSegments;  // on screen
    for (const auto& e : mesh.edges)
        if (visibleEdge(e, cam.eye) && glm::length(e.p1 - e.p0) > 30.0f)
            longSegments.push_back({projectPx(cam, e.p0, W, H), projectPx(cam, e.p1, W, H)});
    int full = 0, none = 0;
    for (size_t i = 0; i < mesh.edges.size(); ++i) {
        const city::MeshEdge& e = mesh.edges[i];
        if (!visibleEdge(e, cam.eye)) continue;
        const render::EdgeTierResult r = render::edgeTier(edges[i], objects[0], u, glm::vec2(W, H));
        ASSERT_FALSE(r.borderline) << "edge " << i << " at " << r.px << " px";
        const glm::vec2 mid = projectPx(cam, 0.5f * (e.p0 + e.p1), W, H);
        const bool longEdge = glm::length(e.p1 - e.p0) > 30.0f;
        EXPECT_EQ(r.tier, longEdge ? TIER_FULL : TIER_CULLED) << "edge " << i << ": " << r.px << " px";
        // A short edge's midpoint on a long edge's stroke tells nothing.
        bool onLong = false;
        for (const auto& s : longSegments) onLong |= !longEdge && test::distanceToSegment(mid, s.first, s.second) < 4.0f;
        if (onLong) continue;
        // Per object every visible edge is drawn; per edge only the long ones.
        EXPECT_TRUE(isMagenta(perObject, mid)) << "edge " << i << " per object";
        EXPECT_EQ(isMagenta(perEdge, mid), r.tier != TIER_CULLED) << "edge " << i << " per edge, " << r.px << " px";
        (r.tier == TIER_FULL ? full : none)++;
    }
    EXPECT_GE(full, 3);  // the long roof and ground edges facing the camera
    EXPECT_GE(none, 2);  // the short corners facing the camera
}

const city::City& probeCity() {
    static const city::City c = test::generatedCity(1500, 33);
    return c;
}

using test::Rng;

render::Camera randomCamera(Rng& r, const city::City& c) {
    glm::vec2 lo = c.bounds.min, hi = c.bounds.max;
    render::Camera cam;
    cam.orthographic = r.next() < 0.15f;
    cam.eye = {r.range(lo.x - 300, hi.x + 300), r.range(lo.y - 300, hi.y + 300), r.range(2.0f, 700.0f)};
    cam.target = {r.range(lo.x, hi.x), r.range(lo.y, hi.y), r.range(0.0f, 40.0f)};
    if (glm::length(cam.target - cam.eye) < 5.0f) cam.target += glm::vec3(50, 0, 0);
    cam.fovYDeg = r.range(20.0f, 90.0f);
    cam.orthoHeight = r.range(50.0f, 1200.0f);
    cam.nearPlane = cam.orthographic ? -2000.0f : r.range(0.3f, 5.0f);
    cam.farPlane = r.range(500.0f, 4000.0f);
    return cam;
}

// edge_tier_probe.comp over a scene's edges: the tier the edge pass gives
// each one from the cull pass's words.
class TierProbe {
public:
    TierProbe(vk::Context& ctx, const std::vector<gpu::GpuEdge>& edges, const std::vector<uint32_t>& edgeObject,
              uint32_t objectCount)
        : ctx_(ctx), count_(uint32_t(edges.size())) {
        const auto storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        frame_ = vk::Buffer(ctx, sizeof(gpu::FrameUniforms), storage, vk::MemoryUse::Upload, "probe frame");
        style_ = vk::Buffer(ctx, sizeof(gpu::EdgeUniforms), storage, vk::MemoryUse::Upload, "probe style");
        edges_ = upload(edges.data(), edges.size() * sizeof(gpu::GpuEdge), "probe edges");
        edgeObject_ = upload(edgeObject.data(), edgeObject.size() * 4, "probe edge objects");
        lod_ = vk::Buffer(ctx, objectCount * 4, storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback,
                          "probe lod words");
        tiers_ = vk::Buffer(ctx, count_ * 4, storage, vk::MemoryUse::Readback, "probe tiers");
        std::vector<VkDescriptorSetLayoutBinding> bindings;
        for (uint32_t b = 0; b < 6; ++b)
            bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
        layout_ = vk::createSetLayout(ctx, bindings);
        pool_ = vk::createPool(ctx, 1, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 6}});
        set_ = vk::allocateSet(ctx, pool_.get(), layout_.get());
        const VkBuffer buffers[6] = {frame_.get(), style_.get(), edges_.get(), edgeObject_.get(), lod_.get(), tiers_.get()};
        for (uint32_t b = 0; b < 6; ++b) vk::writeStorageBuffer(ctx, set_, b, buffers[b]);
        pipelineLayout_ = vk::createPipelineLayout(ctx, {layout_.get()});
        pipeline_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "edge_tier_probe.comp");
    }

    // The cull pass for u, then the probe with these frame and edge uniforms.
    const uint32_t* run(render::CullPass& cull, const gpu::CullUniforms& u, const gpu::FrameUniforms& f,
                        const gpu::EdgeUniforms& e) {
        std::memcpy(frame_.mapped(), &f, sizeof f);
        frame_.flush();
        std::memcpy(style_.mapped(), &e, sizeof e);
        style_.flush();
        ctx_.submitAndWait([&](VkCommandBuffer cmd) {
            cull.record(cmd, 0, u);
            cull.copyObjectLod(cmd, 0, lod_.get());
            vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 1, &set_, 0, nullptr);
            vkCmdDispatch(cmd, (count_ + 63) / 64, 1, 1);
            vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        tiers_.invalidate();
        return static_cast<const uint32_t*>(tiers_.mapped());
    }

private:
    vk::Buffer upload(const void* data, size_t bytes, const char* what) {
        vk::Buffer b(ctx_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, what);
        std::memcpy(b.mapped(), data, bytes);
        b.flush();
        return b;
    }
    vk::Context& ctx_;
    uint32_t count_;
    vk::Buffer frame_, style_, edges_, edgeObject_, lod_, tiers_;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline pipeline_;
};

TEST_F(EdgeLod, EdgePassTiersEqualTheCpuReferenceOnRandomCameras) {
    vk::Context& ctx = test::gpu();
    const city::CityMesh mesh = city::meshCity(probeCity());
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass cull(ctx, scene);
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    const std::vector<gpu::GpuEdge> edges = render::packEdges(mesh);
    std::vector<uint32_t> edgeObject(edges.size(), 0);  // edges of no object read object 0 (not compared)
    for (uint32_t i = 0; i < objects.size(); ++i)
        for (uint32_t k = 0; k < objects[i].edgeCount; ++k) edgeObject[objects[i].firstEdge + k] = i;
    TierProbe probe(ctx, edges, edgeObject, uint32_t(objects.size()));
    render::Style style = test::testStyle();
    style.edges.enabled = true;
    style.edges.lod = render::EdgeLodStyle{};
    style.edges.lod.tierByEdge = true;
    style.edges.lod.maxDistance = 1500.0f;
    const gpu::EdgeUniforms eu = render::edgeUniforms(style.edges);
    ASSERT_NE(eu.flags & EDGE_FLAG_EDGE_TIERS, 0u);
    Rng rng{777};
    size_t compared = 0, borderline = 0, perTier[3] = {0, 0, 0}, belowObjectTier = 0;
    const uint32_t w = 480, h = 270;
    for (int k = 0; k < 300; ++k) {
        const render::Camera cam = randomCamera(rng, probeCity());
        const gpu::CullUniforms u = render::cullUniforms(cam, w, h, style.edges.lod, scene.objects().count(), true, k % 2 == 0);
        gpu::CullUniforms perObject = u;
        perObject.flags &= ~CULL_FLAG_EDGE_TIERS;
        const uint32_t* gpuTiers = probe.run(cull, u, render::frameUniforms(style, cam, w, h), eu);
        for (uint32_t j = 0; j < objects.size(); ++j) {
            const gpu::GpuObject& o = objects[j];
            const render::CullResult c = render::cullObject(o, u);
            const render::CullResult byObject = render::cullObject(o, perObject);
            for (uint32_t i = o.firstEdge; i < o.firstEdge + o.edgeCount; ++i) {
                const render::EdgeTierResult r = render::drawnEdgeTier(edges[i], o, u, c, glm::vec2(w, h));
                if (r.borderline) {
                    ++borderline;
                    continue;
                }
                ++compared;
                ASSERT_EQ(gpuTiers[i], r.tier) << "camera " << k << " object " << j << " edge " << i << " (" << r.px
                                               << " px)";
                ++perTier[std::min(r.tier, 2u)];
                if (byObject.visible && byObject.tier != TIER_CULLED && !byObject.borderline && r.tier > byObject.tier)
                    ++belowObjectTier;
            }
        }
    }
    std::printf("edges compared %zu (borderline %zu): full %zu, middle %zu, none %zu; below the object's tier %zu\n",
                compared, borderline, perTier[0], perTier[1], perTier[2], belowObjectTier);
    // Every tier came up, per-edge tiers often differ from the object's, and
    // rounding-sensitive cases stay rare.
    EXPECT_GT(perTier[TIER_FULL], 1000u);
    EXPECT_GT(perTier[TIER_MIDDLE], 1000u);
    EXPECT_GT(belowObjectTier, 1000u);
    EXPECT_LT(borderline, compared / 200 + 50);
}

// "tier_by": "object" reproduces the per-object tiers' images: the golden
// references of the panorama preset as they were before it chose per-edge
// tiers, kept in tests/reference/styles/object_tiers/.
struct ObjectTierCase {
    const char* style;
    render::CameraPreset camera;
};

class ObjectTierReference : public test::GpuTest, public ::testing::WithParamInterface<ObjectTierCase> {};

TEST_P(ObjectTierReference, BitIdenticalToThePerObjectImages) {
    static const city::City c = [] {  // the style references' city
        city::GeneratorConfig cfg;
        cfg.buildings = 600;
        cfg.seed = 7;
        return city::generateCity(cfg);
    }();
    static const city::CityMesh mesh = city::meshCity(c);
    const ObjectTierCase& p = GetParam();
    const uint32_t w = 256, h = 160;
    render::Camera cam = render::presetCamera(p.camera, render::framingOf(c), float(w) / h);
    render::Style style = render::loadStyle(p.style);
    ASSERT_TRUE(style.edges.enabled && style.edges.lod.enabled);
    style.edges.lod.tierByEdge = false;
    auto img = test::renderMesh(mesh, cam, style, w, h, 4);
    test::expectMatchesReference(image::toSrgb8(img), std::string("styles/object_tiers/") + p.style + "_" +
                                                          render::cameraPresetName(p.camera) + ".png");
}

INSTANTIATE_TEST_SUITE_P(Presets, ObjectTierReference,
                         ::testing::Values(ObjectTierCase{"panorama", render::CameraPreset::Birdseye},
                                           ObjectTierCase{"panorama", render::CameraPreset::Street},
                                           ObjectTierCase{"panorama", render::CameraPreset::Top}),
                         [](const ::testing::TestParamInfo<ObjectTierCase>& i) {
                             return std::string(i.param.style) + "_" + render::cameraPresetName(i.param.camera);
                         });

}  // namespace
