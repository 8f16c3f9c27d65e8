// --stream in the apps (issue 15): vedute-capture streams a written tileset
// and renders the view as the whole load does; vedute-bench --stream
// reports frames that waited (none), the GPU peak within its budget and
// the time to the first complete frame; vedute-view streams and shows it;
// misuse is a one-line error with nothing written.
#include "app_run.hpp"
#include "image/image_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using vedute::test::CliResult;
using vedute::test::runCommand;

namespace {

const std::string kCapture = VEDUTE_CAPTURE_EXE, kBench = VEDUTE_BENCH_EXE, kCitygen = VEDUTE_CITYGEN_EXE;

// A 3000-building city written as a tileset, once per process.
std::string tileset() {
    static const std::string path = [] {
        const fs::path dir = fs::temp_directory_path() / ("vedute_stream_cli_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        const CliResult r = runCommand(kCitygen + " --buildings 3000 --seed 4 --quiet --tileset " + (dir / "tileset.json").string());
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return (dir / "tileset.json").string();
    }();
    return path;
}

size_t pixelsDiffering(const vedute::image::Image8& a, const vedute::image::Image8& b, int levels) {
    size_t n = 0;
    for (size_t i = 0; i + 2 < std::min(a.rgb.size(), b.rgb.size()); i += 3) {
        bool d = false;
        for (size_t c = 0; c < 3; ++c) d |= std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])) > levels;
        n += d;
    }
    return n;
}

// vedute-capture `common` twice, with `streamArgs` and as the whole load;
// both images (empty after a failed run, which the test is told of).
struct StreamedAndWhole {
    vedute::image::Image8 streamed, whole;
};
StreamedAndWhole captureBoth(const vedute::test::TempDir& dir, const std::string& common, const std::string& streamArgs) {
    StreamedAndWhole out;
    const CliResult streamed = runCommand(kCapture + common + " " + streamArgs + " --out " + dir / "streamed.png");
    EXPECT_EQ(streamed.exitCode, 0) << streamed.output;
    const CliResult whole = runCommand(kCapture + common + " --out " + dir / "whole.png");
    EXPECT_EQ(whole.exitCode, 0) << whole.output;
    if (streamed.exitCode != 0 || whole.exitCode != 0) return out;
    out.streamed = vedute::image::readImage8(dir / "streamed.png");
    out.whole = vedute::image::readImage8(dir / "whole.png");
    EXPECT_EQ(out.streamed.width, out.whole.width);
    EXPECT_EQ(out.streamed.height, out.whole.height);
    return out;
}

}  // namespace

TEST(StreamCli, CaptureStreamsTheViewAndRendersItAsTheWholeLoad) {
    vedute::test::TempDir dir("vedute_stream_capture_");
    const std::string common = " --model " + tileset() + " --camera oblique --width 480 --height 320 --msaa 1 --quiet";
    const StreamedAndWhole both = captureBoth(dir, common, "--stream --gpu-budget 64");
    ASSERT_FALSE(both.streamed.rgb.empty());
    const vedute::image::Image8& a = both.streamed;
    const vedute::image::Image8& b = both.whole;
    // The frames differ by their origins' float rounding and the strokes'
    // jitter (seeded per tile when streamed): a few stroke pixels.
    EXPECT_LE(pixelsDiffering(a, b, 24), size_t(480) * 320 * 3 / 100);
    vedute::image::Image8 black = a;
    std::fill(black.rgb.begin(), black.rgb.end(), uint8_t(0));
    EXPECT_GT(pixelsDiffering(a, black, 8), size_t(480) * 320 / 2) << "something drawn";
}

