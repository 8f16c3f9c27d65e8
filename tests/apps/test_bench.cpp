// vedute-bench: a tiny sweep in CI whose JSON report has every documented
// field (apps/bench/report.cpp, README) with consistent counts, its CSV and
// SVG, the camera-path and model workloads, and one-line errors for bad
// inputs. No timing thresholds.
#include "test_support.hpp"
#include "app_run.hpp"

#include "city/generator.hpp"
#include "models/gltf_export.hpp"
#include "models/model.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

int runBench(const std::string& args, std::string* output) {
    vedute::test::CliResult r = vedute::test::runCommand(std::string(VEDUTE_BENCH_EXE) + " " + args);
    output->append(r.output);
    return r.exitCode;
}

struct TempDir : vedute::test::TempDir {
    TempDir() : vedute::test::TempDir("vedute_bench_") {}
};

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string readFile(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

const char* const kSummaryKeys[] = {"median", "p95", "p99", "min", "max"};
const char* const kPipelineKeys[] = {"input_assembly_primitives", "vertex_invocations", "clipping_invocations",
                                     "clipping_primitives", "fragment_invocations", "compute_invocations"};

void expectSummary(const json& s, const std::string& what) {
    ASSERT_TRUE(s.is_object()) << what;
    for (const char* k : kSummaryKeys) EXPECT_TRUE(s.contains(k) && s[k].is_number()) << what << "/" << k;
    EXPECT_LE(s["min"].get<double>(), s["median"].get<double>()) << what;
    EXPECT_LE(s["median"].get<double>(), s["p95"].get<double>()) << what;
    EXPECT_LE(s["p95"].get<double>(), s["p99"].get<double>()) << what;
    EXPECT_LE(s["p99"].get<double>(), s["max"].get<double>()) << what;
}

uint64_t u64(const json& j) { return j.get<uint64_t>(); }

// Every documented field of one run, and its counts consistent.
void expectConsistentRun(const json& run, size_t frames, bool calibrated, bool pipelineStats) {
    for (const char* k : {"size", "source", "model", "generate_s", "mesh_s", "upload_s", "gpu_scene_bytes", "triangles",
                          "edges", "objects", "gpu_memory_bytes", "gpu_memory_peak_bytes", "peak_host_mib", "frames", "summary",
                          "pipeline_warmup_s", "parts"})
        ASSERT_TRUE(run.contains(k)) << k;
    EXPECT_GT(u64(run["gpu_memory_bytes"]), u64(run["gpu_scene_bytes"]));  // the scene, the target, the renderer
    EXPECT_GE(u64(run["objects"]), u64(run["size"]));  // the buildings (or a model's objects), and groups of trees
    EXPECT_GE(u64(run["gpu_memory_peak_bytes"]), u64(run["gpu_memory_bytes"]));
    EXPECT_GT(run["peak_host_mib"].get<double>(), 0.0);
    ASSERT_EQ(run["frames"].size(), frames);
    for (const auto& f : run["frames"]) {
        for (const char* k : {"wall_ms", "gpu_ms", "cpu_record_ms", "passes_ms", "triangles_submitted", "triangles_drawn",
                              "edges_submitted", "edges_drawn", "edges_full", "edges_middle", "objects_drawn",
                              "objects_frustum_culled", "objects_occluded", "objects_generalized_away",
                              "clusters_visible", "clusters_occluded", "edge_draws_full", "edge_draws_middle", "prisms_drawn",
                              "quads_drawn", "shaded_pixels", "pipeline", "floor_ms", "floor_ratio"})
            ASSERT_TRUE(f.contains(k)) << k;
        // Drawn never exceeds submitted.
        EXPECT_LE(u64(f["edges_drawn"]), u64(f["edges_submitted"]));
        // Draws are of objects and of the clusters of objects cut into them.
        EXPECT_LE(u64(f["objects_drawn"]), u64(run["objects"]) + u64(run["parts"]) + u64(f["prisms_drawn"]));
        EXPECT_LE(u64(f["clusters_occluded"]), u64(f["clusters_visible"]));
        EXPECT_LE(u64(f["triangles_submitted"]), u64(run["triangles"]));
        EXPECT_LE(u64(f["edges_submitted"]), u64(run["edges"]));
        EXPECT_EQ(u64(f["edges_full"]) + u64(f["edges_middle"]), u64(f["edges_drawn"]));
        EXPECT_LE(u64(f["edge_draws_full"]) + u64(f["edge_draws_middle"]),
                  u64(f["objects_drawn"]) + u64(f["prisms_drawn"]));
        EXPECT_GE(u64(f["quads_drawn"]), u64(f["edges_drawn"]));
        // The passes fit in the frame.
        double sum = 0;
        for (auto& [name, ms] : f["passes_ms"].items()) {
            EXPECT_GE(ms.get<double>(), 0.0) << name;
            sum += ms.get<double>();
        }
        EXPECT_NEAR(sum, f["gpu_ms"].get<double>(), 1e-6);
        EXPECT_LE(sum, f["wall_ms"].get<double>() * 1.01 + 0.1);
        EXPECT_LE(f["cpu_record_ms"].get<double>(), f["wall_ms"].get<double>());
        if (pipelineStats) {
            ASSERT_TRUE(f["pipeline"].is_object());
            ASSERT_TRUE(f["triangles_drawn"].is_number());
            EXPECT_LE(u64(f["triangles_drawn"]), u64(f["triangles_submitted"]));
            EXPECT_GT(u64(f["triangles_drawn"]), 0u);
            for (const char* k : kPipelineKeys) EXPECT_TRUE(f["pipeline"].contains(k)) << k;
            // The totals are the passes' sums, and every timed GPU pass but the read-back has counts.
            for (const char* k : kPipelineKeys) {
                uint64_t s = 0;
                for (auto& [name, c] : f["pipeline"]["passes"].items()) s += u64(c[k]);
                EXPECT_EQ(s, u64(f["pipeline"][k])) << k;
            }
            for (auto& [name, ms] : f["passes_ms"].items()) {
                if (name != "readback") {
                    EXPECT_TRUE(f["pipeline"]["passes"].contains(name)) << name;
                }
            }
            EXPECT_EQ(u64(f["shaded_pixels"]), u64(f["pipeline"]["fragment_invocations"]));
            EXPECT_LE(u64(f["pipeline"]["clipping_invocations"]), u64(f["pipeline"]["input_assembly_primitives"]));
        }
        if (calibrated) {
            ASSERT_TRUE(f["floor_ms"].is_number());
            EXPECT_GT(f["floor_ms"].get<double>(), 0.0);
            EXPECT_NEAR(f["floor_ratio"].get<double>(), f["wall_ms"].get<double>() / f["floor_ms"].get<double>(), 1e-6);
            ASSERT_TRUE(f["device_floor_ms"].is_number());
            EXPECT_GT(f["device_floor_ms"].get<double>(), 0.0);
            EXPECT_NEAR(f["device_floor_ratio"].get<double>(),
                        f["wall_ms"].get<double>() / f["device_floor_ms"].get<double>(), 1e-6);
        } else {
            EXPECT_TRUE(f["floor_ms"].is_null());
            EXPECT_TRUE(f["floor_ratio"].is_null());
            EXPECT_TRUE(f["device_floor_ms"].is_null());
            EXPECT_TRUE(f["device_floor_ratio"].is_null());
        }
    }
    const json& s = run["summary"];
    for (const char* k : {"wall_ms", "gpu_ms", "cpu_record_ms", "edges_drawn", "quads_drawn", "shaded_pixels"})
        expectSummary(s[k], k);
    for (auto& [name, v] : run["frames"][0]["passes_ms"].items()) expectSummary(s["passes_ms"][name], "passes_ms/" + name);
    for (const char* k : {"triangles_drawn", "floor_ms", "floor_ratio", "device_floor_ms", "device_floor_ratio"})
        ASSERT_TRUE(s.contains(k)) << k;
    if (pipelineStats) expectSummary(s["triangles_drawn"], "triangles_drawn");
    if (calibrated) {
        expectSummary(s["floor_ms"], "floor_ms");
        expectSummary(s["floor_ratio"], "floor_ratio");
        expectSummary(s["device_floor_ms"], "device_floor_ms");
        expectSummary(s["device_floor_ratio"], "device_floor_ratio");
    }
}

void expectHeader(const json& j) {
    for (const char* k : {"schema", "device", "git_revision", "date", "config", "calibration", "runs", "scaling"})
        ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["schema"], "vedute-bench-report/1");
    for (const char* k : {"name", "type", "driver", "api_version", "lp_num_threads", "pipeline_statistics"})
        EXPECT_TRUE(j["device"].contains(k)) << k;
    for (const char* k : {"workload", "camera_path", "model", "sizes", "width", "height", "msaa", "samples", "style",
                          "warmup", "frames", "seed", "cull_mode", "gpu_driven", "deterministic_cull",
                          "occlusion_culling", "edge_method", "pipeline_warmup"})
        EXPECT_TRUE(j["config"].contains(k)) << k;
}

