// vedute-capture's posters as a user runs them: an image rendered in tiles
// and streamed to the file equals the image rendered whole; a sharded
// poster assembled equals the unsharded one; memory does not grow with the
// poster; bad sizes, tiles and paper are one-line errors that write nothing.
#include "test_support.hpp"
#include "app_run.hpp"

#include "image/image_io.hpp"
#include "image/image_stream.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

using vedute::test::CliResult;
using vedute::test::TempDir;

CliResult capture(const std::string& args) { return vedute::test::runCommand(std::string(VEDUTE_CAPTURE_EXE) + " " + args); }

size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

nlohmann::json statsOf(const std::string& path) { return nlohmann::json::parse(std::ifstream(path)); }

// A small city from above with strokes and shadows (the default style), no MSAA.
const std::string kCity = "--buildings 60 --seed 4 --msaa 1 --validate --quiet ";

TEST(PosterCli, TiledPngEqualsTheImageRenderedWhole) {
    TempDir dir("vedute_poster_");
    const std::string whole = dir / "whole.png", tiled = dir / "tiled.png", stats = dir / "tiled.json";
    CliResult r = capture(kCity + "--width 1024 --height 1024 --out " + whole);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = capture(kCity + "--width 1024 --height 1024 --tile 256 --out " + tiled + " --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json p = statsOf(stats)["poster"];
    EXPECT_EQ(p["tiles"], 16);
    EXPECT_EQ(p["tiles_rendered"], 16);
    EXPECT_GT(p["band_buffer_mib"].get<double>(), 0.0);  // PNG: one band of tiles
    const vedute::image::Image8 a = vedute::image::readImage8(whole), b = vedute::image::readImage8(tiled);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    // As in tests/render/test_image_window.cpp: pixel centres on a triangle
    // edge may flip; no more than 0.2% of pixels by more than 8 levels.
    size_t over = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
        if (m > 8) ++over;
    }
    EXPECT_LE(double(over), 0.002 * 1024 * 1024) << over << " pixels differ by more than 8 levels";
}

// Exact equality of two images as linear floats (16-bit TIFF samples).
void expectSamePixels(const std::string& a, const std::string& b) {
    const vedute::image::ImageRGBA x = vedute::image::readImageRGBA(a), y = vedute::image::readImageRGBA(b);
    ASSERT_EQ(x.width, y.width);
    ASSERT_EQ(x.height, y.height);
    size_t differ = 0;
    for (size_t i = 0; i < x.pixels.size(); ++i) differ += x.pixels[i] != y.pixels[i];
    EXPECT_EQ(differ, 0u) << a << " and " << b;
}

TEST(PosterCli, TwoShardsAssembledGiveTheUnshardedPosterAndRerunsSkipCompleteTiles) {
    TempDir dir("vedute_poster_");
    // 500 x 380 in 128 px tiles: the last column and row are cut at the edge.
    const std::string size = "--width 500 --height 380 --tile 128 ";
    const std::string one = dir / "one.tif", tiles = dir / "tiles", assembled = dir / "assembled.tif";
    CliResult r = capture(kCity + size + "--out " + one);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* shard : {"0/2", "1/2"}) {
        r = capture(kCity + size + "--out " + assembled + " --shard " + shard + " --tiles-dir " + tiles);
        ASSERT_EQ(r.exitCode, 0) << shard << ": " << r.output;
    }
    EXPECT_FALSE(fs::exists(assembled));  // shards write tiles only
    EXPECT_TRUE(fs::exists(tiles + "/tile_r0002_c0003.exr"));
    // A rerun of a finished shard renders nothing.
    const std::string stats = dir / "rerun.json";
    r = capture(kCity + size + "--out " + assembled + " --shard 1/2 --tiles-dir " + tiles + " --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(statsOf(stats)["poster"]["tiles_rendered"], 0);
    EXPECT_EQ(statsOf(stats)["poster"]["tiles_skipped"], 12);

    r = capture("--assemble " + tiles + " --quiet");  // the job's --out
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectSamePixels(one, assembled);
    const std::string png = dir / "assembled.png", onePng = dir / "one.png";
    ASSERT_EQ(capture("--assemble " + tiles + " --quiet --out " + png).exitCode, 0);
    ASSERT_EQ(capture(kCity + size + "--out " + onePng).exitCode, 0);
    EXPECT_EQ(vedute::image::readImage8(png).rgb, vedute::image::readImage8(onePng).rgb);

    // A tile lost: named in one line, nothing written.
    fs::remove(tiles + "/tile_r0001_c0002.exr");
    const std::string none = dir / "none.tif";
    r = capture("--assemble " + tiles + " --out " + none);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("tile_r0001_c0002.exr (row 1, column 2) is missing or incomplete (1 of 12 tiles)"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(none));
}

TEST(PosterCli, PeakMemoryOfAPosterFourTimesTheSideGrowsLessThanHalf) {
    TempDir dir("vedute_poster_");
    auto peak = [&](const std::string& side) {
        const std::string stats = dir / (side + ".json");
        CliResult r = capture("--buildings 30 --msaa 1 --quiet --tile 512 --width " + side + " --height " + side +
                              " --out " + dir / (side + ".png") + " --stats " + stats);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return statsOf(stats)["poster"]["peak_host_mib"].get<double>();
    };
    const double small = peak("1024"), large = peak("4096");
    std::printf("peak host memory: 1024^2 %.1f MiB, 4096^2 %.1f MiB (x%.2f)\n", small, large, large / small);
    ASSERT_GT(small, 0.0);
    EXPECT_LT(large, 1.5 * small);
}

