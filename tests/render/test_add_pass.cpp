// What a viewer needs of the renderer: Renderer::addPass (a pass appended
// to the frame runs where asked, by default just before the read-back, so
// what it draws is in the pixels), and the frame's colour blitted to an
// 8-bit sRGB image (a swapchain image) with the same values the 8-bit
// read-back gives.
#include "test_support.hpp"

#include "core/error.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

using namespace vedute;

namespace {

// Clears a rectangle of the target to red inside the frame's rendering.
class MarkerPass final : public render::FramePass {
public:
    explicit MarkerPass(VkRect2D rect) : rect_(rect) {}
    const char* name() const override { return "marker"; }
    bool rendersToTarget() const override { return true; }
    std::vector<render::ResourceUse> uses(const render::FrameContext&) const override { return {}; }
    void record(render::FrameContext& f) override {
        f.beginRendering();
        VkClearAttachment a{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
        a.clearValue.color = {{1.0f, 0.0f, 0.0f, 1.0f}};
        VkClearRect r{rect_, 0, 1};
        vkCmdClearAttachments(f.cmd, 1, &a, 1, &r);
        f.endRendering();
    }

private:
    VkRect2D rect_;
};

city::CityMesh box() {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {10, 10}, 10.0f), 0, m);
    return m;
}

render::Camera boxCamera() {
    render::Camera cam;
    cam.eye = {30, -30, 30};
    cam.target = {0, 0, 5};
    return cam;
}

class AddPass : public test::GpuTest {};

TEST_F(AddPass, APassAddedByDefaultRunsLastBeforeTheReadbackAndItsPixelsAreRead) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, box());
    render::OffscreenTarget target(ctx, 64, 48, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    const render::Camera cam = boxCamera();
    render::Style style = test::testStyle();
    style.edges.enabled = true;  // the marker comes after the edges too
    renderer.renderOffscreen(target, scene, cam, style);
    const image::ImageRGBA before = target.read();

    const VkRect2D rect{{8, 4}, {20, 10}};
    renderer.addPass(std::make_unique<MarkerPass>(rect));
    render::FrameStats s = renderer.renderOffscreen(target, scene, cam, style);
    ASSERT_GE(s.passes.size(), 3u);
    EXPECT_EQ(s.passes[s.passes.size() - 3].name, "edges");
    EXPECT_EQ(s.passes[s.passes.size() - 2].name, "marker");
    EXPECT_EQ(s.passes.back().name, "readback");
    const image::ImageRGBA after = target.read();
    size_t red = 0, sameOutside = 0, outside = 0;
    for (uint32_t y = 0; y < 48; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            const bool in = x >= 8 && x < 28 && y >= 4 && y < 14;
            const float* p = after.at(x, y);
            if (in) red += p[0] == 1.0f && p[1] == 0.0f && p[2] == 0.0f;
            else {
                ++outside;
                sameOutside += std::equal(p, p + 4, before.at(x, y));
            }
        }
    EXPECT_EQ(red, 200u) << "the marker's rectangle is red";
    EXPECT_EQ(sameOutside, outside) << "the rest of the frame is as without the pass";
}

TEST_F(AddPass, APassGoesBeforeTheNamedPassAndAnUnknownNameIsAnError) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, box());
    render::OffscreenTarget target(ctx, 32, 32, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.addPass(std::make_unique<MarkerPass>(VkRect2D{{0, 0}, {4, 4}}), "tone");
    render::FrameStats s = renderer.renderOffscreen(target, scene, boxCamera(), test::testStyle());
    ASSERT_GE(s.passes.size(), 3u);
    EXPECT_EQ(s.passes[0].name, "cull");
    EXPECT_EQ(s.passes[1].name, "marker");
    EXPECT_EQ(s.passes[2].name, "tone");
    EXPECT_NE(test::errorOf([&] { renderer.addPass(std::make_unique<MarkerPass>(VkRect2D{}), "nope"); })
                  .find("no pass named 'nope'"),
              std::string::npos);
}

class PresentBlit : public test::GpuTest {};

// The blit a viewer presents with: into a B8G8R8A8_SRGB image (the usual
// swapchain format), read back, against the frame's 8-bit read-back.
TEST_F(PresentBlit, BlitToAnSrgbImageMatchesTheEightBitReadback) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, box());
    const uint32_t w = 64, h = 48;
    render::OffscreenTarget target(ctx, w, h, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.renderOffscreen(target, scene, boxCamera(), test::testStyle());

    vk::Image dst(ctx, {w, h, VK_FORMAT_B8G8R8A8_SRGB, VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT},  // (vk::Image makes a view)
                  "blit test image");
    vk::Buffer out(ctx, VkDeviceSize(w) * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "blit test");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        vk::imageBarrier(cmd, dst.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_BLIT_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT);
        target.blitColorTo(cmd, dst.get(), w, h);
        vk::imageBarrier(cmd, dst.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {w, h, 1};
        vkCmdCopyImageToBuffer(cmd, dst.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, out.get(), 1, &region);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                          VK_ACCESS_2_HOST_READ_BIT);
    });
    out.invalidate();
    const auto* bgra = static_cast<const uint8_t*>(out.mapped());
    const image::Image8 ref = target.readSrgb8();
    // Tolerance: 1 of 255 per channel (the device's float-to-sRGB rounding
    // against the read-back's table), and the same image: colours vary.
    int worst = 0, distinct = 0;
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(bgra[i * 4 + 2 - c]) - int(ref.rgb[i * 3 + c])));
        if (ref.rgb[i * 3] != ref.rgb[0]) ++distinct;
    }
    EXPECT_LE(worst, 1);
    EXPECT_GT(distinct, 100);  // the box is in the frame, not a blank image compared with a blank one
}

}  // namespace
