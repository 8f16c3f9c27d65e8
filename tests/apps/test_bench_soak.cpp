// vedute-bench --soak: 1,000 frames of a small city hold their memory steady
// (the CI soak: it fails when the growth check does), the report and CSV
// carry every sample, and leaks injected through the test hook
// VEDUTE_SOAK_INJECT_LEAK are caught end to end with exit status 8.
#include "test_support.hpp"
#include "app_run.hpp"

#include "render/style_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The CI soak's city: small, so that 1,000 frames take about 15 s here.
const std::string kSmallCity = "--sizes 300 --width 320 --height 180 --msaa 1 --quiet";

// Under AddressSanitizer, freed memory waits in a quarantine (256 MiB by
// default) that would read as RSS growth, and the allocator hands memory back
// to the system every few seconds, which moves RSS both ways. A small
// quarantine fills within the warm-up, and nothing is handed back; the
// options are appended to whatever ASAN_OPTIONS CI set (and ignored
// without ASan).
const std::string kAsanForSoak =
    "ASAN_OPTIONS=\"${ASAN_OPTIONS}:quarantine_size_mb=4:allocator_release_to_os_interval_ms=-1\" ";

int runBench(const std::string& env, const std::string& args, std::string* output) {
    vedute::test::CliResult r =
        vedute::test::runCommand(kAsanForSoak + env + " " + std::string(VEDUTE_BENCH_EXE) + " " + args);
    output->append(r.output);
    return r.exitCode;
}

struct TempDir : vedute::test::TempDir {
    TempDir() : vedute::test::TempDir("vedute_soak_") {}
};

uint64_t u64(const json& j) { return j.get<uint64_t>(); }

void expectSamples(const json& soak, uint64_t frames) {
    const json& samples = soak["samples"];
    ASSERT_EQ(samples.size(), frames / 100 + 1 + (frames % 100 != 0));  // every 100 frames, and the last
    const bool budget = soak["memory_budget_ext"].get<bool>();
    for (size_t i = 0; i < samples.size(); ++i) {
        const json& s = samples[i];
        for (const char* k : {"frame", "seconds", "style", "host_rss_bytes", "host_hwm_bytes", "host_anon_bytes",
                              "gpu_memory_bytes", "gpu_memory_peak_bytes", "heap_usage_bytes"})
            ASSERT_TRUE(s.contains(k)) << k;
        EXPECT_EQ(u64(s["frame"]), std::min<uint64_t>(i * 100, frames));
        EXPECT_GT(u64(s["host_rss_bytes"]), 0u);
        EXPECT_GE(u64(s["host_hwm_bytes"]), u64(s["host_rss_bytes"]));
        EXPECT_GT(u64(s["host_anon_bytes"]), 0u);
        EXPECT_LE(u64(s["host_anon_bytes"]), u64(s["host_rss_bytes"]));
        EXPECT_GT(u64(s["gpu_memory_bytes"]), 0u);
        EXPECT_GE(u64(s["gpu_memory_peak_bytes"]), u64(s["gpu_memory_bytes"]));
        EXPECT_EQ(s["heap_usage_bytes"].is_null(), !budget);
        if (i > 0) {
            EXPECT_GE(s["seconds"].get<double>(), samples[i - 1]["seconds"].get<double>());
        }
    }
}

}  // namespace

