// vedute-bench: headless throughput on synthetic cities of several sizes.
// For each size: generate, mesh, upload, then warm-up and timed frames of a
// camera workload; per-frame and summary statistics as JSON and CSV.
#include "common/cli.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "core/error.hpp"
#include "io/style_loader.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/stroke_atlas.hpp"
#include "vk/context.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <fstream>
#include <sstream>
#include <sys/resource.h>

#ifndef VEDUTE_GIT_REVISION
#define VEDUTE_GIT_REVISION "unknown"
#endif

using namespace vedute;
using nlohmann::json;

namespace {

using cli::peakRssMiB;
using cli::secondsSince;

std::vector<uint64_t> parseSizes(const std::string& s) {
    std::vector<uint64_t> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        unsigned long long v = std::strtoull(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || v == 0 || v > city::kMaxBuildings)
            throw Error("--sizes: expected comma-separated building counts between 1 and " +
                        std::to_string(city::kMaxBuildings) + " (got '" + item + "')");
        out.push_back(v);
    }
    if (out.empty()) throw Error("--sizes: no sizes given");
    return out;
}

// Camera of frame k of n for a workload.
render::Camera workloadCamera(const std::string& workload, const render::Framing& f, float aspect, int k, int n) {
    render::Camera base = render::presetCamera(workload == "street" ? render::CameraPreset::Street
                                                                    : render::CameraPreset::Birdseye,
                                               f, aspect);
    float t = n > 1 ? float(k) / float(n) : 0.0f;
    if (workload == "orbit") {
        // Bird's-eye orbit: the preset's eye turned about the city's vertical axis.
        glm::vec3 d = base.eye - base.target;
        float a = glm::radians(360.0f * t);
        base.eye = base.target + glm::vec3(d.x * std::cos(a) - d.y * std::sin(a), d.x * std::sin(a) + d.y * std::cos(a), d.z);
    } else {
        // Street-level fly-through: along the street, 150 m over the run.
        glm::vec3 dir = glm::normalize(base.target - base.eye) * glm::vec3(1, 1, 0);
        base.eye += glm::normalize(dir) * (150.0f * t);
        base.target += glm::normalize(dir) * (150.0f * t);
    }
    render::fitClipPlanes(base, f);
    return base;
}

struct Summary {
    double median = 0, p95 = 0, p99 = 0, min = 0, max = 0;
};
Summary summarize(std::vector<double> v) {
    Summary s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))]; };
    s.median = at(0.5);
    s.p95 = at(0.95);
    s.p99 = at(0.99);
    s.min = v.front();
    s.max = v.back();
    return s;
}
json toJson(const Summary& s) { return {{"median", s.median}, {"p95", s.p95}, {"p99", s.p99}, {"min", s.min}, {"max", s.max}}; }

