// The tone pass's pipeline variants (render/tone_pass.hpp): a frame drawn
// with the variant its style picks equals, bit for bit, the same frame drawn
// with the general shader (every feature's code, chosen by the uniforms):
// the variants only leave out code the uniforms would have skipped. Every
// preset from three cameras, the features no preset uses (height scaling,
// model colour hints) switched on, and which features a style picks.
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "models/model.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"
#include "render/tone_pass.hpp"

using namespace vedute;

namespace {

constexpr uint32_t kWidth = 192, kHeight = 120;

const city::City& variantCity() {
    static const city::City c = [] {
        city::GeneratorConfig cfg;
        cfg.buildings = 300;
        cfg.seed = 11;
        return city::generateCity(cfg);
    }();
    return c;
}

image::ImageRGBA draw(const city::CityMesh& mesh, const render::Camera& cam, const render::Style& style, bool general) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, kWidth, kHeight, render::supportedSamples(ctx, 4));
    render::Renderer renderer(ctx, target.formats());
    renderer.settings().generalFaceShader = general;
    renderer.renderOffscreen(target, scene, cam, style);
    return target.read();
}

// Exact equality, reporting the first differing pixel.
void expectSameImage(const image::ImageRGBA& variant, const image::ImageRGBA& general) {
    ASSERT_EQ(variant.pixels.size(), general.pixels.size());
    size_t differing = 0, first = 0;
    for (size_t i = 0; i < variant.pixels.size(); ++i)
        if (variant.pixels[i] != general.pixels[i] && differing++ == 0) first = i;
    EXPECT_EQ(differing, 0u) << "first at pixel " << first / 4 << " (x " << first / 4 % kWidth << ", y "
                             << first / 4 / kWidth << ")";
}

void expectVariantMatchesGeneral(const city::CityMesh& mesh, const render::Framing& framing,
                                 const render::Style& style) {
    for (render::CameraPreset c :
         {render::CameraPreset::Birdseye, render::CameraPreset::Street, render::CameraPreset::Top}) {
        SCOPED_TRACE(render::cameraPresetName(c));
        const render::Camera cam = render::presetCamera(c, framing, float(kWidth) / kHeight);
        expectSameImage(draw(mesh, cam, style, false), draw(mesh, cam, style, true));
    }
}

class ToneVariant : public test::GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ToneVariant, MatchesGeneralShader) {
    static const city::CityMesh mesh = city::meshCity(variantCity());
    expectVariantMatchesGeneral(mesh, render::framingOf(variantCity()), render::loadStyle(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Presets, ToneVariant,
                         ::testing::Values("panorama", "plan", "ink", "pencil", "charcoal", "blueprint", "architect"));

class ToneVariantFeatures : public test::GpuTest {};

// Height scaling with the shadow map and windows (no preset scales heights).
TEST_F(ToneVariantFeatures, HeightScaledMatchesGeneralShader) {
    static const city::CityMesh mesh = city::meshCity(variantCity());
    render::Style style = render::loadStyle("architect");
    style.heightScale = {1.6f, 1.3f};
    style.windows.enabled = true;
    ASSERT_TRUE(style.shadowMap.enabled);
    expectVariantMatchesGeneral(mesh, render::framingOf(variantCity()), style);
}

// Colour hints on the faces, as a loaded model has them, with fog and without.
TEST_F(ToneVariantFeatures, HintedMatchesGeneralShader) {
    city::CityMesh mesh = city::meshCity(variantCity());
    mesh.hintColors = {{0.8f, 0.1f, 0.1f}, {0.1f, 0.6f, 0.9f}, {0.0f, 0.0f, 0.0f}};
    for (size_t i = 0; i < mesh.vertices.size(); ++i) mesh.vertices[i].hint = uint8_t(1 + i / 24 % 3);
    for (bool fog : {true, false}) {
        render::Style style = render::loadStyle("panorama");
        style.fog.enabled = fog;
        style.modelColors.strength = 0.8f;
        expectVariantMatchesGeneral(mesh, render::framingOf(variantCity()), style);
    }
}

// Each style switch adds its feature; a style using none picks the plainest variant.
TEST(ToneFeatures, FollowTheStyle) {
    render::Style s = render::loadStyle("panorama");
    s.shadowMap.enabled = false;
    s.windows.enabled = false;
    s.fog.enabled = false;
    s.modelColors.strength = 0.0f;
    s.heightScale = {1.0f, 1.0f};
    const render::Camera cam =
        render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(variantCity()), 1.6f);
    auto features = [&] { return render::toneFeaturesOf(s, render::frameUniforms(s, cam, kWidth, kHeight)); };
    EXPECT_EQ(features(), 0u);
    s.fog.enabled = true;
    EXPECT_EQ(features(), uint32_t(render::kToneFog));
    s.windows.enabled = true;
    s.shadowMap.enabled = true;
    s.modelColors.strength = 0.5f;
    s.heightScale.roof = 1.5f;
    EXPECT_EQ(features(), uint32_t(render::kToneAllFeatures));
    // The uniforms alone (a frame's light views) also ask for a feature's code.
    s = render::loadStyle("panorama");
    gpu::FrameUniforms u = render::frameUniforms(s, cam, kWidth, kHeight);
    EXPECT_EQ(render::toneFeaturesOf(s, u) & render::kToneShadowMap, 0u);
    u.shadowCascades = 2;
    EXPECT_NE(render::toneFeaturesOf(s, u) & render::kToneShadowMap, 0u);
}

}  // namespace
