// Renderer plumbing: deferred deletion runs in frame order, GPU timestamps
// report the passes, repeated frames are identical.
#include "test_support.hpp"

#include "baselines/baseline.hpp"
#include "render/edge_pass.hpp"

#include "core/error.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/deletion_queue.hpp"

#include <vector>

using namespace vedute;

namespace {

TEST(DeletionQueue, RunsDeletersOnceTheirFrameCompleted) {
    std::vector<int> ran;
    {
        vk::DeletionQueue q;
        q.push(1, [&] { ran.push_back(1); });
        q.push(2, [&] { ran.push_back(2); });
        q.push(3, [&] { ran.push_back(3); });
        q.collect(0);
        EXPECT_TRUE(ran.empty());
        q.collect(2);
        EXPECT_EQ(ran, (std::vector<int>{1, 2}));
        EXPECT_EQ(q.pending(), 1u);
    }  // the destructor flushes the rest
    EXPECT_EQ(ran, (std::vector<int>{1, 2, 3}));
}

city::CityMesh box() {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {10, 10}, 10.0f), 0, m);
    return m;
}

class Renderer : public test::GpuTest {};

// Looking down at box() from the south-east.
render::Camera boxCamera() {
    render::Camera cam;
    cam.eye = {30, -30, 30};
    cam.target = {0, 0, 5};
    return cam;
}

TEST_F(Renderer, TimestampsReportTheTonePassAndFramesRepeatExactly) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, box());
    render::OffscreenTarget target(ctx, 64, 48, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Camera cam = boxCamera();
    render::Style style = test::testStyle();
    std::vector<float> first;
    for (int i = 0; i < 3; ++i) {  // more frames than frames in flight: slots are reused
        render::FrameStats s = renderer.renderOffscreen(target, scene, cam, style);
        // The first frame has no history of what was visible: one cull and
        // one face pass. Then two-phase occlusion culling: early cull and
        // faces, depth pyramid, late cull and faces. Then, the camera still,
        // one phase again from that visibility. Then the read-back (no
        // edges in this style).
        const std::vector<std::string> names =
            i != 1 ? std::vector<std::string>{"cull", "tone", "readback"}
                   : std::vector<std::string>{"cull", "tone", "hiz", "cull_late", "tone_late", "readback"};
        ASSERT_EQ(s.passes.size(), names.size());
        for (size_t k = 0; k < names.size(); ++k) EXPECT_EQ(s.passes[k].name, names[k]);
        EXPECT_GT(s.passes[1].ms + (i != 1 ? 0.0 : s.passes[4].ms), 0.0);
        double sum = 0;
        for (const auto& p : s.passes) sum += p.ms;
        EXPECT_LE(sum, s.wallMs * 1.01 + 0.05);  // GPU passes fit in the frame
        EXPECT_TRUE(s.gpuDriven);
        EXPECT_EQ(s.cull.faceDraws, 1u);  // the one box is in view
        EXPECT_EQ(s.trianglesSubmitted, scene.indexCount() / 3);
        auto img = target.read();
        if (i == 0) first = img.pixels;
        else EXPECT_EQ(img.pixels, first) << "frame " << i << " differs from frame 0";
    }
    EXPECT_EQ(renderer.frameNumber(), 3u);
}

TEST_F(Renderer, MultisampledTargetsResolve) {
    vk::Context& ctx = test::gpu();
    render::Camera cam = boxCamera();
    render::Style style = test::testStyle();
    auto img = test::renderMesh(box(), cam, style, 64, 48, 4);
    // The background stays exactly the sky; the centre is a building face.
    EXPECT_NEAR(img.at(0, 0)[0], style.sky.r, 2e-3f);
    EXPECT_GT(std::abs(img.at(32, 24)[0] - style.sky.r), 0.01f);
    (void)ctx;
}

}  // namespace

namespace {

TEST_F(Renderer, AFrameThatFailsToRecordDoesNotHangTheNext) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, box());  // no pre-expanded edge buffer
    render::OffscreenTarget target(ctx, 32, 32, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Camera cam = boxCamera();
    render::Style style = test::testStyle();
    style.edges.enabled = true;
    baselines::install("expanded", renderer);
    for (int i = 0; i < 3; ++i) EXPECT_THROW(renderer.renderOffscreen(target, scene, cam, style), Error);
    renderer.replacePass("edges", std::make_unique<render::EdgePass>(ctx, renderer.frameLayout(), renderer.formats()));
    for (int i = 0; i < 3; ++i) EXPECT_NO_THROW(renderer.renderOffscreen(target, scene, cam, style));
}

}  // namespace