TEST(Bench, TinySweepWritesAConsistentReport) {
    TempDir dir;
    std::string out;
    int rc = runBench("--sizes 100,1000 --frames 3 --warmup 1 --width 320 --height 180 --validate --quiet --calibrate "
                      "--calibrate-boxes 100 --json " + dir / "r.json" + " --csv " + dir / "r.csv" + " --plot " +
                          dir / "r.svg",
                      &out);
    ASSERT_EQ(rc, 0) << out;
    json j = json::parse(std::ifstream(dir / "r.json"));
    expectHeader(j);
    const bool stats = j["device"]["pipeline_statistics"].get<bool>();
    const json& cal = j["calibration"];
    ASSERT_TRUE(cal.is_object());
    for (const char* k : {"boxes", "fill_layers", "frames", "triangles", "quads", "pixels", "tone_fragments",
                          "edge_fragments", "tone_ms", "edges_ms", "fill_ms", "triangles_per_s", "quads_per_s",
                          "pixels_per_s", "net_of_fill", "device_probes"})
        EXPECT_TRUE(cal.contains(k)) << k;
    EXPECT_EQ(u64(cal["boxes"]), 100u);
    EXPECT_EQ(u64(cal["quads"]), 100u * 12u);  // every edge of every box, LOD off
    for (const char* k : {"triangles_per_s", "quads_per_s", "pixels_per_s"}) EXPECT_GT(cal[k].get<double>(), 0.0) << k;

    ASSERT_EQ(j["runs"].size(), 2u);
    EXPECT_EQ(u64(j["runs"][0]["size"]), 100u);
    EXPECT_EQ(u64(j["runs"][1]["size"]), 1000u);
    for (const auto& run : j["runs"]) {
        EXPECT_EQ(run["source"], "generated");
        EXPECT_EQ(run["model"], "");
        expectConsistentRun(run, 3, true, stats);
    }
    // Two sizes: every scaling exponent is fitted.
    const json& sc = j["scaling"];
    ASSERT_TRUE(sc.is_object());
    EXPECT_EQ(sc["sizes"], json::array({100, 1000}));
    for (const char* k : {"frame_ms", "gpu_ms", "gpu_memory_bytes", "peak_host_mib", "upload_s"}) {
        ASSERT_TRUE(sc[k].is_object()) << k;
        EXPECT_TRUE(sc[k]["exponent"].is_number()) << k;
        EXPECT_GT(sc[k]["coefficient"].get<double>(), 0.0) << k;
        EXPECT_EQ(u64(sc[k]["points"]), 2u) << k;
    }
    EXPECT_GT(sc["gpu_memory_bytes"]["exponent"].get<double>(), 0.0);  // a bigger city takes more memory

    // CSV: header + one row per timed frame, every row as wide as the header.
    std::ifstream csv(dir / "r.csv");
    std::string line, header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("size,source,frame,wall_ms,gpu_ms,cpu_record_ms,", 0), 0u) << header;
    int rows = 0;
    auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
    while (std::getline(csv, line)) {
        ++rows;
        EXPECT_EQ(columns(line), columns(header)) << line;
    }
    EXPECT_EQ(rows, 2 * 3);

    // SVG: well-formed-ish, one group per pass.
    std::string svg = readFile(dir / "r.svg");
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    std::set<std::string> passes;
    for (const auto& run : j["runs"])
        for (auto& [name, v] : run["summary"]["passes_ms"].items()) passes.insert(name);
    size_t groups = 0;
    for (size_t at = svg.find("<g class=\"pass\""); at != std::string::npos; at = svg.find("<g class=\"pass\"", at + 1)) ++groups;
    EXPECT_EQ(groups, passes.size());
    for (const auto& p : passes) EXPECT_NE(svg.find("data-pass=\"" + p + "\""), std::string::npos) << p;
    EXPECT_EQ(std::count(svg.begin(), svg.end(), '<'), std::count(svg.begin(), svg.end(), '>'));
    EXPECT_NE(svg.find("city size (buildings, log scale)"), std::string::npos);
}

