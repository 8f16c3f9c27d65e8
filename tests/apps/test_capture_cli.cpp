// vedute-capture as a user runs it: documented errors and exit codes for bad
// input, --help, and a real small capture (with validation on).
#include "test_support.hpp"
#include "app_run.hpp"
#include "geo_test_city.hpp"

#include "image/image_io.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using vedute::test::CliResult;

CliResult capture(const std::string& args, const std::string& env = "") {
    return vedute::test::runCommand(env + " " + VEDUTE_CAPTURE_EXE + " " + args);
}

fs::path tempDir() {
    fs::path d = fs::temp_directory_path() / ("vedute_cli_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

TEST(CaptureCli, HelpListsEveryOptionWithDefaults) {
    CliResult r = capture("--help");
    EXPECT_EQ(r.exitCode, 0);
    for (const char* opt : {"--buildings N", "--seed S", "--width PX", "--height PX", "--camera PRESET", "--eye",
                            "--target", "--fov", "--ortho", "--out FILE", "--style", "--device", "--validate", "--msaa"})
        EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
    EXPECT_NE(r.output.find("(default: 5000)"), std::string::npos);
    EXPECT_NE(r.output.find("(default: birdseye)"), std::string::npos);
    EXPECT_NE(r.output.find("(default: vedute.png)"), std::string::npos);
}

TEST(CaptureCli, BadNumbersAreOneLineErrors) {
    CliResult r = capture("--width 0");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--width: must be a whole number between 1 and 1000000 (got 0)"), std::string::npos) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    r = capture("--buildings -1");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--buildings: must be a whole number between 1 and"), std::string::npos) << r.output;
    r = capture("--buildings 12abc");
    EXPECT_EQ(r.exitCode, 1);
    r = capture("--fov nan --eye 0,0,100");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--fov"), std::string::npos) << r.output;
    r = capture("--msaa 3");
    EXPECT_EQ(r.exitCode, 1);
}

TEST(CaptureCli, UnknownOptionsAndPresetsAreNamed) {
    CliResult r = capture("--widht 100");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--widht: unknown option"), std::string::npos) << r.output;
    r = capture("--camera sideways");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--camera: unknown preset 'sideways'"), std::string::npos) << r.output;
    r = capture("--eye 1,2");
    EXPECT_EQ(r.exitCode, 1);
}

TEST(CaptureCli, UnwritableOutputFailsBeforeRendering) {
    CliResult r = capture("--out /nonexistent/dir/city.png");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.output.find("/nonexistent/dir/city.png: cannot write"), std::string::npos) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    r = capture("--out city.bmpx");
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.output.find("unknown image format"), std::string::npos) << r.output;
}

TEST(CaptureCli, MalformedStyleNamesTheFile) {
    fs::path style = tempDir() / "broken.json";
    std::ofstream(style) << "{ \"sky\": \"#ffffff\", ";
    CliResult r = capture("--style " + style.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find(style.string() + ": malformed JSON"), std::string::npos) << r.output;
    std::ofstream(style) << R"({"palette": {"wall": "#ffffff"}, "fogg": {}})";
    r = capture("--style " + style.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("/fogg: unknown key"), std::string::npos) << r.output;
}

