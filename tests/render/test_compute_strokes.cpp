// Issue 14: the compute stroke path (strokes binned into screen tiles and
// rasterized by a workgroup per tile) draws the quad path's strokes: on a
// generated city, with stroke textures and jitter (pencil, charcoal), hidden dashed
// edges (blueprint) and LOD tiers from the cull pass, from direct draws and
// from the cull pass's indirect commands, the 8-bit sRGB images agree:
// per channel |difference| <= 2/255 on >= 99.9 % of the pixels, and more
// than 64/255 on at most 0.01 % (rasterization rules at the quads' edges
// differ: llvmpipe snaps corners to 1/256 px and uses a top-left rule, the
// compute path tests pixel centres against the exact corners, and the
// interpolated depth can differ by an ulp at a tie, so an outline pixel may
// be in one image only; a wrong tile size, a missing depth test or strokes
// out of order differ on far more pixels than that).
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"

#include <algorithm>
#include <cstdlib>

using namespace vedute;

namespace {

class ComputeStrokes : public test::GpuTest {};

struct Difference {
    size_t pixels = 0;   // of the image
    size_t beyond = 0;   // pixels with a channel more than kClose apart
    size_t far = 0;      // more than kFar apart
    int largest = 0;     // the largest channel difference (0..255)
};

constexpr int kClose = 2;            // of 255, per channel
constexpr double kCloseShare = 0.999;  // of the pixels at least (seen: all but 5 of 76,800)
constexpr int kFar = 64;             // of 255: a stroke pixel in one image only
constexpr double kFarShare = 1e-4;   // of the pixels at most (seen: 1, a depth tie seen from above)

Difference compare(const image::Image8& a, const image::Image8& b) {
    Difference d;
    d.pixels = size_t(a.width) * a.height;
    for (size_t i = 0; i < d.pixels; ++i) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgb[i * 3 + c]) - int(b.rgb[i * 3 + c])));
        d.beyond += m > kClose;
        d.far += m > kFar;
        d.largest = std::max(d.largest, m);
    }
    return d;
}

size_t differing(const image::Image8& a, const image::Image8& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3)
        n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
    return n;
}

struct Scene {
    city::City city;
    city::CityMesh mesh;
    Scene() {
        city::GeneratorConfig cfg;
        cfg.buildings = 300;
        cfg.seed = 11;
        city = city::generateCity(cfg);
        mesh = city::meshCity(city);
    }
};

TEST_F(ComputeStrokes, MatchesTheQuadPath) {
    vk::Context& ctx = test::gpu();
    Scene s;
    render::SceneBuffers scene(ctx, s.mesh);
    const render::Framing fr = render::framingOf(s.city);
    render::OffscreenTarget target(ctx, 320, 240, VK_SAMPLE_COUNT_1_BIT);
    ASSERT_TRUE(target.storageColor()) << ctx.deviceName();
    render::Renderer quads(ctx, target.formats()), compute(ctx, target.formats());
    compute.settings().strokes = render::StrokePath::Compute;
    // Occlusion depends on the previous frame: compare frame by frame.
    quads.settings().occlusion = compute.settings().occlusion = false;
    for (const char* styleName : {"pencil", "blueprint", "charcoal"}) {
        const render::Style style = render::loadStyle(styleName);
        render::Style faces = style;
        faces.edges.enabled = false;
        for (bool culling : {false, true}) {
            for (auto preset : {render::CameraPreset::Oblique, render::CameraPreset::Street,
                                render::CameraPreset::Top}) {
                const render::Camera cam = render::presetCamera(preset, fr, 4.0f / 3.0f);
                quads.settings().culling = compute.settings().culling = culling;
                const std::string what = std::string(styleName) + (culling ? " GPU-driven " : " direct ") +
                                         render::cameraPresetName(preset);
                const render::FrameStats sq = quads.renderOffscreen(target, scene, cam, style);
                const image::Image8 byQuads = target.readSrgb8();
                const render::FrameStats sc = compute.renderOffscreen(target, scene, cam, style);
                const image::Image8 byCompute = target.readSrgb8();
                quads.renderOffscreen(target, scene, cam, faces);
                const image::Image8 noStrokes = target.readSrgb8();

                EXPECT_FALSE(sq.computeStrokes) << what;
                ASSERT_TRUE(sc.computeStrokes) << what;
                EXPECT_FALSE(sc.strokeBins.overflow) << what;
                EXPECT_GT(sc.strokeBins.drawn, 0u) << what;
                EXPECT_LE(sc.strokeBins.drawn, sc.strokeBins.submitted) << what;
                if (culling) {
                    EXPECT_EQ(sq.cull.edgesDrawn, sc.cull.edgesDrawn) << what;
                }
                // The strokes are there to compare (so an empty compute output would not pass).
                EXPECT_GT(differing(byQuads, noStrokes), 300u) << what;
                const Difference d = compare(byQuads, byCompute);
                EXPECT_GE(double(d.pixels - d.beyond), kCloseShare * double(d.pixels))
                    << what << ": " << d.beyond << " of " << d.pixels << " pixels differ by more than " << kClose;
                EXPECT_LE(double(d.far), kFarShare * double(d.pixels))
                    << what << ": " << d.far << " pixels differ by more than " << kFar << ", largest " << d.largest;
            }
        }
    }
}

TEST_F(ComputeStrokes, DrawsTheSameImageEveryFrame) {
    // The tiles' lists are filled by atomics in any order and sorted back
    // into draw order: two frames are bit-identical.
    vk::Context& ctx = test::gpu();
    Scene s;
    render::SceneBuffers scene(ctx, s.mesh);
    render::OffscreenTarget target(ctx, 320, 240, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer compute(ctx, target.formats());
    compute.settings().strokes = render::StrokePath::Compute;
    compute.settings().occlusion = false;
    const render::Camera cam =
        render::presetCamera(render::CameraPreset::Oblique, render::framingOf(s.city), 4.0f / 3.0f);
    const render::Style style = render::loadStyle("pencil");
    compute.renderOffscreen(target, scene, cam, style);
    const image::Image8 first = target.readSrgb8();
    for (int i = 0; i < 3; ++i) {
        compute.renderOffscreen(target, scene, cam, style);
        EXPECT_EQ(differing(first, target.readSrgb8()), 0u) << "frame " << i + 2;
    }
}

TEST_F(ComputeStrokes, FallsBackToQuadsWhenMultisampled) {
    vk::Context& ctx = test::gpu();
    const VkSampleCountFlagBits samples = render::supportedSamples(ctx, 4);
    if (samples == VK_SAMPLE_COUNT_1_BIT) GTEST_SKIP() << ctx.deviceName() << " has no multisampling";
    Scene s;
    render::SceneBuffers scene(ctx, s.mesh);
    render::OffscreenTarget target(ctx, 160, 120, samples);
    render::Renderer quads(ctx, target.formats()), compute(ctx, target.formats());
    compute.settings().strokes = render::StrokePath::Compute;
    quads.settings().occlusion = compute.settings().occlusion = false;
    const render::Camera cam =
        render::presetCamera(render::CameraPreset::Oblique, render::framingOf(s.city), 4.0f / 3.0f);
    const render::Style style = render::loadStyle("pencil");
    quads.renderOffscreen(target, scene, cam, style);
    const image::Image8 byQuads = target.readSrgb8();
    const render::FrameStats sc = compute.renderOffscreen(target, scene, cam, style);
    EXPECT_FALSE(sc.computeStrokes);
    EXPECT_EQ(differing(byQuads, target.readSrgb8()), 0u);
}

}  // namespace