int bench(int argc, char** argv) {
    cli::Parser p("vedute-bench", "[options]",
                  "Measures real-time throughput on synthetic cities of several sizes (headless). Writes per-frame\n"
                  "and summary statistics as JSON (--json) and CSV (--csv); a progress line goes to stderr.");
    p.option("sizes", "N,N,...", "1000,10000,100000,1000000", "city sizes in buildings");
    p.option("seed", "S", "1", "city seed");
    p.option("workload", "orbit|street", "orbit", "bird's-eye orbit, or a street-level fly-through");
    p.option("width", "PX", "1280", "frame width");
    p.option("height", "PX", "720", "frame height");
    p.option("msaa", "N", "1", "multisample anti-aliasing samples: 1, 2, 4 or 8");
    p.option("style", "NAME|FILE", io::kDefaultStyle, "style (edges and tone shading)");
    p.option("warmup", "N", "2", "untimed warm-up frames per size");
    p.option("frames", "N", "10", "timed frames per size");
    p.option("json", "FILE", "", "write the report as JSON");
    p.option("csv", "FILE", "", "write one row per frame as CSV");
    p.flag("no-cull", "baseline: no GPU culling or edge LOD (everything drawn directly)");
    p.flag("fast-cull", "atomic instead of ordered command compaction");
    p.option("device", "INDEX|NAME", "", "Vulkan device (default: $VEDUTE_DEVICE, else the best)");
    p.flag("validate", "enable the Khronos validation layer");
    p.flag("quiet", "no progress line");
    if (!p.parse(argc, argv)) return 0;

    const std::vector<uint64_t> sizes = parseSizes(p.str("sizes"));
    const uint64_t seed = uint64_t(p.integer("seed", 0, INT64_MAX));
    const std::string workload = p.str("workload");
    if (workload != "orbit" && workload != "street") throw Error("--workload: must be orbit or street (got " + workload + ")");
    const uint32_t width = uint32_t(p.integer("width", 1, 16384)), height = uint32_t(p.integer("height", 1, 16384));
    const int64_t msaa = p.integer("msaa", 1, 8);
    if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8) throw Error("--msaa: must be 1, 2, 4 or 8 (got " + std::to_string(msaa) + ")");
    const int warmup = int(p.integer("warmup", 0, 1000)), frames = int(p.integer("frames", 1, 100000));
    const bool quiet = p.isSet("quiet");
    render::Style style = io::loadStyle(p.str("style"));
    if (style.edges.enabled) (void)render::strokeSetFor(style.edges);
    const std::string jsonPath = p.str("json"), csvPath = p.str("csv");

    vk::ContextOptions co;
    co.validate = p.isSet("validate");
    co.device = p.str("device");
    co.quiet = quiet;
    vk::Context ctx(co);

    json report;
    const char* lp = std::getenv("LP_NUM_THREADS");
    std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    report["device"] = {{"name", ctx.deviceName()}, {"type", vk::deviceTypeName(ctx.properties().deviceType)},
                        {"driver", ctx.driverInfo()}, {"lp_num_threads", lp ? lp : ""}};
    report["git_revision"] = VEDUTE_GIT_REVISION;
    report["date"] = date;
    report["config"] = {{"workload", workload}, {"width", width}, {"height", height}, {"msaa", msaa},
                        {"style", style.name}, {"warmup", warmup}, {"frames", frames}, {"seed", seed},
                        {"gpu_driven", !p.isSet("no-cull")}, {"deterministic_cull", !p.isSet("fast-cull")}};
    report["runs"] = json::array();
    std::ofstream csv;
    if (!csvPath.empty()) {
        csv.open(csvPath);
        if (!csv) throw Error(csvPath + ": cannot write", kExitOutput);
        csv << "buildings,frame,wall_ms,gpu_ms,cpu_record_ms,cull_ms,tone_ms,edges_ms,readback_ms,objects_drawn,"
               "edges_drawn,edge_draws_full,edge_draws_middle,triangles_submitted,edges_submitted\n";
    }

    const auto benchStart = std::chrono::steady_clock::now();
    size_t framesDone = 0;
    const size_t framesTotal = sizes.size() * size_t(warmup + frames);
    for (uint64_t n : sizes) {
        json run;
        run["buildings"] = n;
        auto t0 = std::chrono::steady_clock::now();
        city::GeneratorConfig cfg;
        cfg.buildings = n;
        cfg.seed = seed;
        city::City c = city::generateCity(cfg);
        run["generate_s"] = secondsSince(t0);
        t0 = std::chrono::steady_clock::now();
        city::CityMesh mesh = city::meshCity(c);
        run["mesh_s"] = secondsSince(t0);
        t0 = std::chrono::steady_clock::now();
        auto scene = std::make_unique<render::SceneBuffers>(ctx, mesh);
        run["upload_s"] = secondsSince(t0);
        run["gpu_scene_bytes"] = scene->bytes();
        run["triangles"] = scene->directIndexCount() / 3;
        run["edges"] = scene->directEdgeCount();
        render::Framing framing = render::framingOf(c);
        mesh = city::CityMesh{};  // the GPU has it now

        render::OffscreenTarget target(ctx, width, height, render::supportedSamples(ctx, uint32_t(msaa)));
        render::Renderer renderer(ctx, target.formats());
        renderer.setCulling(!p.isSet("no-cull"));
        renderer.setDeterministicCulling(!p.isSet("fast-cull"));
        const float aspect = float(width) / float(height);
        std::vector<double> wall, gpu, cpu;
        std::map<std::string, std::vector<double>> passes;
        json frameList = json::array();
        for (int k = 0; k < warmup + frames; ++k) {
            const bool timed = k >= warmup;
            render::Camera cam = workloadCamera(workload, framing, aspect, timed ? k - warmup : 0, frames);
            render::FrameStats s = renderer.renderOffscreen(target, *scene, cam, style);
            ++framesDone;
            if (!quiet) {
                double elapsed = secondsSince(benchStart);
                double eta = elapsed / double(framesDone) * double(framesTotal - framesDone);
                std::fprintf(stderr, "\rvedute-bench: %llu buildings, frame %d/%d%s, ETA %.0f s   ",
                             (unsigned long long)n, k + 1, warmup + frames, timed ? "" : " (warm-up)", eta);
            }
            if (!timed) continue;
            wall.push_back(s.wallMs);
            gpu.push_back(s.gpuMs);
            cpu.push_back(s.cpuRecordMs);
            json pj = json::object();
            for (const auto& pt : s.passes) {
                pj[pt.name] = pt.ms;
                passes[pt.name].push_back(pt.ms);
            }
            uint64_t edgesDrawn = s.gpuDriven ? s.cull.edgesDrawn : s.edgesSubmitted;
            uint64_t objectsDrawn = s.gpuDriven ? s.cull.faceDraws : c.buildings.size();
            frameList.push_back({{"wall_ms", s.wallMs}, {"gpu_ms", s.gpuMs}, {"cpu_record_ms", s.cpuRecordMs},
                                 {"passes_ms", pj}, {"triangles_submitted", s.trianglesSubmitted},
                                 {"edges_submitted", s.edgesSubmitted}, {"objects_drawn", objectsDrawn},
                                 {"edges_drawn", edgesDrawn}, {"edge_draws_full", s.cull.fullTier},
                                 {"edge_draws_middle", s.cull.middleTier}, {"prisms_drawn", s.cull.prismsDrawn}});
            if (csv) {
                auto pass = [&](const char* name) { return pj.contains(name) ? pj[name].get<double>() : 0.0; };
                csv << n << ',' << (k - warmup) << ',' << s.wallMs << ',' << s.gpuMs << ',' << s.cpuRecordMs << ','
                    << pass("cull") << ',' << pass("tone") << ',' << pass("edges") << ',' << pass("readback") << ','
                    << objectsDrawn << ',' << edgesDrawn << ',' << s.cull.fullTier << ',' << s.cull.middleTier << ','
                    << s.trianglesSubmitted << ',' << s.edgesSubmitted << '\n';
            }
        }
        run["frames"] = frameList;
        json summary = {{"wall_ms", toJson(summarize(wall))}, {"gpu_ms", toJson(summarize(gpu))},
                        {"cpu_record_ms", toJson(summarize(cpu))}};
        for (auto& [name, v] : passes) summary["passes_ms"][name] = toJson(summarize(v));
        run["summary"] = summary;
        run["peak_rss_mib"] = peakRssMiB();
        report["runs"].push_back(run);
        if (!quiet)
            std::fprintf(stderr, "\rvedute-bench: %llu buildings: median frame %.1f ms (GPU %.1f ms, CPU record %.3f ms)%20s\n",
                         (unsigned long long)n, summarize(wall).median, summarize(gpu).median, summarize(cpu).median, "");
    }
    if (ctx.validationErrors() > 0)
        throw Error("validation: " + std::to_string(ctx.validationErrors()) + " Vulkan validation error(s) (see above)");
    if (!jsonPath.empty()) {
        std::ofstream f(jsonPath);
        f << report.dump(2) << "\n";
        if (!f) throw Error(jsonPath + ": cannot write", kExitOutput);
    }
    if (jsonPath.empty() && csvPath.empty()) std::printf("%s\n", report["runs"].dump(2).c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-bench", [&] { return bench(argc, argv); });
}
