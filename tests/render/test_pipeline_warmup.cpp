// The pipeline warm-up (render/pipeline_warmup.hpp) headless, lavapipe with
// validation: a renderer that rendered the warm-up's tiny city first draws
// a scene's first frames (one cull phase, then early and late phases)
// exactly as a fresh renderer does, and the scene's cull pass runs the very
// pipelines the warm-up ran (cull_pipelines.hpp), so their compiled
// variants carry over instead of being compiled again for the scene.
#include "small_city.hpp"
#include "test_support.hpp"

#include "render/cull_pass.hpp"
#include "render/offscreen_target.hpp"
#include "render/pipeline_warmup.hpp"
#include "render/renderer.hpp"
#include "render/style_file.hpp"

#include <vector>

using namespace vedute;

namespace {

constexpr uint32_t kW = 320, kH = 200;

test::SmallCity& city() {
    static test::SmallCity c(150, 3);
    return c;
}

struct Stage {
    render::OffscreenTarget target{test::gpu(), kW, kH, VK_SAMPLE_COUNT_1_BIT};
    render::Renderer renderer{test::gpu(), target.formats()};
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(city().city),
                                              float(kW) / float(kH));
    // The scene's first `frames` frames, each frame's pixels.
    std::vector<std::vector<float>> frames(const render::Style& style, int frames) {
        std::vector<std::vector<float>> out;
        for (int k = 0; k < frames; ++k) {
            renderer.renderOffscreen(target, city().buffers, cam, style);
            out.push_back(target.read().pixels);
        }
        return out;
    }
};

class PipelineWarmUp : public test::GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(PipelineWarmUp, TheFirstFramesAfterItEqualAFreshRenderersFrames) {
    const render::Style style = render::loadStyle(GetParam());
    Stage cold, warm;
    const render::WarmUpResult w = render::warmUpPipelines(warm.renderer, warm.target, style);
    EXPECT_EQ(w.frames, render::kWarmUpFrames);
    const auto expected = cold.frames(style, 3);
    const auto got = warm.frames(style, 3);
    ASSERT_EQ(got.size(), expected.size());
    for (size_t k = 0; k < got.size(); ++k) {
        ASSERT_EQ(got[k].size(), expected[k].size());
        size_t differing = 0;
        for (size_t i = 0; i < got[k].size(); ++i) differing += got[k][i] != expected[k][i];
        EXPECT_EQ(differing, 0u) << "frame " << k + 1 << " of " << GetParam() << ": bit-identical expected";
    }
}

INSTANTIATE_TEST_SUITE_P(Styles, PipelineWarmUp, ::testing::Values("panorama", "ink"));

class PipelineWarmUpCull : public test::GpuTest {};

TEST_F(PipelineWarmUpCull, TheScenesCullPassRunsThePipelinesTheWarmUpRan) {
    const render::Style style = render::loadStyle("panorama");
    Stage st;
    render::warmUpPipelines(st.renderer, st.target, style);
    ASSERT_NE(st.renderer.cullPass(), nullptr);
    const uint64_t warmUpScene = st.renderer.cullPass()->sceneId();
    const auto warmed = st.renderer.cullPass()->pipelines();
    st.frames(style, 1);
    ASSERT_NE(st.renderer.cullPass(), nullptr);
    EXPECT_NE(st.renderer.cullPass()->sceneId(), warmUpScene);
    EXPECT_EQ(st.renderer.cullPass()->sceneId(), city().buffers.id());
    EXPECT_EQ(st.renderer.cullPass()->pipelines().get(), warmed.get());
}

}  // namespace
