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
#include <vector>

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

// Every level of a built pyramid, read back: level l is width(l) x
// height(l) floats, row by row.
struct PyramidLevels {
    std::vector<std::vector<float>> texels;
    std::vector<uint32_t> widths, heights;
    float at(uint32_t l, uint32_t x, uint32_t y) const { return texels[l][size_t(y) * widths[l] + x]; }
};

PyramidLevels readPyramidLevels(vk::Context& ctx, render::DepthPyramid& pyramid) {
    PyramidLevels p;
    std::vector<VkDeviceSize> offsets;
    VkDeviceSize total = 0;
    for (uint32_t l = 0; l < pyramid.levels(); ++l) {
        p.widths.push_back(std::max(pyramid.width() >> l, 1u));
        p.heights.push_back(std::max(pyramid.height() >> l, 1u));
        offsets.push_back(total);
        total += VkDeviceSize(p.widths[l]) * p.heights[l] * 4;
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
            r.imageExtent = {p.widths[l], p.heights[l], 1};
            vkCmdCopyImageToBuffer(cmd, pyramid.image(), VK_IMAGE_LAYOUT_GENERAL, rb.get(), 1, &r);
        }
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    rb.invalidate();
    const float* d = static_cast<const float*>(rb.mapped());
    for (uint32_t l = 0; l < pyramid.levels(); ++l)
        p.texels.emplace_back(d + offsets[l] / 4, d + offsets[l] / 4 + size_t(p.widths[l]) * p.heights[l]);
    return p;
}

// Every texel of every coarser level is exactly the minimum (the farthest,
// reversed Z) of its 2x2 children, edge texels clamped for odd sizes.
void expectEachTexelIsTheMinimumOfItsChildren(const PyramidLevels& p) {
    for (uint32_t l = 1; l < p.texels.size(); ++l)
        for (uint32_t y = 0; y < p.heights[l]; ++y)
            for (uint32_t x = 0; x < p.widths[l]; ++x) {
                float m = 1.0f;
                for (uint32_t dy = 0; dy < 2; ++dy)
                    for (uint32_t dx = 0; dx < 2; ++dx)
                        m = std::min(m, p.at(l - 1, std::min(2 * x + dx, p.widths[l - 1] - 1),
                                             std::min(2 * y + dy, p.heights[l - 1] - 1)));
                ASSERT_EQ(p.at(l, x, y), m) << "level " << l << " texel " << x << "," << y;
            }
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
        const PyramidLevels p = readPyramidLevels(ctx, pyramid);
        // Level 0 sees both the box (depth > 0) and the sky (0).
        uint32_t boxTexels = 0, skyTexels = 0;
        for (uint32_t y = 0; y < 32; ++y)
            for (uint32_t x = 0; x < 64; ++x) {
                float v = p.at(0, x, y);
                EXPECT_GE(v, 0.0f);
                EXPECT_LE(v, 1.0f);
                (v > 0.0f ? boxTexels : skyTexels)++;
            }
        EXPECT_GT(boxTexels, 100u) << samples << " samples";
        EXPECT_GT(skyTexels, 100u) << samples << " samples";
        expectEachTexelIsTheMinimumOfItsChildren(p);
        EXPECT_EQ(p.at(pyramid.levels() - 1, 0, 0), 0.0f) << "the top holds the farthest: the sky";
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
    const PyramidLevels p = readPyramidLevels(ctx, pyramid);
    const uint32_t W = pyramid.width(), H = pyramid.height();
    uint32_t near = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) near += p.at(0, x, y) > 0.0f;
    EXPECT_GT(near, W * H / 20) << "the boxes cover part of level 0";
    EXPECT_LT(near, W * H) << "and the sky the rest";
    expectEachTexelIsTheMinimumOfItsChildren(p);
}

}  // namespace