TEST(PosterCli, BadSizesTilesAndPaperAreOneLineErrorsThatWriteNothing) {
    TempDir dir("vedute_poster_");
    const std::string out = dir / "bad.tif";
    struct Case {
        std::string args, message;
    };
    const std::vector<Case> cases = {
        {"--width 0", "--width: must be a whole number between 1 and 1000000 (got 0)"},
        {"--height -5", "--height: must be a whole number between 1 and 1000000 (got -5)"},
        {"--width 10000000", "--width: must be a whole number between 1 and 1000000 (got 10000000)"},
        {"--tile 100", "--tile: must be a multiple of 16 (got 100)"},
        {"--tile 1048576", "--tile: must be a whole number between 16 and 1000000 (got 1048576)"},
        {"--tile 65536", "--tile: 65536 px is beyond the largest image"},
        {"--paper B7", "--paper: unknown paper size 'B7' (use A0..A6, letter or tabloid)"},
        {"--paper A4 --dpi 0", "--dpi: must be a number between 10 and 2400"},
        {"--paper A4 --dpi lots", "--dpi: must be a number between 10 and 2400"},
        {"--dpi 300", "--dpi: only with --paper"},
        {"--landscape", "--landscape: only with --paper"},
        {"--paper A4 --width 100", "--paper: gives the image size: not with --width or --height"},
        {"--tile 256 --frames 3", "--frames: a poster renders each tile once"},
    };
    for (const Case& c : cases) {
        CliResult r = capture("--buildings 10 --quiet " + c.args + " --out " + out);
        EXPECT_NE(r.exitCode, 0) << c.args;
        EXPECT_EQ(lines(r.output), 1u) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
    // An output folder that cannot be written: a file stands where it should be.
    std::ofstream(dir / "file") << "x";
    CliResult r = capture("--buildings 10 --quiet --tile 256 --width 600 --height 400 --out " + dir / "file/p.tif");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("is a file, not a folder"), std::string::npos) << r.output;
    r = capture("--buildings 10 --quiet --tile 256 --width 600 --height 400 --out " + out + " --shard 0/2 --tiles-dir " +
                dir / "file/tiles");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(PosterCli, APosterStoppedMidWayLeavesNoFile) {
    TempDir dir("vedute_poster_");
    for (const char* name : {"lost.png", "lost.tif"}) {
        SCOPED_TRACE(name);
        // The third fence wait reads as a lost device: tiles are written by then.
        CliResult r = vedute::test::runCommand("VEDUTE_SIMULATE_DEVICE_LOST=3 " + std::string(VEDUTE_CAPTURE_EXE) + " " +
                                               kCity + "--width 512 --height 512 --tile 128 --out " + dir / name);
        EXPECT_EQ(r.exitCode, 5) << r.output;
        EXPECT_EQ(lines(r.output), 1u) << r.output;
        EXPECT_TRUE(fs::is_empty(fs::path(dir / ""))) << "no poster and no temporary file";
    }
}

TEST(PosterCli, PaperSizesAtTheirDpi) {
    TempDir dir("vedute_poster_");
    // A6 at 50 dpi: 105 x 148 mm -> 207 x 291 px; landscape swaps them.
    const std::string stats = dir / "a6.json";
    CliResult r = capture(kCity + "--paper a6 --dpi 50 --landscape --out " + dir / "a6.png" + " --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json j = statsOf(stats);
    EXPECT_EQ(j["image"]["width"], 291);
    EXPECT_EQ(j["image"]["height"], 207);
    EXPECT_EQ(j["poster"]["tiles"], 1);
    const vedute::image::Image8 img = vedute::image::readImage8(dir / "a6.png");
    EXPECT_EQ(img.width, 291u);
    EXPECT_EQ(img.height, 207u);
}

// A screen-sized still in a Slurm array (a sweep of seeds) is each task's
// own image: the scheduler's index shards only posters. Given --shard, a
// still is a one-tile poster whose tile shard 0 owns; the other shards write
// no tile and no --export (shard 0 writes it).
TEST(PosterCli, AStillInASlurmArrayIsItsOwnImageAndOnlyShardZeroExports) {
    TempDir dir("vedute_poster_");
    const std::string out = dir / "still.png";
    CliResult r = vedute::test::runCommand("SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=3 " +
                                           std::string(VEDUTE_CAPTURE_EXE) + " " + kCity +
                                           "--width 160 --height 90 --out " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out)) << "the task's own still";
    EXPECT_FALSE(fs::exists(out + ".tiles"));
    const std::string exported = dir / "city.glb";
    r = capture(kCity + "--width 160 --height 90 --out " + (dir / "p.png") + " --shard 1/2 --export " + exported);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_FALSE(fs::exists(exported)) << "shard 1 leaves the export to shard 0";
    r = capture(kCity + "--width 160 --height 90 --out " + (dir / "p.png") + " --shard 0/2 --export " + exported);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(exported));
    // Timed frames are for stills: a sharded poster is refused before any work.
    r = capture(kCity + "--width 160 --height 90 --out " + (dir / "q.png") + " --shard 0/2 --frames 3");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("--frames: a poster renders each tile once"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "q.png.tiles"));
}

}  // namespace
