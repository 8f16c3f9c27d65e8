// Renderer::addPass: a pass appended to the frame runs where asked (by
// default just before the read-back, so what it draws is in the pixels).
#include "test_support.hpp"

#include "core/error.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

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

}  // namespace
