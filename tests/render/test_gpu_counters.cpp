// The device-memory total of vk::Context (every vk::Buffer and vk::Image
// counted while it lives) and the renderer's per-pass pipeline statistics.
#include "test_support.hpp"

#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/buffer.hpp"
#include "vk/image.hpp"
#include "vk/pipeline_stats.hpp"

#include <optional>

namespace {

using namespace vedute;

class GpuCounters : public test::GpuTest {};

TEST_F(GpuCounters, BuffersAndImagesAreCountedWhileTheyLive) {
    vk::Context& ctx = test::gpu();
    const uint64_t before = ctx.allocatedBytes();
    ctx.resetPeakAllocated();
    EXPECT_EQ(ctx.peakAllocatedBytes(), before);
    uint64_t withBoth = 0;
    {
        vk::Buffer b(ctx, 1 << 20, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::DeviceLocal, "test buffer");
        const uint64_t withBuffer = ctx.allocatedBytes();
        EXPECT_GE(withBuffer, before + (1u << 20));
        vk::ImageDesc d;
        d.width = d.height = 256;
        d.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
        std::optional<vk::Image> img(std::in_place, ctx, d, "test image");
        withBoth = ctx.allocatedBytes();
        EXPECT_GE(withBoth, withBuffer + 256u * 256u * 4u);
        img.reset();
        EXPECT_EQ(ctx.allocatedBytes(), withBuffer);
        // Moving a buffer moves its count, once.
        vk::Buffer moved = std::move(b);
        EXPECT_EQ(ctx.allocatedBytes(), withBuffer);
        vk::Buffer other(ctx, 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "test buffer 2");
        other = std::move(moved);  // frees other's own memory
        EXPECT_EQ(ctx.allocatedBytes(), withBuffer);
    }
    EXPECT_EQ(ctx.allocatedBytes(), before);
    EXPECT_GE(ctx.peakAllocatedBytes(), withBoth);
    ctx.resetPeakAllocated();
    EXPECT_EQ(ctx.peakAllocatedBytes(), before);
}

TEST_F(GpuCounters, RendererReportsPipelineStatisticsPerPass) {
    vk::Context& ctx = test::gpu();
    if (!ctx.features().pipelineStatistics) GTEST_SKIP() << "device has no pipelineStatisticsQuery";
    city::CityMesh mesh;
    for (int i = 0; i < 4; ++i) city::meshBuilding(test::boxBuilding({float(i) * 20.0f, 0.0f}, {10, 10}, 12), i, mesh);
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, 96, 64, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.settings().occlusion = false;  // one tone pass
    render::Style style = test::testStyle();
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye,
                                              render::framingOfBox(mesh.boundsMin, mesh.boundsMax), 1.5f);
    for (bool gpuDriven : {false, true}) {
        renderer.settings().culling = gpuDriven;
        render::FrameStats s = renderer.renderOffscreen(target, scene, cam, style);
        ASSERT_FALSE(s.pipeline.empty());
        const vk::PipelineCounts tone = vk::passCounts(s.pipeline, "tone");
        // Every object in view: the tone pass assembles every triangle once.
        EXPECT_EQ(tone.inputAssemblyPrimitives, mesh.indices.size() / 3) << gpuDriven;
        EXPECT_GT(tone.vertexInvocations, 0u);
        EXPECT_GT(tone.fragmentInvocations, 0u);
        EXPECT_LE(tone.fragmentInvocations, 96u * 64u * 4u);
        EXPECT_EQ(tone.computeInvocations, 0u);
        if (gpuDriven) {
            EXPECT_GE(vk::passCounts(s.pipeline, "cull").computeInvocations, 4u);
        }
        const vk::PipelineCounts all = vk::total(s.pipeline);
        EXPECT_GE(all.fragmentInvocations, tone.fragmentInvocations);
    }
}

}  // namespace
