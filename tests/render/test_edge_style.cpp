// The "edges" section of style files: every parameter parsed, bad input
// named by file and key, shipped presets load and differ.
#include "core/error.hpp"
#include "render/style_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

using namespace vedute;

namespace {

std::string errorOf(const std::string& json) {
    try {
        render::parseStyle(json, "e.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(EdgeStyle, NoEdgesSectionMeansNoEdges) {
    EXPECT_FALSE(render::parseStyle("{}", "t.json").edges.enabled);
    EXPECT_TRUE(render::parseStyle(R"({"edges": {}})", "t.json").edges.enabled);
}

TEST(EdgeStyle, EveryParameterIsRead) {
    render::Style s = render::parseStyle(R"({"edges": {
        "stroke": "brush", "units": "m", "width": 0.8, "color": "#ff0000", "brightness": 0.5, "alpha": 0.4,
        "cap_length": 14, "period": 30, "overshoot": {"mean": 0.1, "spread": 0.05, "relative": true},
        "tilt": {"mean": 1, "spread": 3}, "jitter": {"width": 0.2, "brightness": 0.3, "alpha": 0.4},
        "seed": 99, "select": "features", "crease_angle": 45, "depth_bias": 0.002, "slope_bias": 2,
        "hidden": {"alpha": 0.3, "dash": 5},
        "classes": {"ridge": {"width": 1.5, "color": "#00ff00"}, "ground_outline": false}}})", "t.json");
    const render::EdgeStyle& e = s.edges;
    EXPECT_EQ(e.procedural, "brush");
    EXPECT_TRUE(e.worldUnits);
    EXPECT_FLOAT_EQ(e.classes[0].alpha, 0.4f);
    EXPECT_FLOAT_EQ(e.classes[1].width, 0.8f);
    EXPECT_FLOAT_EQ(e.classes[1].brightness, 0.5f);
    EXPECT_FLOAT_EQ(e.classes[1].color.r, 1.0f);
    EXPECT_FALSE(e.classes[0].enabled);                 // ground_outline: false
    EXPECT_FLOAT_EQ(e.classes[3].width, 1.5f);          // ridge override
    EXPECT_FLOAT_EQ(e.classes[3].color.g, 1.0f);
    EXPECT_FLOAT_EQ(e.classes[3].alpha, 0.4f);          // inherits the section's alpha
    EXPECT_FLOAT_EQ(e.capLengthPx, 14.0f);
    EXPECT_FLOAT_EQ(e.periodPx, 30.0f);
    EXPECT_TRUE(e.relativeLength);
    EXPECT_FLOAT_EQ(e.overshoot.mean, 0.1f);
    EXPECT_FLOAT_EQ(e.overshoot.spread, 0.05f);
    EXPECT_FLOAT_EQ(e.tiltDeg.spread, 3.0f);
    EXPECT_FLOAT_EQ(e.widthSpread, 0.2f);
    EXPECT_FLOAT_EQ(e.brightnessSpread, 0.3f);
    EXPECT_FLOAT_EQ(e.alphaSpread, 0.4f);
    EXPECT_EQ(e.seed, 99u);
    EXPECT_TRUE(e.selectFeatures);
    EXPECT_FLOAT_EQ(e.creaseAngleDeg, 45.0f);
    EXPECT_FLOAT_EQ(e.depthBias, 0.002f);
    EXPECT_FLOAT_EQ(e.slopeBias, 2.0f);
    EXPECT_TRUE(e.hiddenEnabled);
    EXPECT_FLOAT_EQ(e.hiddenAlpha, 0.3f);
    EXPECT_FLOAT_EQ(e.hiddenDashPx, 5.0f);
}

TEST(EdgeStyle, LodParametersAreRead) {
    render::Style s = render::parseStyle(
        R"({"edges": {"lod": {"full_px": 80, "middle_px": 20, "fade_px": 5, "max_distance": 3000, "landmark_margin": 12}}})",
        "t.json");
    EXPECT_TRUE(s.edges.lod.enabled);
    EXPECT_FLOAT_EQ(s.edges.lod.fullPx, 80.0f);
    EXPECT_FLOAT_EQ(s.edges.lod.middlePx, 20.0f);
    EXPECT_FLOAT_EQ(s.edges.lod.fadePx, 5.0f);
    EXPECT_FLOAT_EQ(s.edges.lod.maxDistance, 3000.0f);
    EXPECT_FLOAT_EQ(s.edges.lod.landmarkMargin, 12.0f);
    EXPECT_FALSE(render::parseStyle(R"({"edges": {"lod": {"enabled": false}}})", "t.json").edges.lod.enabled);
    EXPECT_NE(errorOf(R"({"edges": {"lod": {"full_px": 10, "middle_px": 20}}})").find("/edges/lod/middle_px"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"lod": {"near": 1}}})").find("/edges/lod/near: unknown key"), std::string::npos);
}

TEST(EdgeStyle, BadValuesAreNamed) {
    EXPECT_NE(errorOf(R"({"edges": {"widht": 2}})").find("e.json: /edges/widht: unknown key"), std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"width": -1}})").find("/edges/width: must be between 0 and 256"), std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"alpha": 1.5}})").find("/edges/alpha"), std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"stroke": "crayon"}})").find("/edges/stroke: unknown procedural stroke \"crayon\""),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"stroke": {"start": "a.png"}}})").find("/edges/stroke/middle: missing"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"units": "furlongs"}})").find("/edges/units"), std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"tilt": {"mean": 90}}})").find("/edges/tilt/mean"), std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"classes": {"gutter": true}}})").find("/edges/classes/gutter: unknown edge class"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"seed": -3}})").find("/edges/seed"), std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"select": "all"}})").find("/edges/select"), std::string::npos);
    EXPECT_NE(errorOf(R"({"edges": {"overshoot": {"mean": 2, "relative": true}}})").find("/edges/overshoot/mean"),
              std::string::npos);
}

TEST(EdgeStyle, StrokeImagePathsResolveAgainstTheStyleFolder) {
    auto dir = std::filesystem::temp_directory_path() / "vedute_edge_style_test";
    std::filesystem::create_directories(dir);
    auto path = dir / "mine.json";
    std::ofstream(path) << R"({"edges": {"stroke": {"start": "s.png", "middle": "/abs/m.png", "end": "sub/e.png"}}})";
    render::Style s = render::loadStyle(path.string());
    EXPECT_EQ(s.edges.startImage, (dir / "s.png").string());
    EXPECT_EQ(s.edges.middleImage, "/abs/m.png");
    EXPECT_EQ(s.edges.endImage, (dir / "sub/e.png").string());
}

TEST(EdgeStyle, ShippedPresetsHaveEdgesAndDiffer) {
    std::set<std::string> strokes;
    int withEdges = 0;
    for (const auto& name : render::builtinStyleNames()) {
        render::Style s = render::loadStyle(name);
        if (!s.edges.enabled) continue;
        ++withEdges;
        strokes.insert(s.edges.procedural);
    }
    EXPECT_GE(withEdges, 4);
    EXPECT_GE(strokes.size(), 3u);  // ink, pencil, charcoal, ...
    for (const char* preset : {"ink", "pencil", "panorama", "blueprint"}) EXPECT_NO_THROW(render::loadStyle(preset)) << preset;
    EXPECT_TRUE(render::loadStyle("blueprint").edges.hiddenEnabled);
}

}  // namespace
