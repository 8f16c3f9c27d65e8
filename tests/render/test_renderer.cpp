// Renderer plumbing: deferred deletion runs in frame order, GPU timestamps
// report the passes, repeated frames are identical.
#include "test_support.hpp"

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

TEST_F(Renderer, TimestampsReportTheTonePassAndFramesRepeatExactly) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, box());
    render::OffscreenTarget target(ctx, 64, 48, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Camera cam;
    cam.eye = {30, -30, 30};
    cam.target = {0, 0, 5};
    render::Style style = test::testStyle();
    std::vector<float> first;
    for (int i = 0; i < 3; ++i) {  // more frames than frames in flight: slots are reused
        render::FrameStats s = renderer.renderOffscreen(target, scene, cam, style);
        ASSERT_EQ(s.passes.size(), 3u);
        EXPECT_EQ(s.passes[0].name, "cull");
        EXPECT_EQ(s.passes[1].name, "tone");
        EXPECT_EQ(s.passes[2].name, "readback");
        EXPECT_GT(s.passes[1].ms, 0.0);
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
    render::Camera cam;
    cam.eye = {30, -30, 30};
    cam.target = {0, 0, 5};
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
    render::Camera cam;
    cam.eye = {30, -30, 30};
    cam.target = {0, 0, 5};
    render::Style style = test::testStyle();
    style.edges.enabled = true;
    renderer.setEdgeSource(render::EdgeSource::Expanded);
    for (int i = 0; i < 3; ++i) EXPECT_THROW(renderer.renderOffscreen(target, scene, cam, style), Error);
    renderer.setEdgeSource(render::EdgeSource::Pulled);
    for (int i = 0; i < 3; ++i) EXPECT_NO_THROW(renderer.renderOffscreen(target, scene, cam, style));
}

}  // namespace
