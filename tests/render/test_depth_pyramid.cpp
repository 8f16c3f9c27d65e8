// The depth pyramid: every texel is the farthest depth (reversed Z: the
// minimum) of the texels or pixels below it, so occlusion tests against it
// are conservative.
#include "test_support.hpp"

#include "render/depth_pyramid.hpp"
#include "shared_types.h"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/buffer.hpp"

#include <algorithm>

using namespace vedute;

namespace {

class DepthPyramid : public test::GpuTest {};

// Looking at the box at the origin from its front left, with sky around it.
render::Camera boxCamera() {
    render::Camera cam;
    cam.eye = {25, -60, 10};
    cam.target = {-5, 0, 10};
    cam.fovYDeg = 40.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 500.0f;
    return cam;
}

TEST_F(DepthPyramid, EachTexelIsTheFarthestDepthBelowIt) {
    vk::Context& ctx = test::gpu();
    // A box filling the left part of a 200x120 view; sky (depth 0) elsewhere.
    city::CityMesh mesh;
    city::meshBuilding(test::boxBuilding({0, 0}, {20, 20}, 20.0f), 0, mesh);
    render::SceneBuffers scene(ctx, mesh);
    for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
        render::OffscreenTarget target(ctx, 200, 120, samples);
        render::Renderer renderer(ctx, target.formats());
        renderer.settings().occlusion = false;
        renderer.renderOffscreen(target, scene, boxCamera(), test::testStyle());

        render::DepthPyramid pyramid(ctx, target.depth());
        EXPECT_EQ(pyramid.width(), 64u);   // half of 128, the largest power of two in 200
        EXPECT_EQ(pyramid.height(), 32u);  // half of 64
        EXPECT_EQ(pyramid.levels(), 7u);   // 64 .. 1
        std::vector<VkDeviceSize> offsets;
        VkDeviceSize total = 0;
        for (uint32_t l = 0; l < pyramid.levels(); ++l) {
            offsets.push_back(total);
            total += VkDeviceSize(std::max(64u >> l, 1u)) * std::max(32u >> l, 1u) * 4;
        }
        vk::Buffer rb(ctx, total, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "pyramid read-back");
        ctx.submitAndWait([&](VkCommandBuffer cmd) {
            pyramid.build(cmd);
            vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            for (uint32_t l = 0; l < pyramid.levels(); ++l) {
                VkBufferImageCopy r{};
                r.bufferOffset = offsets[l];
                r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
                r.imageExtent = {std::max(64u >> l, 1u), std::max(32u >> l, 1u), 1};
                vkCmdCopyImageToBuffer(cmd, pyramid.image(), VK_IMAGE_LAYOUT_GENERAL, rb.get(), 1, &r);
            }
            vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        rb.invalidate();
        const float* d = static_cast<const float*>(rb.mapped());
        auto at = [&](uint32_t l, uint32_t x, uint32_t y) {
            return d[offsets[l] / 4 + size_t(y) * std::max(64u >> l, 1u) + x];
        };
        // Level 0 sees both the box (depth > 0) and the sky (0).
        uint32_t boxTexels = 0, skyTexels = 0;
        for (uint32_t y = 0; y < 32; ++y)
            for (uint32_t x = 0; x < 64; ++x) {
                float v = at(0, x, y);
                EXPECT_GE(v, 0.0f);
                EXPECT_LE(v, 1.0f);
                (v > 0.0f ? boxTexels : skyTexels)++;
            }
        EXPECT_GT(boxTexels, 100u) << samples << " samples";
        EXPECT_GT(skyTexels, 100u) << samples << " samples";
        // Every coarser texel is exactly the minimum of its 2x2 children.
        for (uint32_t l = 1; l < pyramid.levels(); ++l) {
            const uint32_t w = std::max(64u >> l, 1u), h = std::max(32u >> l, 1u);
            const uint32_t cw = std::max(64u >> (l - 1), 1u), ch = std::max(32u >> (l - 1), 1u);
            for (uint32_t y = 0; y < h; ++y)
                for (uint32_t x = 0; x < w; ++x) {
                    float m = 1.0f;
                    for (uint32_t dy = 0; dy < 2; ++dy)
                        for (uint32_t dx = 0; dx < 2; ++dx)
                            m = std::min(m, at(l - 1, std::min(2 * x + dx, cw - 1), std::min(2 * y + dy, ch - 1)));
                    ASSERT_EQ(at(l, x, y), m) << "level " << l << " texel " << x << "," << y;
                }
        }
        EXPECT_EQ(at(pyramid.levels() - 1, 0, 0), 0.0f) << "the top holds the farthest: the sky";
    }
}

// A 720p target: the pyramid stops at PYRAMID_MAX_LEVELS (512x256 .. 8x4,
// not down to 1x1), built by many workgroups of one dispatch; every texel
// of every level, across the workgroups' tile borders, is still the
// minimum of its children.
TEST_F(DepthPyramid, A720pPyramidStopsAtItsDeepestTestedLevelAndStaysExact) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh;
    city::meshBuilding(test::boxBuilding({0, 0}, {20, 20}, 20.0f), 0, mesh);
    city::meshBuilding(test::boxBuilding({-30, 25}, {12, 30}, 35.0f), 1, mesh);
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, 1280, 720, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.settings().occlusion = false;
    renderer.renderOffscreen(target, scene, boxCamera(), test::testStyle());

    render::DepthPyramid pyramid(ctx, target.depth());
    ASSERT_EQ(pyramid.width(), 512u);
    ASSERT_EQ(pyramid.height(), 256u);
    EXPECT_EQ(pyramid.levels(), PYRAMID_MAX_LEVELS);
    EXPECT_LT(pyramid.levels(), 10u) << "a full chain would have 10 levels";
    const uint32_t W = pyramid.width(), H = pyramid.height();
    std::vector<VkDeviceSize> offsets;
    VkDeviceSize total = 0;
    for (uint32_t l = 0; l < pyramid.levels(); ++l) {
        offsets.push_back(total);
        total += VkDeviceSize(std::max(W >> l, 1u)) * std::max(H >> l, 1u) * 4;
    }
    vk::Buffer rb(ctx, total, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "pyramid read-back");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        pyramid.build(cmd);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        for (uint32_t l = 0; l < pyramid.levels(); ++l) {
            VkBufferImageCopy r{};
            r.bufferOffset = offsets[l];
            r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
            r.imageExtent = {std::max(W >> l, 1u), std::max(H >> l, 1u), 1};
            vkCmdCopyImageToBuffer(cmd, pyramid.image(), VK_IMAGE_LAYOUT_GENERAL, rb.get(), 1, &r);
        }
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    rb.invalidate();
    const float* d = static_cast<const float*>(rb.mapped());
    auto at = [&](uint32_t l, uint32_t x, uint32_t y) { return d[offsets[l] / 4 + size_t(y) * (W >> l) + x]; };
    uint32_t near = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) near += at(0, x, y) > 0.0f;
    EXPECT_GT(near, W * H / 20) << "the boxes cover part of level 0";
    EXPECT_LT(near, W * H) << "and the sky the rest";
    for (uint32_t l = 1; l < pyramid.levels(); ++l)
        for (uint32_t y = 0; y < (H >> l); ++y)
            for (uint32_t x = 0; x < (W >> l); ++x) {
                float m = std::min(std::min(at(l - 1, 2 * x, 2 * y), at(l - 1, 2 * x + 1, 2 * y)),
                                   std::min(at(l - 1, 2 * x, 2 * y + 1), at(l - 1, 2 * x + 1, 2 * y + 1)));
                ASSERT_EQ(at(l, x, y), m) << "level " << l << " texel " << x << "," << y;
            }
}

}  // namespace