// The CI soak: passes only when the growth check finds nothing.
TEST(BenchSoak, ThousandFramesOfASmallCityHoldTheirMemory) {
    TempDir dir;
    std::string out;
    const int rc =
        runBench("", "--soak 1000 " + kSmallCity + " --json " + dir / "s.json" + " --csv " + dir / "s.csv", &out);
    ASSERT_EQ(rc, 0) << out;
    const json j = json::parse(std::ifstream(dir / "s.json"));
    EXPECT_EQ(j["schema"], "vedute-bench-report/1");
    EXPECT_EQ(u64(j["config"]["soak"]), 1000u);
    EXPECT_TRUE(j["runs"].empty());
    const json& soak = j["soak"];
    ASSERT_TRUE(soak.is_object());
    EXPECT_TRUE(soak["passed"].get<bool>());
    EXPECT_TRUE(soak["growth"].is_null());
    EXPECT_EQ(u64(soak["frames"]), 1000u);
    EXPECT_EQ(u64(soak["objects"]), 300u);
    EXPECT_EQ(u64(soak["style_every"]), 50u);
    EXPECT_EQ(u64(soak["sample_every"]), 100u);
    EXPECT_GT(soak["frames_per_s"].get<double>(), 0.0);
    // Every preset, the default --style first.
    const auto styles = soak["styles"].get<std::vector<std::string>>();
    ASSERT_EQ(styles.size(), vedute::render::builtinStyleNames().size());
    EXPECT_EQ(styles[0], vedute::render::kDefaultStyle);
    const uint64_t cycle = styles.size() * 50;  // more than a fifth of 1,000 frames (6 presets: 300)
    EXPECT_EQ(u64(soak["warmup_frames"]), (std::max<uint64_t>(200, cycle) + 99) / 100 * 100);
    EXPECT_EQ(u64(soak["baseline_frames"]), cycle);
    EXPECT_TRUE(soak["checked"].get<bool>());
    expectSamples(soak, 1000);

    std::ifstream csv(dir / "s.csv");
    std::string line;
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(line, "frame,seconds,style,host_rss_bytes,host_hwm_bytes,host_anon_bytes,gpu_memory_bytes,"
                    "gpu_memory_peak_bytes,heap_usage_bytes");
    size_t rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 11u);
}

// Without --soak-styles: every preset, the --style given first.
TEST(BenchSoak, CyclesEveryPresetStartingWithTheStyleGiven) {
    std::string out;
    ASSERT_EQ(runBench("", "--soak 1 --style ink " + kSmallCity, &out), 0) << out;
    const json j = json::parse(out);
    const auto styles = j["soak"]["styles"].get<std::vector<std::string>>();
    ASSERT_EQ(styles.size(), vedute::render::builtinStyleNames().size());
    EXPECT_EQ(styles[0], "ink");
    for (const std::string& name : vedute::render::builtinStyleNames())
        EXPECT_EQ(std::count(styles.begin(), styles.end(), name), 1) << name;
    EXPECT_FALSE(j["soak"]["checked"].get<bool>());  // one frame: all warm-up
    EXPECT_TRUE(j["soak"]["passed"].get<bool>());
    expectSamples(j["soak"], 1);
}

TEST(BenchSoak, SoakStylesGivesTheCycle) {
    std::string out;
    ASSERT_EQ(runBench("", "--soak 1 --soak-styles plan,ink " + kSmallCity, &out), 0) << out;
    const json j = json::parse(out);
    EXPECT_EQ(j["soak"]["styles"], json::array({"plan", "ink"}));
    EXPECT_EQ(u64(j["soak"]["baseline_frames"]), 100u);
    EXPECT_EQ(u64(j["soak"]["warmup_frames"]), 200u);
}