bool positiveFinite(const json& v) { return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() > 0; }

// One device probe: its time, rate and fragments (fragmentsPerWork: what
// its geometry covers, whole pixels, per pixel, triangle or quad).
void expectProbe(const json& p, const std::string& name, uint64_t fragmentsPerWork, bool pipelineStats) {
    for (const char* k : {"work", "layers", "fragments", "counted_fragments", "best_ms", "median_ms", "per_s"})
        ASSERT_TRUE(p.contains(k)) << name << "/" << k;
    EXPECT_GT(u64(p["work"]), 0u) << name;
    EXPECT_GE(u64(p["layers"]), 1u) << name;
    for (const char* k : {"best_ms", "median_ms", "per_s"}) EXPECT_TRUE(positiveFinite(p[k])) << name << "/" << k;
    EXPECT_LE(p["best_ms"].get<double>(), p["median_ms"].get<double>()) << name;
    EXPECT_EQ(u64(p["fragments"]), u64(p["work"]) * fragmentsPerWork) << name;
    // The probe draws what it says: every fragment it expects. Devices may
    // count more (lavapipe counts whole 4 x 4 blocks: a 3 px wide stroke's
    // 90 px count 224), never less, and not more than every block touched.
    if (pipelineStats) {
        ASSERT_TRUE(p["counted_fragments"].is_number()) << name;
        EXPECT_GE(u64(p["counted_fragments"]), u64(p["fragments"])) << name;
        EXPECT_LE(u64(p["counted_fragments"]), 3 * u64(p["fragments"])) << name;
    } else {
        EXPECT_TRUE(p["counted_fragments"].is_null()) << name;
    }
}

