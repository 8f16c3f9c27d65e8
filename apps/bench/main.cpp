// vedute-bench: headless throughput on synthetic cities of several sizes, or
// on one model file. For each: generate (or load), mesh, upload, then warm-up
// and timed frames of a camera workload; per-frame and summary statistics as
// JSON and CSV, a chart of frame time against size (SVG), and with
// --calibrate each frame's floor on this device; or, with --soak N, one
// scene for N frames with its memory checked for growth (soak.hpp). The
// report's fields are documented in report.cpp, soak.cpp and README.md.
#include "calibrate.hpp"
#include "options.hpp"
#include "plot_svg.hpp"
#include "report.hpp"
#include "soak.hpp"
#include "stream_bench.hpp"
#include "sweep.hpp"
#include "workload.hpp"
#include "git_revision.hpp"  // generated at build time (cmake/GitRevision.cmake)

#include "common/app_options.hpp"
#include "common/cli.hpp"
#include "common/render_switches.hpp"
#include "common/scene_source.hpp"

#include "core/error.hpp"
#include "render/cluster_cones.hpp"
#include "render/object_clusters.hpp"
#include "render/offscreen_target.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>


using namespace vedute;
using nlohmann::json;

namespace {

using bench::Options;

json deviceJson(const vk::Context& ctx) {
    const char* lp = std::getenv("LP_NUM_THREADS");
    const uint32_t api = ctx.properties().apiVersion;
    return {{"name", ctx.deviceName()},
            {"type", vk::deviceTypeName(ctx.properties().deviceType)},
            {"driver", ctx.driverInfo()},
            {"api_version", std::to_string(VK_API_VERSION_MAJOR(api)) + "." + std::to_string(VK_API_VERSION_MINOR(api)) +
                                "." + std::to_string(VK_API_VERSION_PATCH(api))},
            {"lp_num_threads", lp ? lp : ""},
            {"pipeline_statistics", ctx.features().pipelineStatistics}};
}

json configJson(const Options& o, VkSampleCountFlagBits samples) {
    const cli::RenderSwitches& s = o.switches;
    return {{"workload", bench::workloadName(o.workload)}, {"camera_path", o.pathFile}, {"model", o.city.model},
            {"sizes", o.sizes}, {"width", o.image.width}, {"height", o.image.height}, {"msaa", o.image.msaa},
            {"samples", int(samples)}, {"style", o.style.name}, {"warmup", o.warmup}, {"frames", o.frames},
            {"seed", o.city.seed}, {"cull_mode", cli::cullModeName(s.cull)},
            {"gpu_driven", s.cull == cli::CullMode::GpuDriven}, {"deterministic_cull", s.deterministic},
            {"occlusion_culling", s.occlusion}, {"hierarchical_culling", s.hierarchical},
            {"edge_method", cli::edgeMethodName(s.edgeMethod)}, {"edge_source", cli::edgeSourceName(s.edgeSource)},
            {"compare", o.baselines}, {"soak", o.soakFrames}, {"pipeline_warmup", o.pipelineWarmUp},
            {"strokes", cli::strokePathName(s.strokePath)}};
}

// The report's head: what ran where, before any run.
json reportHead(const vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples) {
    std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    json report;
    report["schema"] = "vedute-bench-report/1";
    report["device"] = deviceJson(ctx);
    report["git_revision"] = VEDUTE_GIT_REVISION;
    report["date"] = date;
    report["config"] = configJson(o, samples);
    report["calibration"] = nullptr;
    report["soak"] = nullptr;
    return report;
}

// Before hours of sweeping, not after: a device without geometry shaders
// cannot draw the geometry edge source.
void checkDeviceCanDraw(const vk::Context& ctx, const Options& o) {
    const auto all = bench::everyRunsSwitches(o);
    const bool wantsGeometry = std::any_of(all.begin(), all.end(), [](const cli::RenderSwitches& s) {
        return s.edgeSource == cli::EdgeSource::Geometry;
    });
    if (wantsGeometry && !ctx.features().geometryShader)
        throw Error("--edge-source geometry / --compare geometry: " + ctx.deviceName() +
                    " has no geometry shaders (the geometryShader feature)");
}

bench::Calibration calibrate(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples) {
    const bool show = !o.device.quiet && o.tty;
    bench::CalibrationOptions cal;
    cal.width = o.image.width;
    cal.height = o.image.height;
    cal.samples = samples;
    cal.style = o.style;
    cal.boxes = o.calibrateBoxes;
    cal.progress = [show](int done, int total) {
        if (show) std::fprintf(stderr, "\rvedute-bench: calibrating, frame %d/%d   ", done, total);
    };
    bench::Calibration c = bench::calibrate(ctx, cal);
    if (!o.device.quiet) {
        std::fprintf(stderr, "\rvedute-bench: calibrated: %.2f M triangles/s, %.2f M stroke quads/s, %.2f G pixels/s%10s\n",
                     c.trianglesPerS * 1e-6, c.quadsPerS * 1e-6, c.pixelsPerS * 1e-9, "");
        const bench::DeviceProbes& d = c.device;
        std::fprintf(stderr, "vedute-bench: device probes (best of %d): %.2f M triangles/s, %.2f M stroke quads/s, "
                     "%.2f G pixels/s\n", d.repeats, d.triangles.perS * 1e-6, d.quads.perS * 1e-6, d.fill.perS * 1e-9);
    }
    return c;
}

void writeOutputs(const json& report, const std::vector<bench::RunRecord>& runs, const Options& o,
                  const vk::Context& ctx) {
    if (!o.jsonPath.empty()) bench::writeText(o.jsonPath, report.dump(2) + "\n");
    if (!o.csvPath.empty()) bench::writeCsv(o.csvPath, runs);
    if (!o.plotPath.empty()) {
        const std::string title = "vedute-bench: " + ctx.deviceName() + ", " + bench::workloadName(o.workload) + ", " +
                                  std::to_string(o.image.width) + "x" + std::to_string(o.image.height) + ", " +
                                  o.style.name;
        bench::writeText(o.plotPath, bench::plotSvg(bench::plotPoints(runs), title,
                                                    o.city.model.empty() ? "buildings" : "objects"));
    }
    if (o.jsonPath.empty() && o.csvPath.empty()) std::printf("%s\n", report.dump(2).c_str());
}

void checkValidation(const vk::Context& ctx) {
    if (ctx.validationErrors() > 0)
        throw Error("validation: " + std::to_string(ctx.validationErrors()) + " Vulkan validation error(s) (see above)");
}

// --soak: the report's soak object (runs empty), written before the verdict.
int soakMain(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples, json report) {
    const bench::SoakReport soak = bench::runSoak(ctx, o, samples);
    checkValidation(ctx);
    report["soak"] = bench::soakJson(soak);
    report["runs"] = json::array();
    report["scaling"] = nullptr;
    if (!o.jsonPath.empty()) bench::writeText(o.jsonPath, report.dump(2) + "\n");
    if (!o.csvPath.empty()) bench::writeSoakCsv(o.csvPath, soak);
    if (o.jsonPath.empty() && o.csvPath.empty()) std::printf("%s\n", report.dump(2).c_str());
    if (soak.growth) throw Error("soak: " + bench::describe(*soak.growth), bench::kExitSoakGrowth);
    if (!o.device.quiet) {
        const bench::MemorySample& last = soak.samples.back();
        std::fprintf(stderr,
                     "vedute-bench: soak: %llu frames in %.1f s (%.1f frames/s), %s: host %.1f MiB (RssAnon), "
                     "device %.1f MiB at the end\n",
                     (unsigned long long)soak.frames, soak.seconds, double(soak.frames) / soak.seconds,
                     soak.frames > soak.limits.warmupFrames ? "no growth after the warm-up" : "all warm-up, unchecked",
                     double(last.hostAnonBytes) / 1048576.0, double(last.deviceBytes) / 1048576.0);
    }
    return 0;
}

// --stream: the report's stream object (runs empty).
int streamMain(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples, json report) {
    report["stream"] = bench::runStreamBench(ctx, o, samples);
    checkValidation(ctx);
    report["runs"] = json::array();
    report["scaling"] = nullptr;
    if (!o.jsonPath.empty()) bench::writeText(o.jsonPath, report.dump(2) + "\n");
    else std::printf("%s\n", report.dump(2).c_str());
    const json& s = report["stream"];
    if (!o.device.quiet)
        std::fprintf(stderr,
                     "vedute-bench: streamed %d frames: median %.1f ms, max %.1f ms; first complete frame after %.2f s; "
                     "%.1f tiles placed/s; %d frames waited; GPU peak %.1f of %.1f MiB\n",
                     s["frames"].get<int>(), s["median_wall_ms"].get<double>(), s["max_wall_ms"].get<double>(),
                     s["first_complete_ms"].get<double>() * 1e-3, s["tiles_placed_per_s"].get<double>(),
                     s["frames_waited"].get<int>(), s["gpu_bytes_peak"].get<double>() / 1048576.0,
                     s["gpu_budget_bytes"].get<double>() / 1048576.0);
    return 0;
}

// --cluster-cones: what a back-facing cluster test could save on this
// scene (the cull pass has none: BENCHMARKS.md says why).
int coneSurveyMain(const Options& o) {
    cli::CityOptions city = o.city;
    if (!o.sizes.empty()) city.buildings = o.sizes.front();
    const cli::LoadedScene scene = cli::loadScene(city, "vedute-bench", o.device.quiet);
    const render::ObjectCut cut = render::cutObjects(scene.mesh);
    const render::ConeSurvey s = render::surveyCones(scene.mesh, render::recordCones(scene.mesh, cut));
    const json out = {{"scene", o.city.model.empty() ? std::to_string(city.buildings) + " buildings" : o.city.model},
                      {"records", s.records}, {"parts", cut.parts.size()},
                      {"median_half_angle_deg", s.medianHalfAngleDeg},
                      {"triangles_in_cones_under_90deg", s.narrowTriangleShare},
                      {"culled_from_street", s.streetCulledShare}, {"culled_from_above", s.aboveCulledShare}};
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
}

int benchMain(int argc, char** argv) {
    cli::Parser p = bench::makeParser();
    if (!p.parse(argc, argv)) return 0;
    if (cli::readDeviceOptions(p).listDevices) return cli::listDevices();
    const Options o = bench::readOptions(p);
    if (o.clusterCones) return coneSurveyMain(o);
    if (o.soakFrames > 0) bench::useOneMallocArena();

    vk::Context ctx(cli::contextOptions(o.device));
    const VkSampleCountFlagBits samples = render::supportedSamples(ctx, o.image.msaa);
    checkDeviceCanDraw(ctx, o);
    json report = reportHead(ctx, o, samples);
    if (o.soakFrames > 0) return soakMain(ctx, o, samples, std::move(report));
    if (o.stream.enabled) return streamMain(ctx, o, samples, std::move(report));
    std::optional<bench::Calibration> calibration;
    if (o.calibrate) {
        calibration = calibrate(ctx, o, samples);
        report["calibration"] = bench::calibrationJson(*calibration);
    }

    bench::Sweep sweep(ctx, o, samples, calibration);
    std::vector<bench::RunRecord> runs;
    for (size_t r = 0; r < sweep.runCount(); ++r) runs.push_back(sweep.run(r));
    checkValidation(ctx);

    report["runs"] = json::array();
    for (const auto& run : runs) report["runs"].push_back(bench::runJson(run));
    report["scaling"] = bench::scalingJson(runs);
    writeOutputs(report, runs, o, ctx);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-bench", [&] { return benchMain(argc, argv); });
}
