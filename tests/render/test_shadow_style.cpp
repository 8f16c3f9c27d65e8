// The "shadows" section of a style file: defaults, every key, the presets'
// shadow types, and one-line errors naming the file, the key and the reason.
#include "test_support.hpp"

#include "render/style_file.hpp"

using namespace vedute;

namespace {

std::string errorOf(const std::string& json) {
    return test::errorOf([&] { render::parseStyle(json, "bad.json"); });
}

TEST(ShadowStyle, OffUnlessAStyleAsksAndEveryKeyIsRead) {
    EXPECT_EQ(render::parseStyle("{}", "t.json").shadows.type, render::ShadowType::None);
    const render::Style s = render::parseStyle(
        R"({"shadows": {"type": "hatched", "color": "#000000", "opacity": 0.5, "softness": 4,
            "hatch": {"angle": 30, "spacing": 3, "width": 0.5, "cross": true}}})",
        "t.json");
    EXPECT_EQ(s.shadows.type, render::ShadowType::Hatched);
    EXPECT_EQ(s.shadows.color, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(s.shadows.opacity, 0.5f);
    EXPECT_FLOAT_EQ(s.shadows.softnessDeg, 4.0f);
    EXPECT_FLOAT_EQ(s.shadows.hatch.angleDeg, 30.0f);
    EXPECT_FLOAT_EQ(s.shadows.hatch.spacing, 3.0f);
    EXPECT_FLOAT_EQ(s.shadows.hatch.width, 0.5f);
    EXPECT_TRUE(s.shadows.hatch.cross);
    for (const char* t : {"none", "hard", "soft"})
        EXPECT_NO_THROW(render::parseStyle(std::string(R"({"shadows": {"type": ")") + t + "\"}}", "t.json")) << t;
}

TEST(ShadowStyle, PresetsHaveOneOfEachType) {
    EXPECT_EQ(render::loadStyle("plan").shadows.type, render::ShadowType::Hard);
    EXPECT_EQ(render::loadStyle("panorama").shadows.type, render::ShadowType::Soft);
    EXPECT_EQ(render::loadStyle("architect").shadows.type, render::ShadowType::Hatched);
    for (const char* name : {"ink", "pencil", "charcoal", "blueprint"})
        EXPECT_EQ(render::loadStyle(name).shadows.type, render::ShadowType::None) << name;
}

TEST(ShadowStyle, BadValuesAreOneLineErrorsNamingTheKey) {
    const std::pair<const char*, const char*> cases[] = {
        {R"({"shadows": {"type": "dark"}})", "bad.json: /shadows/type: must be \"none\", \"hard\", \"soft\" or \"hatched\""},
        {R"({"shadows": {"type": 1}})", "bad.json: /shadows/type: expected a string"},
        {R"({"shadows": {"opacity": 1.5}})", "bad.json: /shadows/opacity: must be between 0 and 1"},
        {R"({"shadows": {"color": "grey"}})", "bad.json: /shadows/color: expected a colour"},
        {R"({"shadows": {"softness": -1}})", "bad.json: /shadows/softness: must be between 0 and 30"},
        {R"({"shadows": {"hatch": {"spacing": 0}}})", "bad.json: /shadows/hatch/spacing: must be between 0.05 and 1000"},
        {R"({"shadows": {"hatch": {"width": 3, "spacing": 2}}})", "bad.json: /shadows/hatch/width: must not exceed"},
        {R"({"shadows": {"hatch": {"cross": "yes"}}})", "bad.json: /shadows/hatch/cross: expected true or false"},
        {R"({"shadows": {"hatch": {"angel": 3}}})", "bad.json: /shadows/hatch/angel: unknown key"},
        {R"({"shadows": {"kind": "hard"}})", "bad.json: /shadows/kind: unknown key"},
        {R"({"shadows": "hard"})", "bad.json: /shadows: expected an object"},
    };
    for (const auto& [json, want] : cases) {
        const std::string e = errorOf(json);
        EXPECT_NE(e.find(want), std::string::npos) << json << " gave: " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
    }
}

}  // namespace
