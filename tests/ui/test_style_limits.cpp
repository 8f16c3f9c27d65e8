// One source of truth for style value ranges: the parser accepts exactly
// render::limits' ranges (the panel's sliders stop at them), and whatever
// the panel's consistency rules leave of extreme values saves and loads.
#include "test_support.hpp"
#include "style_compare.hpp"

#include "render/style_file.hpp"
#include "render/style_limits.hpp"
#include "render/style_write.hpp"
#include "ui/style_panel.hpp"

#include <cmath>
#include <functional>

using namespace vedute;
namespace L = render::limits;

namespace {

std::string errorOf(const std::string& json) {
    return test::errorOf([&] { render::parseStyle(json, "r.json"); });
}

std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

struct RangeCase {
    const char* prefix;  // JSON up to the value
    const char* suffix;
    L::Range range;
};

TEST(StyleLimits, TheParserAcceptsExactlyTheSharedRanges) {
    const RangeCase cases[] = {
        {R"({"edges": {"width": )", "}}", L::kEdgeWidth},
        {R"({"edges": {"brightness": )", "}}", L::kEdgeBrightness},
        {R"({"edges": {"period": )", "}}", L::kPeriod},
        {R"({"edges": {"crease_angle": )", "}}", L::kCreaseAngle},
        {R"({"edges": {"tilt": )", "}}", L::kTilt},
        {R"({"edges": {"lod": {"fade_px": )", "}}}", L::kLodPx},
        {R"({"light": {"elevation": )", "}}", L::kElevation},
        {R"({"fog": {"strength": )", "}}", L::kUnit},
        {R"({"windows": {"floor_height": )", "}}", L::kFloorHeight},
        {R"({"windows": {"width": )", "}}", L::kWindowSize},
        {R"({"height_scale": {"body": )", "}}", L::kBodyScale},
        {R"({"shadows": {"softness": )", "}}", L::kShadowSoftness},
        {R"({"shadows": {"hatch": {"width": 0, "spacing": )", "}}}", L::kHatchSpacing},
        {R"({"shadow_map": {"bias": )", "}}", L::kShadowMapBias},
    };
    for (const RangeCase& c : cases) {
        SCOPED_TRACE(c.prefix);
        const double span = double(c.range.hi) - double(c.range.lo);
        EXPECT_EQ(errorOf(c.prefix + num(c.range.lo) + c.suffix), "");
        EXPECT_EQ(errorOf(c.prefix + num(c.range.hi) + c.suffix), "");
        EXPECT_NE(errorOf(c.prefix + num(c.range.lo - 0.01 * span) + c.suffix).find("must be between"),
                  std::string::npos);
        EXPECT_NE(errorOf(c.prefix + num(c.range.hi + 0.01 * span) + c.suffix).find("must be between"),
                  std::string::npos);
    }
}

// Every value the panel can reach, pushed to its ends, then kept consistent:
// the result saves, parses, and comes back field by field.
TEST(StyleLimits, ExtremeValuesKeptConsistentSaveAndLoadBack) {
    for (bool high : {false, true}) {
        SCOPED_TRACE(high ? "upper ends" : "lower ends");
        render::Style s = render::loadStyle("architect");
        auto end = [&](float& v, L::Range r) { v = high ? r.hi : r.lo; };
        end(s.tone.darkBelow, L::kToneThreshold);
        s.tone.lightAbove = high ? L::kToneThreshold.lo : L::kToneThreshold.hi;  // against the rule: fixed up
        end(s.fog.start, L::kFogDistance);
        end(s.fog.end, L::kFogDistance);
        end(s.light.elevationDeg, L::kElevation);
        end(s.edges.lod.middlePx, L::kLodPx);
        s.edges.lod.fullPx = high ? L::kLodPx.lo : L::kLodPx.hi;
        s.edges.relativeLength = true;
        end(s.edges.overshoot.mean, L::kOvershoot);
        end(s.shadows.hatch.width, L::kHatchWidth);
        end(s.shadows.hatch.spacing, L::kHatchSpacing);
        end(s.windows.sill, L::kWindowSill);
        end(s.windows.height, L::kWindowSize);
        end(s.windows.width, L::kWindowSize);
        end(s.windows.bandsPx, L::kBandsPx);
        end(s.windows.fadePx, L::kWindowFadePx);
        s.windows.windowsPx = high ? L::kWindowsPx.lo : L::kWindowsPx.hi;
        end(s.heightScale.body, L::kBodyScale);
        ui::keepStyleConsistent(s);
        render::Style back;
        ASSERT_EQ(test::errorOf([&] { back = render::parseStyle(render::writeStyle(s), "extreme.json"); }), "");
        test::expectSameStyle(back, s, "extreme");
    }
}

}  // namespace
