// render::writeStyle: every preset survives a write and a parse field by
// field and renders the same pixels; a style saved to a file loads back to
// the same image; values that no 8-bit colour or short decimal holds
// survive too.
#include "small_city.hpp"
#include "test_support.hpp"
#include "style_compare.hpp"

#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"
#include "render/style_write.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>

using namespace vedute;

namespace {

constexpr uint32_t kWidth = 160, kHeight = 100;

// One small city, renderer and target for all the renders of this file.
struct Stage : test::SmallCity {
    Stage() : SmallCity(150, 3) {}
    render::OffscreenTarget target{test::gpu(), kWidth, kHeight, VK_SAMPLE_COUNT_1_BIT};
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(city),
                                              float(kWidth) / kHeight);

    // A fresh renderer per render: no history from the style before.
    std::vector<float> render(const render::Style& style) {
        render::Renderer renderer(test::gpu(), target.formats());
        renderer.renderOffscreen(target, buffers, cam, style);
        return target.read().pixels;
    }
};

Stage& stage() {
    static Stage s;
    return s;
}

class StyleWrite : public test::GpuTest {};

TEST_F(StyleWrite, EveryPresetRoundTripsFieldByFieldAndRendersTheSamePixels) {
    for (const std::string& name : render::builtinStyleNames()) {
        SCOPED_TRACE(name);
        const render::Style original = render::loadStyle(name);
        const std::string text = render::writeStyle(original);
        const render::Style reloaded = render::parseStyle(text, name + "-written.json");
        test::expectSameStyle(reloaded, original, name);
        // Writing the reloaded style gives the same text again.
        EXPECT_EQ(render::writeStyle(reloaded), text);
        const std::vector<float> a = stage().render(original), b = stage().render(reloaded);
        EXPECT_TRUE(a == b) << name << ": the reloaded style renders different pixels";
    }
}

TEST_F(StyleWrite, ASavedFileLoadsBackToTheSameImage) {
    render::Style s = render::loadStyle("architect");
    // Values no preset has: colours between 8-bit steps, long decimals.
    s.sky = {0.123456f, 0.654321f, 0.333333f};
    s.palette[int(render::PaletteRow::Roof)][1] = {0.7071f, 0.0001f, 0.99999f};
    s.light = {123.456f, 33.3333f, render::LightSpace::World};
    s.edges.classes[2].width = 2.71828f;
    s.edges.tiltDeg = {1.234567f, 0.987654f};
    s.edges.seed = 16777215;
    s.shadows.type = render::ShadowType::Soft;
    s.shadows.softnessDeg = 3.14159f;
    s.windows.width = 0.95f;  // the range's ends, which decimals do not hold exactly
    s.windows.sill = 0.05f;
    const std::string path = (std::filesystem::temp_directory_path() / "vedute-test-saved-style.json").string();
    render::saveStyle(s, path);
    const render::Style loaded = render::loadStyle(path);
    test::expectSameStyle(loaded, s, "saved");
    EXPECT_TRUE(stage().render(loaded) == stage().render(s)) << "the saved style renders different pixels";
    std::filesystem::remove(path);
}

TEST_F(StyleWrite, WritesTheDocumentedKeysWithShortNumbersAndHexColours) {
    const render::Style s = render::loadStyle("architect");
    const nlohmann::json j = nlohmann::json::parse(render::writeStyle(s));
    for (const char* key : {"name", "sky", "tone", "light", "fog", "palette", "model_colors", "edges", "shadow_map",
                            "windows", "height_scale", "shadows"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["sky"], "#f3efe4");                   // as the preset writes it
    EXPECT_EQ(j["edges"]["classes"]["eave"]["width"].dump(), "1.1");  // not 1.100000023841858
    EXPECT_EQ(j["edges"]["stroke"], "ink");
    EXPECT_EQ(j["shadows"]["type"], "hatched");
    EXPECT_EQ(j["light"]["relative_to"], "camera");
}

TEST_F(StyleWrite, AnUnwritableFileIsAOneLineErrorNamingIt) {
    const std::string err = test::errorOf([] { render::saveStyle(render::Style{}, "/nonexistent-dir/x.json"); });
    EXPECT_NE(err.find("/nonexistent-dir/x.json: cannot write the style"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos);
}

}  // namespace