// --calibrate's device probes (minimal shaders): positive, finite rates of
// probes that cover exactly the pixels they say, and a device floor no
// higher than the engine's floor for the same frame (the engine's passes do
// more per pixel, triangle and quad than the probes; broken probes, too
// slow or drawing nothing, fail here). No timing thresholds.
TEST(Bench, DeviceProbesFloorIsBelowTheEngineFloor) {
    TempDir dir;
    std::string out;
    int rc = runBench("--sizes 100 --frames 2 --warmup 1 --width 320 --height 180 --validate --quiet --calibrate "
                      "--calibrate-boxes 100 --json " + dir / "r.json",
                      &out);
    ASSERT_EQ(rc, 0) << out;
    json j = json::parse(std::ifstream(dir / "r.json"));
    const bool stats = j["device"]["pipeline_statistics"].get<bool>();
    ASSERT_TRUE(j["calibration"].contains("device_probes")) << j["calibration"].dump();
    const json& d = j["calibration"]["device_probes"];
    EXPECT_EQ(d["statistic"], "best");
    EXPECT_GE(d["repeats"].get<int>(), 1);
    expectProbe(d["fill"], "fill", 1, stats);
    expectProbe(d["triangles"], "triangles", 4, stats);  // 4 x 4 px squares of two triangles, half facing away
    expectProbe(d["quads"], "quads", 3 * 30, stats);     // 3 x 30 px strokes
    EXPECT_EQ(u64(d["fill"]["work"]), u64(d["fill"]["layers"]) * 320u * 180u);
    const json& fill = d["fill"];
    const double fillFragments = double(stats ? u64(fill["counted_fragments"]) : u64(fill["work"]));
    EXPECT_NEAR(d["pixels_per_s"].get<double>(), fillFragments / fill["best_ms"].get<double>() * 1e3,
                d["pixels_per_s"].get<double>() * 1e-9);
    for (const char* k : {"pixels_per_s", "triangles_per_s", "quads_per_s"}) EXPECT_TRUE(positiveFinite(d[k])) << k;
    EXPECT_EQ(d["triangles_per_s"], d["triangles"]["per_s"]);
    EXPECT_EQ(d["quads_per_s"], d["quads"]["per_s"]);
    // Net of their fill: never slower than their gross rate.
    for (const char* k : {"triangles", "quads"})
        EXPECT_GE(d[k]["per_s"].get<double>(), double(u64(d[k]["work"])) / d[k]["best_ms"].get<double>() * 1e3 * (1 - 1e-9))
            << k;

    ASSERT_EQ(j["runs"].size(), 1u);
    expectConsistentRun(j["runs"][0], 2, true, stats);
    for (const auto& f : j["runs"][0]["frames"]) {
        ASSERT_TRUE(positiveFinite(f["device_floor_ms"]));
        EXPECT_LE(f["device_floor_ms"].get<double>(), f["floor_ms"].get<double>()) << f.dump();
        EXPECT_GE(f["device_floor_ratio"].get<double>(), f["floor_ratio"].get<double>()) << f.dump();
    }
}

