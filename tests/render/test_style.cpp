// Style JSON: every built-in style parses; bad input names the file and key.
#include "core/error.hpp"
#include "render/camera_path_file.hpp"
#include "render/style_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

using namespace vedute;

namespace {

std::string errorOf(const std::string& json) {
    try {
        render::parseStyle(json, "bad.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(Style, BuiltinStylesParse) {
    auto names = render::builtinStyleNames();
    ASSERT_GE(names.size(), 2u);
    for (const auto& n : names) {
        render::Style s = render::loadStyle(n);
        EXPECT_EQ(s.name, n);
        EXPECT_TRUE(s.tone.levels == 2 || s.tone.levels == 3);
    }
}

TEST(Style, DefaultIsPanoramaWithThreeTones) {
    render::Style s = render::loadStyle(render::kDefaultStyle);
    EXPECT_EQ(s.name, "panorama");
    EXPECT_EQ(s.tone.levels, 3);
    // Three distinct wall tones, dark < mid < light in luminance.
    auto lum = [](glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
    const auto& wall = s.palette[int(render::PaletteRow::Wall)];
    EXPECT_LT(lum(wall[0]), lum(wall[1]));
    EXPECT_LT(lum(wall[1]), lum(wall[2]));
}

TEST(Style, WindowDoorAndTreeRowsFollowWallAndParkUnlessGiven) {
    using render::PaletteRow;
    render::Style s = render::parseStyle(
        R"({"palette": {"wall": ["#404040", "#808080", "#c0c0c0"], "park": "#408040", "door": "#ff0000"}})", "rows.json");
    for (int t = 0; t < 3; ++t) {
        EXPECT_EQ(s.palette[int(PaletteRow::Window)][t], s.palette[int(PaletteRow::Wall)][t] * 0.55f) << t;
        EXPECT_EQ(s.palette[int(PaletteRow::Tree)][t], s.palette[int(PaletteRow::Park)][t] * 0.8f) << t;
        EXPECT_NEAR(s.palette[int(PaletteRow::Door)][t].r, 1.0f, 1e-6f) << t;  // given: kept
        EXPECT_NEAR(s.palette[int(PaletteRow::Door)][t].g, 0.0f, 1e-6f) << t;
    }
    EXPECT_NE(s.palette[int(PaletteRow::Window)][0], s.palette[int(PaletteRow::Window)][2]);  // three tones
}

// Issue 12: every ground-shadow type and the shadow map are in some preset.
TEST(Style, ThePresetsShowEveryShadowTypeAndTheShadowMap) {
    std::set<render::ShadowType> types;
    bool shadowMap = false;
    for (const std::string& name : render::builtinStyleNames()) {
        const render::Style s = render::loadStyle(name);
        types.insert(s.shadows.type);
        shadowMap = shadowMap || s.shadowMap.enabled;
    }
    for (render::ShadowType t : {render::ShadowType::Hard, render::ShadowType::Soft, render::ShadowType::Hatched})
        EXPECT_TRUE(types.count(t)) << "shadow type " << int(t) << " in no preset";
    EXPECT_TRUE(shadowMap) << "no preset with the shadow map";
}

TEST(Style, HexColoursAreConvertedToLinear) {
    render::Style s = render::parseStyle(R"({"sky": "#808080", "palette": {"wall": "#ffffff"}})", "t.json");
    EXPECT_NEAR(s.sky.r, 0.2158f, 1e-3f);  // sRGB 128 -> linear 0.2158
    EXPECT_FLOAT_EQ(s.palette[0][1].g, 1.0f);
}

TEST(Style, MalformedJsonNamesTheFile) {
    std::string e = errorOf("{\"sky\": ");
    EXPECT_NE(e.find("bad.json: malformed JSON"), std::string::npos) << e;
}

// Found by fuzz_style: parser messages quote the input's bytes (a DEL, a
// PNG's 0x89) and keys may hold escaped control characters; either is
// written as \xNN so the message stays one printable line.
TEST(Style, MessagesStayOnePrintableLine) {
    auto printable = [](const std::string& s) {
        for (unsigned char ch : s)
            if (ch < 0x20 || ch == 0x7f) return false;
        return true;
    };
    const std::string parser = errorOf("{\"stroke\x7f\x89PNG");
    EXPECT_EQ(parser.rfind("bad.json: malformed JSON: ", 0), 0u) << parser;
    EXPECT_TRUE(printable(parser)) << parser;
    EXPECT_EQ(parser.find('\x89'), std::string::npos) << parser;
    const std::string key = errorOf(R"({"sk\ny": 1, "x": 2})");
    EXPECT_EQ(key.rfind("bad.json: /sk\\x0ay: unknown key", 0), 0u) << key;
    const std::string value = errorOf(R"({"edges": {"units": "p\u0000x"}})");
    EXPECT_TRUE(printable(value)) << value;
    EXPECT_NE(value.find("/edges/units: must be \"px\" or \"m\" (got \"p\\x00x\")"), std::string::npos) << value;
}

TEST(Style, UnknownKeysAreNamed) {
    EXPECT_NE(errorOf(R"({"skye": "#ffffff"})").find("/skye: unknown key"), std::string::npos);
    EXPECT_NE(errorOf(R"({"tone": {"level": 3}})").find("/tone/level: unknown key"), std::string::npos);
    EXPECT_NE(errorOf(R"({"palette": {"walls": "#ffffff"}})").find("/palette/walls: unknown key"), std::string::npos);
}

TEST(Style, WrongTypesAndRangesAreNamed) {
    EXPECT_NE(errorOf(R"({"tone": {"levels": "three"}})").find("/tone/levels: must be 2 or 3"), std::string::npos);
    EXPECT_NE(errorOf(R"({"tone": {"levels": 4}})").find("/tone/levels"), std::string::npos);
    EXPECT_NE(errorOf(R"({"sky": "red"})").find("/sky: expected a colour"), std::string::npos);
    EXPECT_NE(errorOf(R"({"light": {"elevation": 95}})").find("/light/elevation: must be between 0 and 90"), std::string::npos);
    EXPECT_NE(errorOf(R"({"tone": {"thresholds": [0.6, 0.2]}})").find("/tone/thresholds"), std::string::npos);
    EXPECT_NE(errorOf(R"({"fog": {"enabled": 1}})").find("/fog/enabled: expected true or false"), std::string::npos);
    EXPECT_NE(errorOf(R"([1, 2])").find("bad.json: /: expected an object"), std::string::npos);
}

TEST(Style, ModelColorsStrengthDefaultsToHalfAndIsChecked) {
    EXPECT_FLOAT_EQ(render::parseStyle("{}", "t.json").modelColors.strength, 0.5f);
    EXPECT_FLOAT_EQ(render::loadStyle(render::kDefaultStyle).modelColors.strength, 0.5f);
    EXPECT_FLOAT_EQ(render::parseStyle(R"({"model_colors": {"strength": 1}})", "t.json").modelColors.strength, 1.0f);
    EXPECT_FLOAT_EQ(render::parseStyle(R"({"model_colors": {"strength": 0}})", "t.json").modelColors.strength, 0.0f);
    EXPECT_NE(errorOf(R"({"model_colors": {"strenght": 1}})").find("/model_colors/strenght: unknown key"), std::string::npos);
    EXPECT_NE(errorOf(R"({"model_colors": {"strength": 1.5}})").find("/model_colors/strength: must be between 0 and 1"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"model_colors": 0.5})").find("/model_colors: expected an object"), std::string::npos);
}

TEST(Style, FilesAreLoadedAndMissingFilesNamed) {
    auto path = std::filesystem::temp_directory_path() / "vedute_test_style.json";
    {
        std::ofstream f(path);
        f << R"({"name": "mine", "tone": {"levels": 2, "thresholds": [0.2, 0.2]}})";
    }
    render::Style s = render::loadStyle(path.string());
    EXPECT_EQ(s.name, "mine");
    EXPECT_EQ(s.tone.levels, 2);
    std::filesystem::remove(path);
    try {
        render::loadStyle("/nonexistent/dir/x.json");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.json: cannot read style"), std::string::npos);
    }
    try {
        render::loadStyle("nosuchstyle");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no such built-in style"), std::string::npos);
    }
}

TEST(Style, DevicesFoldersAndHugeFilesAreRefusedWithoutReadingThemWhole) {
    // /dev/zero never ends: the reader stops at the cap instead of filling memory.
    for (const char* path : {"/dev/zero", "/tmp"}) {
        SCOPED_TRACE(path);
        for (bool style : {true, false}) {
            std::string msg;
            try {
                if (style) (void)render::loadStyle(path);
                else (void)render::loadCameraPath(path);
            } catch (const Error& e) {
                msg = e.what();
            }
            const std::string kind = style ? "style" : "camera path";
            const std::string want = std::string(path) == "/tmp" ? ": is a directory, not a " + kind + " file"
                                                                 : ": larger than 16 MiB, not a " + kind + " file";
            EXPECT_EQ(msg, std::string(path) + want + (std::string(path) == "/tmp" ? "" : " (they are a few KB)"));
        }
    }
}

}  // namespace