namespace {

TEST_F(Renderer, PipelinedFramesReportStatisticsAFrameLate) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, box());
    render::OffscreenTarget target(ctx, 64, 48, VK_SAMPLE_COUNT_1_BIT);
    render::Camera cam = boxCamera();
    render::Style style = test::testStyle();
    // The reference: one waited frame.
    render::Renderer reference(ctx, target.formats());
    const render::FrameStats want = reference.renderOffscreen(target, scene, cam, style);
    const auto wantPixels = target.read().pixels;

    render::Renderer renderer(ctx, target.formats());
    uint64_t lastSeen = 0;
    int reports = 0;
    for (int i = 1; i <= 6; ++i) {
        std::optional<render::FrameStats> s = renderer.submitOffscreen(target, scene, cam, style);
        EXPECT_EQ(renderer.frameNumber(), uint64_t(i));
        if (!s) continue;
        ++reports;
        EXPECT_LE(s->frame, uint64_t(i)) << "only frames already submitted (the newest only if already done)";
        EXPECT_GT(s->frame, lastSeen) << "newer every time";
        lastSeen = s->frame;
        EXPECT_EQ(s->cull.faceDraws, want.cull.faceDraws);
        // The reference is a first frame (one face pass); the second has
        // history and two phases; the later ones, the camera still, one
        // phase from the second's visibility.
        if (s->frame == 2) EXPECT_EQ(s->passes.size(), want.passes.size() + 3);
        else EXPECT_EQ(s->passes.size(), want.passes.size());
        EXPECT_GT(s->gpuMs, 0.0);
    }
    EXPECT_GE(reports, 2);  // the slot reused two frames later was waited for, at the latest
    // The last frame's statistics: from finish(), unless the frame was
    // already done when the loop's last submit looked (tiny frames on a fast device).
    std::optional<render::FrameStats> last = renderer.finish();
    if (lastSeen < 6) {
        ASSERT_TRUE(last);
        EXPECT_EQ(last->frame, 6u);
    } else {
        EXPECT_FALSE(last) << "frame 6 was returned already";
    }
    EXPECT_FALSE(renderer.finish()) << "nothing new";
    EXPECT_EQ(target.read().pixels, wantPixels);
}

}  // namespace

namespace {

// A pipelined frame still pending when a waited frame of another scene
// replaces the cull pass: its statistics are read before that pass goes.
TEST_F(Renderer, PendingPipelinedStatisticsSurviveASceneChange) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers one(ctx, box());
    city::CityMesh twoBoxes = box();
    city::meshBuilding(test::boxBuilding({20, 0}, {10, 10}, 10.0f), 1, twoBoxes);
    render::SceneBuffers two(ctx, twoBoxes);
    render::OffscreenTarget target(ctx, 64, 48, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Camera cam;
    cam.eye = {30, -60, 40};
    cam.target = {10, 0, 5};
    render::Style style = test::testStyle();
    // Frame 1 may already be done when its own submit polls.
    std::optional<render::FrameStats> first = renderer.submitOffscreen(target, one, cam, style);
    const render::FrameStats waited = renderer.renderOffscreen(target, two, cam, style);
    EXPECT_EQ(waited.frame, 2u);
    EXPECT_EQ(waited.cull.faceDraws, 2u);
    if (!first) first = renderer.finish();  // else finish() has nothing new
    ASSERT_TRUE(first.has_value()) << "frame 1's statistics were lost";
    EXPECT_EQ(first->frame, 1u);
    EXPECT_EQ(first->cull.faceDraws, 1u) << "frame 1's own cull pass, read before it was replaced";
    EXPECT_FALSE(renderer.finish().has_value());
}

TEST(DeviceLost, AFrameOnALostDeviceIsAOneLineErrorWithItsOwnExitCode) {
    vk::ContextOptions o;
    o.validate = true;
    o.loseDeviceAtWait = 1;  // whichever wait comes first: an upload's or the frame's
    vk::Context ctx(o);
    std::string msg;
    int code = 0;
    try {
        render::SceneBuffers scene(ctx, box());
        render::OffscreenTarget target(ctx, 64, 48, VK_SAMPLE_COUNT_1_BIT);
        render::Renderer renderer(ctx, target.formats());
        (void)renderer.renderOffscreen(target, scene, boxCamera(), test::testStyle());
    } catch (const Error& e) {
        msg = e.what();
        code = e.exitCode();
    }
    EXPECT_EQ(code, kExitDeviceLost) << msg;
    EXPECT_NE(msg.find("the Vulkan device was lost (VK_ERROR_DEVICE_LOST in vkWaitForFences)"), std::string::npos)
        << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(ctx.validationErrors(), 0u) << "tearing down after the loss is valid";
}

TEST(DeviceMemory, ATargetOverTheBudgetIsAOneLineErrorAndTheDeviceGoesOn) {
    vk::ContextOptions o;
    o.validate = true;
    o.memoryBudget = uint64_t(48) << 20;
    vk::Context ctx(o);
    std::string msg;
    int code = 0;
    try {
        render::OffscreenTarget big(ctx, 4096, 4096, render::supportedSamples(ctx, 4));
    } catch (const Error& e) {
        msg = e.what();
        code = e.exitCode();
    }
    EXPECT_EQ(code, kExitDeviceMemory) << msg;
    EXPECT_NE(msg.find("does not fit in device memory: needs "), std::string::npos) << msg;
    EXPECT_NE(msg.find("of 48 MiB"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(ctx.allocatedBytes(), 0u) << "what was allocated before the failure is freed";
    // Within the budget the same context renders.
    render::SceneBuffers scene(ctx, box());
    render::OffscreenTarget target(ctx, 64, 48, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Camera cam = boxCamera();
    const render::FrameStats s = renderer.renderOffscreen(target, scene, cam, test::testStyle());
    EXPECT_EQ(s.cull.faceDraws, 1u);
    EXPECT_EQ(ctx.validationErrors(), 0u);
}

}  // namespace