TEST(Bench, CameraPathWorkloadRuns) {
    TempDir dir;
    writeFile(dir / "fly.json", R"({"vedute_camera_path": 1, "interpolation": "catmull_rom", "keyframes": [
        {"time": 0, "position": [-400, -400, 200], "target": [0, 0, 0], "fov": 40},
        {"time": 1, "position": [0, -300, 60], "target": [0, 0, 10], "fov": 50},
        {"time": 3, "position": [300, 0, 30], "target": [0, 0, 10], "fov": 60}]})");
    std::string out;
    int rc = runBench("--sizes 200 --frames 3 --warmup 0 --width 160 --height 90 --validate --quiet --workload path "
                      "--camera-path " + dir / "fly.json" + " --json " + dir / "r.json",
                      &out);
    ASSERT_EQ(rc, 0) << out;
    json j = json::parse(std::ifstream(dir / "r.json"));
    expectHeader(j);
    EXPECT_EQ(j["config"]["workload"], "path");
    EXPECT_EQ(j["config"]["camera_path"], dir / "fly.json");
    EXPECT_TRUE(j["calibration"].is_null());
    EXPECT_TRUE(j["scaling"].is_null());  // one size: nothing to fit
    ASSERT_EQ(j["runs"].size(), 1u);
    expectConsistentRun(j["runs"][0], 3, false, j["device"]["pipeline_statistics"].get<bool>());
}

TEST(Bench, ModelFileIsBenchmarkedByItsObjects) {
    TempDir dir;
    vedute::city::GeneratorConfig cfg;
    cfg.buildings = 30;
    cfg.seed = 5;
    vedute::models::writeGltf(dir / "tiny.glb", vedute::city::meshCity(vedute::city::generateCity(cfg)), glm::dvec3(0.0));
    const size_t objects = vedute::models::loadModel(dir / "tiny.glb").mesh.buildings.size();
    std::string out;
    int rc = runBench("--model " + dir / "tiny.glb" + " --frames 2 --warmup 1 --width 160 --height 90 --validate --quiet "
                      "--workload street --json " + dir / "r.json" + " --plot " + dir / "r.svg",
                      &out);
    ASSERT_EQ(rc, 0) << out;
    json j = json::parse(std::ifstream(dir / "r.json"));
    expectHeader(j);
    EXPECT_EQ(j["config"]["model"], dir / "tiny.glb");
    EXPECT_EQ(j["config"]["sizes"], json::array());
    ASSERT_EQ(j["runs"].size(), 1u);
    const json& run = j["runs"][0];
    EXPECT_EQ(run["source"], "model");
    EXPECT_EQ(run["model"], "tiny.glb");
    EXPECT_EQ(u64(run["size"]), objects);
    expectConsistentRun(run, 2, false, j["device"]["pipeline_statistics"].get<bool>());
    EXPECT_NE(readFile(dir / "r.svg").find("city size (objects, log scale)"), std::string::npos);
}

