// Issue 6a baseline: host culling with one draw per visible object draws the
// GPU-driven frame (frustum only, deterministic order), records exactly the
// reference's visible objects, and counts its draws.
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/style_file.hpp"
#include "baselines/baseline.hpp"
#include "baselines/cpu_cull.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/object_buffer.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/shadow_uniforms.hpp"

#include <cstring>

using namespace vedute;

namespace {

class CpuCull : public test::GpuTest {};

const city::City& cpuCullCity() {
    static city::City c = [] {
        city::GeneratorConfig cfg;
        cfg.buildings = 1500;
        cfg.seed = 33;
        return city::generateCity(cfg);
    }();
    return c;
}

// Pixels whose colour differs by more than `tol` in any channel.
size_t differingPixels(const image::ImageRGBA& a, const image::ImageRGBA& b, float tol) {
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        for (int k = 0; k < 3; ++k)
            if (std::abs(a.pixels[i + k] - b.pixels[i + k]) > tol) {
                ++n;
                break;
            }
    return n;
}

TEST_F(CpuCull, DrawsTheGpuDrivenImageWithOneDrawPerVisibleObject) {
    vk::Context& ctx = test::gpu();
    const city::City& c = cpuCullCity();
    city::CityMesh mesh = city::meshCity(c);
    render::SceneBuffers scene(ctx, mesh);
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    render::OffscreenTarget target(ctx, 240, 180, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats()), hostCulled(ctx, target.formats());
    baselines::install("cpu-cull", hostCulled);
    renderer.settings().occlusion = false;  // the baseline culls by the frustum only: compare like with like
    render::Style style = render::loadStyle("panorama");  // edge LOD on, generalization at 10 km
    style.edges.lod.generalizeDistance = 700.0f;      // and in reach of these cameras
    const render::Framing fr = render::framingOf(c);
    size_t culledSomewhere = 0, middleSomewhere = 0;
    for (auto preset : {render::CameraPreset::Birdseye, render::CameraPreset::Oblique, render::CameraPreset::Street,
                        render::CameraPreset::Top}) {
        const render::Camera cam = render::presetCamera(preset, fr, 4.0f / 3.0f);
        const char* name = render::cameraPresetName(preset);
        render::FrameStats g = renderer.renderOffscreen(target, scene, cam, style);
        auto gpuImage = target.read();
        render::FrameStats h = hostCulled.renderOffscreen(target, scene, cam, style);
        auto cpuImage = target.read();
        ASSERT_TRUE(g.gpuDriven) << name;
        ASSERT_FALSE(h.gpuDriven) << name;
        ASSERT_TRUE(h.cpuCulled) << name;

        // The draws recorded are the reference's visible objects.
        gpu::CullUniforms u = render::cullUniforms(cam, target.width(), target.height(), style.edges.lod,
                                                   uint32_t(objects.size()), true, true, render::strokeReachPx(style.edges),
                                                   render::maxTiltDeg(style.edges), render::strokeReachM(style.edges));
        render::setShadowReach(u, style.shadows, render::lightDirection(style.light, cam));  // as the baseline does
        uint32_t faces = 0, edgeDraws = 0, edges = 0, borderline = 0;
        for (const auto& o : objects) {
            render::CullResult r = render::cullObject(o, u);
            borderline += r.borderline;
            uint32_t word = baselines::cpuObjectLod(o, o, u, r);
            faces += r.visible && o.indexCount > 0;
            if (r.visible && (word & OBJECT_LOD_TIER_MASK) != TIER_CULLED) {
                ++edgeDraws;
                edges += o.edgeCount;
            }
        }
        EXPECT_EQ(h.cull.faceDraws, faces) << name;
        EXPECT_EQ(h.cull.edgeDraws, edgeDraws) << name;
        EXPECT_EQ(h.cull.edgesDrawn, edges) << name;
        EXPECT_EQ(h.edgesSubmitted, edges) << name;
        EXPECT_EQ(h.cull.faceDraws + h.cull.frustumCulled + h.cull.generalizedAway, objects.size()) << name;
        // ... and what the GPU kept (the same rules; rounding may flip borderline objects).
        if (borderline == 0) {
            EXPECT_EQ(h.cull.faceDraws, g.cull.faceDraws) << name;
            EXPECT_EQ(h.cull.edgeDraws, g.cull.edgeDraws) << name;
            EXPECT_EQ(h.cull.fullTier, g.cull.fullTier) << name;
            EXPECT_EQ(h.cull.middleTier, g.cull.middleTier) << name;
            EXPECT_EQ(h.cull.prismsDrawn, g.cull.prismsDrawn) << name;
        }
        culledSomewhere += h.cull.frustumCulled;
        middleSomewhere += h.cull.middleTier;

        // The same image: same objects, same order, same LOD words.
        EXPECT_EQ(differingPixels(gpuImage, cpuImage, 0.0f), 0u) << name;
    }
    EXPECT_GT(culledSomewhere, 500u);  // the cameras exercise the frustum test ...
    EXPECT_GT(middleSomewhere, 10u);   // ... and the middle LOD tier
}

TEST_F(CpuCull, LodWordsMatchTheCullPass) {
    // The host's LOD word (tier, faces bit, fade) equals cull.comp's, object by object.
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = city::meshCity(cpuCullCity());
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    baselines::CpuCuller culler(ctx, scene);  // its bounds read back from the GPU
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    ASSERT_EQ(culler.objects().size(), objects.size());
    EXPECT_EQ(std::memcmp(culler.objects().data(), objects.data(), objects.size() * sizeof(gpu::GpuObject)), 0);
    render::EdgeLodStyle lod;
    lod.generalizeDistance = 800.0f;
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(cpuCullCity()), 16.0f / 9.0f);
    gpu::CullUniforms u = render::cullUniforms(cam, 640, 360, lod, uint32_t(objects.size()), true, true);
    ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
    std::vector<uint32_t> gpuWords = pass.objectLod(0);
    size_t compared = 0, fading = 0;
    for (size_t i = 0; i < objects.size(); ++i) {
        render::CullResult r = render::cullObject(objects[i], u);
        if (r.borderline || !r.visible) continue;
        ++compared;
        uint32_t cpu = baselines::cpuObjectLod(objects[i], objects[i], u, r);
        fading += (cpu >> 16) != 0 && (cpu >> 16) != 0xffff;
        EXPECT_EQ(cpu, gpuWords[i]) << "object " << i;
    }
    EXPECT_GT(compared, 100u);
    EXPECT_GT(fading, 0u);  // the fade band is exercised
}

}  // namespace