// A camera path streamed in two shards (each frame's tiles settled before
// it is drawn) gives the frames of the whole load's sequence.
TEST(StreamCli, ASequenceStreamsEachFrameAsTheWholeLoadDrawsIt) {
    vedute::test::TempDir dir("vedute_stream_sequence_");
    const std::string path = dir / "fly.json";
    std::ofstream(path) << R"({"vedute_camera_path": 1, "interpolation": "linear", "keyframes": [
      {"time": 0.0, "position": [-500, -450, 260], "target": [0, 0, 0], "fov": 50},
      {"time": 0.3, "position": [150, -120, 40], "target": [200, 100, 10], "fov": 60}]})";
    // Strokes invisible: they jitter by tile when streamed (the still's test
    // covers them); the faces, shadows and windows must agree.
    const std::string style = dir / "faces.json";
    std::ofstream(style) << R"({"edges": {"alpha": 0}})";
    const std::string common = " --model " + tileset() + " --camera-path " + path + " --style " + style +
                               " --fps 10 --width 240 --height 160 --msaa 1 --quiet --validate";
    const std::string streamed = dir / "s/f_%02d.png", whole = dir / "w/f_%02d.png";
    for (const char* shard : {"0/2", "1/2"}) {
        const CliResult r =
            runCommand(kCapture + common + " --stream --gpu-budget 64 --shard " + shard + " --out " + streamed);
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    const CliResult w = runCommand(kCapture + common + " --out " + whole);
    ASSERT_EQ(w.exitCode, 0) << w.output;
    for (int k = 0; k < 4; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "f_%02d.png", k);
        const vedute::image::Image8 a = vedute::image::readImage8(dir / ("s/" + std::string(name)));
        const vedute::image::Image8 b = vedute::image::readImage8(dir / ("w/" + std::string(name)));
        ASSERT_EQ(a.width, b.width);
        // The frames' origins differ by float rounding: measured 0 pixels apart.
        EXPECT_LE(pixelsDiffering(a, b, 8), size_t(240) * 160 / 1000) << name;
        if (k > 0) {
            const vedute::image::Image8 previous =
                vedute::image::readImage8(dir / ("s/f_0" + std::string(1, char('0' + k - 1)) + ".png"));
            EXPECT_GT(pixelsDiffering(a, previous, 8), size_t(240) * 160 / 20) << name << ": the camera moved";
        }
    }
}

// A poster streamed (the whole image's tiles settled, then drawn tile by
// tile, 128 px a tile) is the image the whole load renders at once.
TEST(StreamCli, APosterStreamsTheWholeImageAndTilesItAsTheWholeLoad) {
    vedute::test::TempDir dir("vedute_stream_poster_");
    const std::string style = dir / "faces.json";
    std::ofstream(style) << R"({"edges": {"alpha": 0}})";  // strokes jitter by tile when streamed
    const std::string common = " --model " + tileset() + " --style " + style +
                               " --camera oblique --width 320 --height 200 --msaa 1 --quiet --validate";
    const StreamedAndWhole both = captureBoth(dir, common, "--stream --tile 128");
    ASSERT_FALSE(both.streamed.rgb.empty());
    // Tiles meet without seams, faces and shadows as the whole load's (measured: 0 pixels apart).
    EXPECT_LE(pixelsDiffering(both.streamed, both.whole, 8), size_t(320) * 200 / 1000);
}

TEST(StreamCli, BenchReportsNoWaitedFramesAndTheGpuPeakWithinTheBudget) {
    vedute::test::TempDir dir("vedute_stream_bench_");
    const CliResult r = runCommand(kBench + " --model " + tileset() +
                                   " --stream --gpu-budget 48 --workload orbit --frames 6 --width 320 --height 240 "
                                   "--quiet --json " + dir / "s.json");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(dir / "s.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& s = j.at("stream");
    EXPECT_EQ(s.at("frames_waited").get<int>(), 0);
    EXPECT_LE(s.at("gpu_bytes_peak").get<uint64_t>(), uint64_t(48) << 20);
    EXPECT_TRUE(s.at("first_complete_settled").get<bool>());
    EXPECT_GT(s.at("first_complete_tiles").get<int>(), 0);
    EXPECT_EQ(s.at("per_frame").size(), 6u);
    EXPECT_GT(s.at("tiles_loaded_total").get<int>(), 0);
}

TEST(StreamCli, MisuseIsOneLineAndWritesNothing) {
    vedute::test::TempDir dir("vedute_stream_misuse_");
    const std::string out = dir / "x.png";
    const struct {
        std::string args, says;
    } cases[] = {
        {"--stream", "needs --model"},
        {"--gpu-budget 64", "only with --stream"},
        {"--model " + tileset() + " --stream --gpu-budget 0", "--gpu-budget"},
        {"--model " + tileset() + " --stream --gpu-budget 1000000", "device memory"},
        {"--model " + tileset() + " --stream --no-cull", "GPU culling"},
        {"--model " + tileset() + " --stream --export " + (dir / "e.glb"), "not with --export or --stats"},
        {"--model " + tileset() + " --stream --stats " + (dir / "s.json"), "not with --export or --stats"},
    };
    for (const auto& c : cases) {
        const CliResult r = runCommand(kCapture + " " + c.args + " --out " + out);
        EXPECT_NE(r.exitCode, 0) << c.args;
        EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.args << ": " << r.output;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
}