// The pipeline warm-up (render/pipeline_warmup.hpp) runs before the frames
// by default, and its time is reported; --no-pipeline-warmup skips it.
TEST(Bench, PipelineWarmUpIsReportedAndCanBeTurnedOff) {
    TempDir dir;
    for (const bool on : {true, false}) {
        std::string out;
        const std::string file = dir / (on ? "on.json" : "off.json");
        int rc = runBench(std::string("--sizes 100 --frames 1 --warmup 0 --width 160 --height 90 --validate --quiet ") +
                              (on ? "" : "--no-pipeline-warmup ") + "--json " + file,
                          &out);
        ASSERT_EQ(rc, 0) << out;
        const json j = json::parse(std::ifstream(file));
        EXPECT_EQ(j["config"]["pipeline_warmup"].get<bool>(), on);
        const double s = j["runs"][0]["pipeline_warmup_s"].get<double>();
        if (on) EXPECT_GT(s, 0.0);
        else EXPECT_EQ(s, 0.0);
    }
}

TEST(Bench, DirectBaselineDrawsEverythingItSubmits) {
    TempDir dir;
    std::string out;
    int rc = runBench("--sizes 300 --frames 1 --warmup 0 --width 160 --height 90 --validate --quiet --no-cull --json " +
                          dir / "r.json",
                      &out);
    ASSERT_EQ(rc, 0) << out;
    json j = json::parse(std::ifstream(dir / "r.json"));
    EXPECT_EQ(j["config"]["cull_mode"], "direct");
    const json& run = j["runs"][0];
    expectConsistentRun(run, 1, false, j["device"]["pipeline_statistics"].get<bool>());
    const json& f = run["frames"][0];
    EXPECT_EQ(u64(f["objects_drawn"]), u64(run["objects"]));  // buildings and trees, not their patches' prisms
    EXPECT_GT(u64(run["objects"]), u64(run["size"]));  // a city of 300 has trees along its arterials
    EXPECT_EQ(u64(f["edges_drawn"]), u64(f["edges_submitted"]));
    EXPECT_EQ(u64(f["edges_full"]), u64(f["edges_drawn"]));
    if (f["triangles_drawn"].is_number()) {
        EXPECT_EQ(u64(f["triangles_drawn"]), u64(f["triangles_submitted"]));
    }
}

void expectOneLineError(const std::string& args, const std::string& message);