TEST(CaptureCli, NoVulkanDeviceIsExitCode2) {
    fs::path out = tempDir() / "nodevice.png";
    CliResult r = capture("--buildings 10 --out " + out.string(), "VK_ICD_FILENAMES=/nonexistent/icd.json VK_DRIVER_FILES=/nonexistent/icd.json");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("no Vulkan device: install mesa-vulkan-drivers for CPU rendering"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(CaptureCli, SmallCaptureWritesTheImageWithValidationOn) {
    fs::path out = tempDir() / "small.png";
    fs::path stats = tempDir() / "small.json";
    CliResult r = capture("--buildings 60 --seed 7 --width 96 --height 64 --validate --out " + out.string() +
                    " --stats " + stats.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("validation error"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("wrote " + out.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("device: "), std::string::npos);
    EXPECT_NE(r.output.find("frame time: "), std::string::npos);
    vedute::image::Image8 img = vedute::image::readImage8(out.string());
    EXPECT_EQ(img.width, 96u);
    EXPECT_EQ(img.height, 64u);
    // Not a blank frame: the centre (the city) differs from the corner (the sky).
    const uint8_t* sky = img.at(0, 0);
    const uint8_t* mid = img.at(48, 40);
    EXPECT_NE(std::vector<uint8_t>(sky, sky + 3), std::vector<uint8_t>(mid, mid + 3));
    EXPECT_TRUE(fs::exists(stats));
}

}  // namespace

namespace {

TEST(CaptureCli, StylePresetFilesRenderAndMissingStrokeTexturesAreNamed) {
    fs::path out = tempDir() / "pencil.png";
    CliResult r = capture("--buildings 40 --width 80 --height 60 --validate --style " + std::string(VEDUTE_SOURCE_DIR) +
                          "/styles/pencil.json --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
    fs::path style = tempDir() / "strokes.json";
    std::ofstream(style) << R"({"edges": {"stroke": {"start": "nope.png", "middle": "nope.png", "end": "nope.png"}}})";
    r = capture("--buildings 40 --width 80 --height 60 --style " + style.string() + " --out " + out.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find((tempDir() / "nope.png").string() + ": cannot read stroke texture"), std::string::npos)
        << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
}

}  // namespace

namespace {

TEST(CaptureCli, RendersRealModelsAndExportsGltf) {
    auto data = vedute::test::testDataDir();
    if (!data) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    fs::path out = tempDir() / "model.png", glb = tempDir() / "model.glb";
    for (const std::string& model : {*data + "/khronos-gltf-samples/Box/glTF/Box.gltf",
                                    *data + "/cityjson-cjio-testdata/cube.json",
                                    *data + "/osm-buildings/singapore_sample-buildings.osm"}) {
        if (!fs::exists(model)) continue;
        CliResult r = capture("--model " + model + " --width 96 --height 64 --validate --out " + out.string() +
                              " --export " + glb.string());
        ASSERT_EQ(r.exitCode, 0) << model << "\n" << r.output;
        EXPECT_NE(r.output.find("exported " + glb.string()), std::string::npos) << r.output;
        EXPECT_TRUE(fs::exists(out));
        EXPECT_GT(fs::file_size(glb), 100u);
        // The export loads back as a model.
        CliResult back = capture("--model " + glb.string() + " --width 64 --height 48 --out " + out.string());
        EXPECT_EQ(back.exitCode, 0) << back.output;
    }
    CliResult bad = capture("--model " + tempDir().string() + "/missing.glb");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("missing.glb: no such file"), std::string::npos) << bad.output;
    EXPECT_EQ(lines(bad.output), 1u);
}

TEST(CaptureCli, ExportsATileset) {
    const fs::path dir = tempDir() / "tileset-export";
    fs::remove_all(dir);
    const fs::path out = tempDir() / "tileset-export.png";
    CliResult r = capture("--buildings 300 --width 96 --height 64 --validate --out " + out.string() + " --export " +
                          (dir / "tileset.json").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("exported " + (dir / "tileset.json").string()), std::string::npos) << r.output;
    EXPECT_GT(fs::file_size(dir / "tileset.json"), 200u);
    EXPECT_TRUE(fs::exists(dir / "content" / "ground.glb"));
    CliResult bad = capture("--buildings 30 --quiet --out " + out.string() + " --export " + (dir / "city.txt").string());
    EXPECT_EQ(bad.exitCode, 3) << bad.output;
    EXPECT_EQ(lines(bad.output), 1u) << bad.output;
    EXPECT_NE(bad.output.find("city.txt: --export writes .glb, .gltf or a tileset's .json"), std::string::npos)
        << bad.output;
}

TEST(CaptureCli, ExportsAnImplicitTileset) {
    const fs::path dir = tempDir() / "tileset-export-implicit";
    fs::remove_all(dir);
    const fs::path out = tempDir() / "tileset-export-implicit.png";
    CliResult r = capture("--buildings 300 --width 96 --height 64 --quiet --out " + out.string() + " --export " +
                          (dir / "tileset.json").string() + " --export-tiling implicit");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "subtrees" / "0" / "0" / "0.subtree"));
    EXPECT_TRUE(fs::exists(dir / "content" / "0" / "0" / "0.glb"));
    CliResult bad = capture("--buildings 30 --quiet --out " + out.string() + " --export " + (dir / "tileset.json").string() +
                            " --export-tiling octree");
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    EXPECT_EQ(lines(bad.output), 1u) << bad.output;
    EXPECT_NE(bad.output.find("--export-tiling: \"octree\" is not explicit or implicit"), std::string::npos) << bad.output;
}

TEST(CaptureCli, ALostDeviceIsOneLineWithExitCode5AndWritesNothing) {
    const fs::path out = tempDir() / "lost.png";
    for (const char* wait : {"1", "2"}) {  // the first wait, and a later one
        SCOPED_TRACE(wait);
        CliResult r = capture("--buildings 50 --width 160 --height 100 --msaa 1 --quiet --out " + out.string(),
                              std::string("VEDUTE_SIMULATE_DEVICE_LOST=") + wait);
        EXPECT_EQ(r.exitCode, 5) << r.output;
        EXPECT_EQ(lines(r.output), 1u) << r.output;
        EXPECT_NE(r.output.find("the Vulkan device was lost (VK_ERROR_DEVICE_LOST"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(out));
    }
    CliResult bad = capture("--buildings 50 --quiet --out " + out.string(), "VEDUTE_SIMULATE_DEVICE_LOST=soon");
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    EXPECT_NE(bad.output.find("VEDUTE_SIMULATE_DEVICE_LOST: 'soon' is not a wait number"), std::string::npos)
        << bad.output;
}

TEST(CaptureCli, WhatDoesNotFitInDeviceMemoryIsOneLineAndWritesNothing) {
    const fs::path out = tempDir() / "too-big.png";
    CliResult r = capture("--buildings 50 --width 4096 --height 4096 --msaa 4 --device-memory 64 --quiet --out " +
                          out.string());
    EXPECT_EQ(r.exitCode, 4) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("does not fit in device memory: needs "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("of 64 MiB (the --device-memory budget)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--msaa 1"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    // The same frame within the budget renders.
    r = capture("--buildings 50 --width 320 --height 200 --msaa 1 --device-memory 64 --quiet --out " + out.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
}

}  // namespace


namespace {

// An earth-centred GLB (issue 15): placed upright at its location, which the
// capture says in one line on stderr, in its summary and in --stats; an
// explicit --up turns that off; a bad --up vector is one line and exit 1.
TEST(CaptureCli, AnEarthCentredModelIsPlacedUprightAndSaysWhere) {
    const fs::path glb = tempDir() / "tokyo.glb", out = tempDir() / "tokyo.png", stats = tempDir() / "tokyo.json";
    std::ofstream(glb, std::ios::binary)
        << geo_test::cityGlb(geo_test::Placement::NodeTranslation, 35.681236, 139.767125, 40.0);
    CliResult r = capture("--model " + glb.string() + " --width 64 --height 48 --validate --out " + out.string() +
                          " --stats " + stats.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string placed = "vedute-capture: " + glb.string() + ": placed upright: east-north-up at 35.68124 N, 139.7671";
    EXPECT_NE(r.output.find(placed), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("; frame: east-north-up at 35.68124 N"), std::string::npos) << r.output;
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(stats));
    const nlohmann::json& frame = j["city"]["frame"];
    EXPECT_EQ(frame["geocentric"], true);
    EXPECT_NEAR(frame["latitude_deg"].get<double>(), 35.681236, 1e-6);
    EXPECT_NEAR(frame["longitude_deg"].get<double>(), 139.767125, 1e-6);
    EXPECT_NEAR(frame["height_m"].get<double>(), 40.0, 0.01);

    r = capture("--model " + glb.string() + " --up 0,1,0 --width 64 --height 48 --out " + out.string() +
                " --stats " + stats.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("placed upright"), std::string::npos) << r.output;
    EXPECT_EQ(nlohmann::json::parse(std::ifstream(stats))["city"]["frame"]["geocentric"], false);

    for (const std::string bad : {"0,0,0", "nan,1,0"}) {
        r = capture("--model " + glb.string() + " --up " + bad + " --out " + out.string());
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_EQ(r.output, "vedute-capture: --up: must be y, z or a non-zero vector X,Y,Z of finite numbers (got " +
                                bad + ")\n");
    }
}

}  // namespace