// The growth the host tolerance (1 MiB) must catch: 4 KiB a frame for 1,000
// frames, seen as about 1.9-2.8 MiB between the warm-up and the end (not
// more: nothing else grew).
TEST(BenchSoak, AHostLeakOfFourKiBAFrameFails) {
    TempDir dir;
    std::string out;
    const int rc = runBench("VEDUTE_SOAK_INJECT_LEAK=host:4096",
                            "--soak 1000 " + kSmallCity + " --json " + dir / "s.json", &out);
    EXPECT_EQ(rc, 8) << out;
    EXPECT_NE(out.find("vedute-bench: soak: host anonymous memory (RssAnon) grew from "), std::string::npos) << out;
    // The report is written before the verdict.
    const json j = json::parse(std::ifstream(dir / "s.json"));
    EXPECT_FALSE(j["soak"]["passed"].get<bool>());
    EXPECT_EQ(j["soak"]["growth"]["what"], "host anonymous memory (RssAnon)");
    const json& g = j["soak"]["growth"];
    EXPECT_LE(u64(g["from_frame"]), u64(j["soak"]["warmup_frames"]));
    EXPECT_GE(u64(g["to_frame"]), 800u);  // the least of the last three samples
    const uint64_t grew = u64(g["to"]) - u64(g["from"]);
    // 4 KiB for each frame between the two samples, of which the resident
    // set showed 83-100 % (the allocator's own pages absorb some: 1.9 MiB
    // over 600 frames was seen on a loaded machine under the sanitizers).
    const uint64_t leaked = 4096u * (u64(g["to_frame"]) - u64(g["from_frame"]));
    EXPECT_GT(grew, leaked * 3 / 4);
    EXPECT_LT(grew, 6144u * 1024);
}

TEST(BenchSoak, ADeviceLeakFails) {
    std::string out;
    // Six styles named (a 300-frame style cycle, so the warm-up ends at frame
    // 300 however many presets there are).
    const int rc = runBench("VEDUTE_SOAK_INJECT_LEAK=device:4096",
                            "--soak 400 --soak-styles panorama,plan,ink,pencil,charcoal,blueprint " + kSmallCity, &out);
    EXPECT_EQ(rc, 8) << out;
    EXPECT_NE(out.find("vedute-bench: soak: device memory held grew from "), std::string::npos) << out;
    // 100 frames after the warm-up's last sample (frame 300), 4 KiB each.
    EXPECT_NE(out.find("(frame 300) to "), std::string::npos) << out;
    EXPECT_NE(out.find("(frame 400), +409600 bytes (tolerance 0)"), std::string::npos) << out;
}

TEST(BenchSoak, ASweepReportHasNoSoak) {
    std::string out;
    ASSERT_EQ(runBench("", "--sizes 10 --frames 1 --warmup 0 --width 64 --height 64 --quiet", &out), 0) << out;
    const json j = json::parse(out);
    ASSERT_TRUE(j.contains("soak"));
    EXPECT_TRUE(j["soak"].is_null());
    EXPECT_EQ(u64(j["config"]["soak"]), 0u);
}

TEST(BenchSoak, RejectsWhatOnlyTheSweepDoes) {
    for (const char* other : {"--frames 5", "--warmup 1", "--workload street", "--compare direct", "--calibrate"}) {
        std::string out;
        EXPECT_EQ(runBench("", std::string("--soak 10 --sizes 10 ") + other, &out), 1) << other;
        const std::string name = std::string(other).substr(0, std::string(other).find(' '));
        EXPECT_NE(out.find(name + ": cannot be combined with --soak"), std::string::npos) << out;
    }
    std::string out;
    EXPECT_EQ(runBench("", "--soak-styles ink --sizes 10", &out), 1);
    EXPECT_NE(out.find("--soak-styles: needs --soak N"), std::string::npos) << out;
    out.clear();
    EXPECT_EQ(runBench("", "--soak 10 --soak-styles ink,nosuch --sizes 10", &out), 1);
    EXPECT_NE(out.find("--style nosuch: no such built-in style"), std::string::npos) << out;
    out.clear();
    EXPECT_EQ(runBench("", "--soak 0", &out), 1);
    EXPECT_NE(out.find("--soak"), std::string::npos) << out;
    out.clear();
    EXPECT_EQ(runBench("VEDUTE_SOAK_INJECT_LEAK=lots", "--soak 1 " + kSmallCity, &out), 1);
    EXPECT_NE(out.find("VEDUTE_SOAK_INJECT_LEAK: expected host:BYTES or device:BYTES"), std::string::npos) << out;
}
