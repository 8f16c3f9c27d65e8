// vedute-bench: a tiny sweep in CI whose JSON report has every documented
// field with consistent counts. No timing thresholds.
#include "test_support.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

int runBench(const std::string& args, std::string* output) {
    std::string cmd = std::string(VEDUTE_BENCH_EXE) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return -1;
    std::array<char, 4096> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), p)) output->append(buf.data(), n);
    int status = pclose(p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Bench, TinySweepWritesAConsistentReport) {
    fs::path dir = fs::temp_directory_path() / ("vedute_bench_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string out;
    int rc = runBench("--sizes 100,1000 --frames 3 --warmup 1 --width 320 --height 180 --validate --quiet --json " +
                          (dir / "r.json").string() + " --csv " + (dir / "r.csv").string(),
                      &out);
    ASSERT_EQ(rc, 0) << out;
    nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "r.json"));
    for (const char* k : {"device", "git_revision", "date", "config", "runs"}) ASSERT_TRUE(j.contains(k)) << k;
    for (const char* k : {"name", "type", "driver", "lp_num_threads"}) EXPECT_TRUE(j["device"].contains(k)) << k;
    ASSERT_EQ(j["runs"].size(), 2u);
    for (const auto& run : j["runs"]) {
        for (const char* k : {"buildings", "generate_s", "mesh_s", "upload_s", "gpu_scene_bytes", "triangles", "edges",
                              "frames", "summary", "peak_rss_mib"})
            ASSERT_TRUE(run.contains(k)) << k;
        ASSERT_EQ(run["frames"].size(), 3u);
        for (const auto& f : run["frames"]) {
            EXPECT_LE(f["objects_drawn"].get<uint64_t>(), run["buildings"].get<uint64_t>());
            EXPECT_LE(f["edges_drawn"].get<uint64_t>(), f["edges_submitted"].get<uint64_t>());
            EXPECT_LE(f["edge_draws_full"].get<uint64_t>() + f["edge_draws_middle"].get<uint64_t>(),
                      f["objects_drawn"].get<uint64_t>() + f["prisms_drawn"].get<uint64_t>());
            double sum = 0;
            for (auto& [name, ms] : f["passes_ms"].items()) {
                EXPECT_GE(ms.get<double>(), 0.0) << name;
                sum += ms.get<double>();
            }
            EXPECT_NEAR(sum, f["gpu_ms"].get<double>(), 1e-6);
            EXPECT_LE(sum, f["wall_ms"].get<double>() * 1.01 + 0.1);  // the passes fit in the frame
        }
        for (const char* k : {"median", "p95", "p99", "min", "max"}) EXPECT_TRUE(run["summary"]["wall_ms"].contains(k));
        EXPECT_LE(run["summary"]["wall_ms"]["min"].get<double>(), run["summary"]["wall_ms"]["max"].get<double>());
    }
    std::ifstream csv(dir / "r.csv");
    std::string line;
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 1 + 2 * 3);  // header + one row per timed frame
}

TEST(Bench, BadSizesAreOneLineErrors) {
    std::string out;
    EXPECT_EQ(runBench("--sizes 100,abc", &out), 1);
    EXPECT_NE(out.find("--sizes: expected comma-separated building counts"), std::string::npos) << out;
}

}  // namespace