TEST(Bench, BaselinesRunSideBySideWithRatiosAndImages) {
    TempDir dir;
    std::string out;
    const std::vector<std::string> names = {"direct",   "cpu-cull", "no-occlusion", "no-hierarchy",
                                            "expanded", "geometry", "screen-edges", "compute-strokes",
                                            "general-faces"};
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ",") + n;
    int rc = runBench("--sizes 300 --frames 2 --warmup 1 --width 160 --height 90 --validate --quiet --compare " + list +
                          " --images " + dir / "img" + " --json " + dir / "r.json",
                      &out);
    ASSERT_EQ(rc, 0) << out;
    json j = json::parse(std::ifstream(dir / "r.json"));
    const json& run = j["runs"][0];
    ASSERT_EQ(run["baselines"].size(), names.size());
    const double own = run["summary"]["wall_ms"]["median"].get<double>();
    for (size_t k = 0; k < names.size(); ++k) {
        const json& b = run["baselines"][k];
        EXPECT_EQ(b["name"], names[k]);
        expectSummary(b["wall_ms"], names[k] + " wall_ms");
        const double median = b["wall_ms"]["median"].get<double>();
        EXPECT_NEAR(b["ratio_to_default"].get<double>(), median / own, 1e-9) << names[k];
        EXPECT_TRUE(b["passes_ms"].contains("tone")) << names[k];
        EXPECT_TRUE(fs::is_regular_file(dir / ("img/300-" + names[k] + ".png"))) << names[k];
    }
    EXPECT_TRUE(fs::is_regular_file(dir / "img/300-engine.png"));
    // What each baseline changes shows in what it drew.
    auto baseline = [&](const std::string& n) -> const json& {
        for (const auto& b : run["baselines"])
            if (b["name"] == n) return b;
        return run;
    };
    EXPECT_TRUE(baseline("screen-edges")["passes_ms"].contains("screen_edges"));
    EXPECT_FALSE(baseline("screen-edges")["passes_ms"].contains("edges"));
    EXPECT_TRUE(baseline("compute-strokes")["passes_ms"].contains("edges_compute"));
    EXPECT_FALSE(baseline("compute-strokes")["passes_ms"].contains("edges"));
    // The face pass's general shader draws the engine's (a style's variant's) image.
    auto bytes = [&](const std::string& file) {
        std::ifstream in(dir / file, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_FALSE(bytes("img/300-engine.png").empty());
    EXPECT_EQ(bytes("img/300-general-faces.png"), bytes("img/300-engine.png"));
    EXPECT_FALSE(baseline("no-occlusion")["passes_ms"].contains("hiz"));
    EXPECT_TRUE(run["summary"]["passes_ms"].contains("hiz"));
    EXPECT_FALSE(baseline("direct")["passes_ms"].contains("cull"));
    EXPECT_GE(baseline("direct")["objects_drawn"]["median"].get<double>(),
              baseline("cpu-cull")["objects_drawn"]["median"].get<double>());
    expectOneLineError("--compare direct,fastest", "vedute-bench: --compare: unknown baseline 'fastest'");
}

// Exit code 1 and one line naming the file (or option) and the cause.
void expectOneLineError(const std::string& args, const std::string& message) {
    std::string out;
    EXPECT_EQ(runBench(args, &out), 1) << out;
    EXPECT_NE(out.find(message), std::string::npos) << "args: " << args << "\noutput: " << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

TEST(Bench, BadInputsAreOneLineErrors) {
    TempDir dir;
    expectOneLineError("--sizes 100,abc", "vedute-bench: --sizes: expected comma-separated building counts");
    expectOneLineError("--strokes compute --msaa 4", "vedute-bench: --strokes compute: needs --msaa 1");
    expectOneLineError("--msaa 4 --compare compute-strokes", "vedute-bench: --strokes compute: needs --msaa 1");
    expectOneLineError("--strokes lines", "vedute-bench: --strokes: must be quads or compute (got lines)");
    expectOneLineError("--workload path --camera-path " + dir / "missing.json",
                       "vedute-bench: " + dir / "missing.json" + ": cannot read camera path");
    writeFile(dir / "bad.json", R"({"vedute_camera_path": 1, "keyframes": [{"time": 0, "position": [0, 0, 9],
                                   "target": [0, 1, 0], "fov": 200}]})");
    expectOneLineError("--workload path --camera-path " + dir / "bad.json",
                       "vedute-bench: " + dir / "bad.json" + ": /keyframes/0/fov: must be between 0 and 180");
    writeFile(dir / "broken.json", "{\"vedute_camera_path\": 1, \"keyframes\": [");
    expectOneLineError("--workload path --camera-path " + dir / "broken.json",
                       "vedute-bench: " + dir / "broken.json" + ": malformed JSON");
    expectOneLineError("--workload path", "vedute-bench: --workload path: needs --camera-path FILE");
    expectOneLineError("--camera-path " + dir / "bad.json", "vedute-bench: --camera-path: needs --workload path");
    expectOneLineError("--workload spiral", "vedute-bench: --workload: must be orbit, street or path (got spiral)");
    expectOneLineError("--model " + dir / "nope.glb", "vedute-bench: " + dir / "nope.glb" + ": cannot read model");
    expectOneLineError("--model " + dir / "nope.glb --sizes 100", "vedute-bench: --model: cannot be combined with --sizes");
    expectOneLineError("--calibrate-boxes 0", "vedute-bench: --calibrate-boxes: must be a whole number");
}

TEST(Bench, AnUnwritableOutputSaysWhyBeforeAnyWork) {
    TempDir dir;
    for (const std::string& path : {std::string("/proc/vedute-report.json"), dir / "no-such-folder/r.csv"}) {
        std::string out;
        const bool json = path.find(".json") != std::string::npos;
        EXPECT_EQ(runBench(std::string(json ? "--json " : "--csv ") + path + " --quiet", &out), 3) << out;
        EXPECT_EQ(out, "vedute-bench: " + path + ": cannot write: No such file or directory\n");
    }
}

}  // namespace
