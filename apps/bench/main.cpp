// vedute-bench: headless throughput on synthetic cities of several sizes, or
// on one model file. For each: generate (or load), mesh, upload, then warm-up
// and timed frames of a camera workload; per-frame and summary statistics as
// JSON and CSV, a chart of frame time against size (SVG), and with
// --calibrate each frame's floor on this device. The report's fields are
// documented in report.cpp and README.md.
#include "calibrate.hpp"
#include "plot_svg.hpp"
#include "report.hpp"
#include "workload.hpp"

#include "common/cli.hpp"
#include "common/render_options.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "core/error.hpp"
#include "render/camera_path_file.hpp"
#include "models/model.hpp"
#include "image/image_io.hpp"
#include "render/style_file.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/stroke_atlas.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <unistd.h>

#ifndef VEDUTE_GIT_REVISION
#define VEDUTE_GIT_REVISION "unknown"
#endif

using namespace vedute;
using nlohmann::json;

namespace {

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

// Host memory high-water mark for one run: Linux resets it on "5" written to
// clear_refs; elsewhere (or when refused) it stays the process's peak so far.
void resetHostPeak() {
    std::ofstream f("/proc/self/clear_refs");
    if (f) f << "5";
}
double hostPeakMiB() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;  // kB
    return cli::peakRssMiB();
}

// Fails now, not after an hour of sweeping, when an output cannot be written.
void checkWritable(const std::string& path) {
    if (path.empty()) return;
    const std::string probe = path + ".tmp";
    std::ofstream f(probe);
    if (!f) throw Error(path + ": cannot write", kExitOutput);
    f.close();
    std::remove(probe.c_str());
}

struct Options {
    bench::Workload workload = bench::Workload::Orbit;
    std::optional<render::CameraPath> path;
    uint32_t width = 1280, height = 720;
    int warmup = 2, frames = 10;
    bool quiet = false, deterministic = true, occlusion = true, hierarchical = true, tty = false;
    render::CullMode cull = render::CullMode::GpuDriven;
    render::EdgeSource edgeSource = render::EdgeSource::Pulled;
    render::EdgeMethod edgeMethod = render::EdgeMethod::Strokes;
    render::Style style;
    std::optional<bench::Calibration> calibration;
};

// --compare: baselines run on the same scene and cameras as the engine's way.
const std::vector<std::string> kBaselines = {"direct",   "cpu-cull", "no-occlusion", "no-hierarchy",
                                             "expanded", "geometry", "screen-edges"};

Options baselineOptions(Options o, const std::string& name) {
    if (name == "direct") o.cull = render::CullMode::Direct;
    else if (name == "cpu-cull") o.cull = render::CullMode::CpuPerObject;
    else if (name == "no-occlusion") o.occlusion = false;
    else if (name == "no-hierarchy") o.hierarchical = false;
    else if (name == "expanded") o.edgeSource = render::EdgeSource::Expanded;
    else if (name == "geometry") o.edgeSource = render::EdgeSource::Geometry;
    else if (name == "screen-edges") o.edgeMethod = render::EdgeMethod::ScreenSpace;
    return o;
}

std::vector<std::string> parseBaselines(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (std::find(kBaselines.begin(), kBaselines.end(), item) == kBaselines.end()) {
            std::string known;
            for (const auto& k : kBaselines) known += (known.empty() ? "" : ", ") + k;
            throw Error("--compare: unknown baseline '" + item + "' (known: " + known + ")");
        }
        if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
    }
    return out;
}

// What one run draws: the scene on the GPU and what the frames need of it.
struct Scene {
    std::unique_ptr<render::SceneBuffers> buffers;
    render::Framing framing;
    uint64_t directObjects = 0;         // objects drawn without culling (generalized prisms are not)
};

bench::FrameRecord frameRecord(const render::FrameStats& s, const Scene& scene,
                               const Options& o) {
    bench::FrameRecord f;
    f.stats = s;
    const render::SceneBuffers& b = *scene.buffers;
    const bool strokes = s.edgesSubmitted > 0;  // the renderer drew the edge pass
    const bool culled = s.gpuDriven || s.cpuCulled;
    f.trianglesSubmitted = culled ? b.indexCount() / 3 : s.trianglesSubmitted;
    f.edgesSubmitted = !strokes ? 0 : culled ? b.edges().count() : s.edgesSubmitted;
    f.objectsDrawn = culled ? s.cull.faceDraws : scene.directObjects;
    f.edgesDrawn = !strokes ? 0 : culled ? s.cull.edgesDrawn : s.edgesSubmitted;
    if (!strokes || !culled) {
        f.edgesFull = f.edgesDrawn;  // no LOD: every drawn edge is full
        f.edgesMiddle = 0;
    } else {
        // Counted by the cull pass (or the host culling) as it chose the tiers.
        f.edgesFull = s.cull.edgesFull;
        f.edgesMiddle = s.cull.edgesDrawn - s.cull.edgesFull;
    }
    f.quadsDrawn = f.edgesDrawn * (o.style.edges.hiddenEnabled ? 2 : 1);
    if (!s.pipeline.empty()) {
        uint64_t tone = 0;  // "tone", and "tone_late" with occlusion culling
        for (const auto& p : s.pipeline)
            if (p.name.rfind("tone", 0) == 0) tone += p.counts.inputAssemblyPrimitives;
        f.trianglesDrawn = tone;
        f.shadedPixels = vk::total(s.pipeline).fragmentInvocations;
    } else {
        f.shadedPixels = uint64_t(o.width) * o.height;
    }
    if (o.calibration)
        f.floorMs = bench::floorMs(*o.calibration, f.trianglesDrawn.value_or(f.trianglesSubmitted), f.quadsDrawn,
                                   f.shadedPixels);
    return f;
}

// The timed frames of one run; fills frames, GPU memory and host peak.
// image: where to write the last timed frame as a picture ("" for none).
void runFrames(vk::Context& ctx, const Scene& scene, VkSampleCountFlagBits samples, const Options& o,
               std::vector<bench::FrameRecord>& frames, bench::RunRecord& run, const std::string& label,
               double sweepStart, size_t* framesDone, size_t framesTotal, const std::string& image) {
    render::OffscreenTarget target(ctx, o.width, o.height, samples);
    render::Renderer renderer(ctx, target.formats());
    renderer.setCullMode(o.cull);
    renderer.setDeterministicCulling(o.deterministic);
    renderer.setOcclusionCulling(o.occlusion);
    renderer.setHierarchicalCulling(o.hierarchical);
    renderer.setEdgeSource(o.edgeSource);
    renderer.setEdgeMethod(o.edgeMethod);
    const float aspect = float(o.width) / float(o.height);
    uint64_t gpuPeak = 0;
    for (int k = 0; k < o.warmup + o.frames; ++k) {
        const bool timed = k >= o.warmup;
        render::Camera cam = bench::workloadCamera(o.workload, scene.framing, aspect, timed ? k - o.warmup : 0, o.frames,
                                                   o.path ? &*o.path : nullptr);
        render::FrameStats s = renderer.renderOffscreen(target, *scene.buffers, cam, o.style);
        gpuPeak = std::max(gpuPeak, ctx.peakAllocatedBytes());
        ++*framesDone;
        if (!o.quiet && o.tty) {
            double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() - sweepStart;
            double eta = elapsed / double(*framesDone) * double(framesTotal - *framesDone);
            std::fprintf(stderr, "\rvedute-bench: %s, frame %d/%d%s, ETA %.0f s   ", label.c_str(), k + 1,
                         o.warmup + o.frames, timed ? "" : " (warm-up)", eta);
        }
        if (!timed) continue;
        frames.push_back(frameRecord(s, scene, o));
        ctx.resetPeakAllocated();  // the statistics read-back is not the frame's memory
    }
    if (&frames == &run.frames) {  // the engine's own run, not a baseline
        run.gpuMemoryBytes = ctx.allocatedBytes();
        run.gpuMemoryPeakBytes = std::max(gpuPeak, ctx.peakAllocatedBytes());
    }
    if (!image.empty()) image::writeImage(image, target.read());
}

cli::Parser makeParser() {
    cli::Parser p("vedute-bench", "[options]",
                  "Measures real-time throughput on synthetic cities of several sizes, or on one model (headless).\n"
                  "Writes per-frame and summary statistics as JSON (--json) and CSV (--csv), a chart of frame time\n"
                  "against size (--plot); a progress line goes to stderr.");
    p.section("Scenes");
    p.option("sizes", "N,N,...", "1000,10000,100000,1000000", "city sizes in buildings");
    p.option("seed", "S", "1", "city seed");
    p.option("model", "FILE", "", "one model instead of the sweep: .gltf/.glb, CityJSON (.json, .jsonl) or .osm");
    cli::addModelLoadOptions(p);
    p.section("Frames");
    p.option("workload", "orbit|street|path", "orbit", "bird's-eye orbit, street-level fly-through, or --camera-path");
    p.option("camera-path", "FILE", "", "camera path JSON for --workload path (format: README)");
    p.option("width", "PX", "1280", "frame width");
    p.option("height", "PX", "720", "frame height");
    p.option("msaa", "N", "1", "multisample anti-aliasing samples: 1, 2, 4 or 8");
    p.option("style", "NAME|FILE", render::kDefaultStyle, "style (edges and tone shading)");
    p.option("warmup", "N", "2", "untimed warm-up frames per size");
    p.option("frames", "N", "10", "timed frames per size");
    p.flag("no-cull", "baseline: no culling or edge LOD (everything drawn directly)");
    p.flag("cpu-cull", "baseline: cull on the host each frame, one draw per visible object");
    p.flag("fast-cull", "atomic instead of ordered command compaction");
    p.flag("no-occlusion", "no Hi-Z occlusion culling (frustum and LOD only)");
    p.flag("no-hierarchy", "no hierarchical culling (every object tested, not patches first)");
    cli::addEdgeBaselineOptions(p);
    p.option("compare", "LIST", "",
             "baselines run after each size on the same scene and cameras, reported side by side with their\n"
             "                            frame-time ratio: direct, cpu-cull, no-occlusion, no-hierarchy, expanded,\n"
             "                            geometry, screen-edges (comma-separated)");
    p.option("images", "DIR", "", "write the last timed frame of each size and baseline as DIR/<size>-<mode>.png");
    p.flag("calibrate", "first measure this device's triangle, stroke-quad and fill rates; report each frame's floor");
    p.option("calibrate-boxes", "N", "10000", "boxes in the calibration scene (fewer: quicker, noisier)");
    p.section("Output");
    p.option("json", "FILE", "", "write the report as JSON (default without --json/--csv: to stdout)");
    p.option("csv", "FILE", "", "write one row per timed frame as CSV");
    p.option("plot", "FILE", "", "write an SVG of median frame time against size, stacked by pass");
    p.section("Device");
    p.option("device", "INDEX|NAME", "", "Vulkan device (default: $VEDUTE_DEVICE, else the best)");
    p.flag("validate", "enable the Khronos validation layer; validation errors fail the run");
    p.flag("quiet", "no progress line");
    return p;
}

int benchMain(int argc, char** argv) {
    cli::Parser p = makeParser();
    if (!p.parse(argc, argv)) return 0;

    // Everything cheap is checked before any expensive work.
    Options o;
    const std::string modelPath = p.str("model");
    if (!modelPath.empty() && p.given("sizes")) throw Error("--model: cannot be combined with --sizes");
    if (!modelPath.empty() && !std::filesystem::is_regular_file(modelPath))
        throw Error(modelPath + ": cannot read model: no such file");
    const std::vector<uint64_t> sizes = modelPath.empty() ? parseSizes(p.str("sizes")) : std::vector<uint64_t>{};
    const uint64_t seed = uint64_t(p.integer("seed", 0, INT64_MAX));
    const models::LoadOptions loadOpts = cli::modelLoadOptions(p);
    o.workload = bench::parseWorkload(p.str("workload"));
    const std::string pathFile = p.str("camera-path");
    if (o.workload == bench::Workload::Path && pathFile.empty()) throw Error("--workload path: needs --camera-path FILE");
    if (o.workload != bench::Workload::Path && !pathFile.empty()) throw Error("--camera-path: needs --workload path");
    if (!pathFile.empty()) o.path = render::loadCameraPath(pathFile);
    o.width = uint32_t(p.integer("width", 1, 16384));
    o.height = uint32_t(p.integer("height", 1, 16384));
    const int64_t msaa = p.integer("msaa", 1, 8);
    if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8) throw Error("--msaa: must be 1, 2, 4 or 8 (got " + std::to_string(msaa) + ")");
    o.warmup = int(p.integer("warmup", 0, 1000));
    o.frames = int(p.integer("frames", 1, 100000));
    const uint32_t calibrateBoxes = uint32_t(p.integer("calibrate-boxes", 1, 4000000));
    o.quiet = p.isSet("quiet");
    o.tty = ::isatty(2) != 0;
    if (p.isSet("no-cull") && p.isSet("cpu-cull")) throw Error("--no-cull: cannot be combined with --cpu-cull");
    o.cull = p.isSet("no-cull")    ? render::CullMode::Direct
             : p.isSet("cpu-cull") ? render::CullMode::CpuPerObject
                                   : render::CullMode::GpuDriven;
    o.deterministic = !p.isSet("fast-cull");
    o.occlusion = !p.isSet("no-occlusion");
    o.edgeMethod = cli::edgeMethod(p);
    o.hierarchical = !p.isSet("no-hierarchy");
    o.edgeSource = cli::edgeSource(p);
    const std::vector<std::string> baselines = parseBaselines(p.str("compare"));
    const bool needExpanded = o.edgeSource == render::EdgeSource::Expanded ||
                              std::find(baselines.begin(), baselines.end(), "expanded") != baselines.end();
    const std::string imageDir = p.str("images");
    if (!imageDir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(imageDir, ec);
        checkWritable((std::filesystem::path(imageDir) / "probe").string());
    }
    o.style = render::loadStyle(p.str("style"));
    if (o.style.edges.enabled) (void)render::strokeSetFor(o.style.edges);
    const std::string jsonPath = p.str("json"), csvPath = p.str("csv"), plotPath = p.str("plot");
    for (const auto& out : {jsonPath, csvPath, plotPath}) checkWritable(out);

    vk::ContextOptions co;
    co.validate = p.isSet("validate");
    co.device = p.str("device");
    co.quiet = o.quiet;
    vk::Context ctx(co);
    const VkSampleCountFlagBits samples = render::supportedSamples(ctx, uint32_t(msaa));
    const bool wantsGeometry = o.edgeSource == render::EdgeSource::Geometry ||
                               std::find(baselines.begin(), baselines.end(), "geometry") != baselines.end();
    if (wantsGeometry && !ctx.features().geometryShader)  // before hours of sweeping, not after
        throw Error("--edge-source geometry / --compare geometry: " + ctx.deviceName() +
                    " has no geometry shaders (the geometryShader feature)");

    json report;
    const char* lp = std::getenv("LP_NUM_THREADS");
    std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    const uint32_t api = ctx.properties().apiVersion;
    report["schema"] = "vedute-bench-report/1";
    report["device"] = {{"name", ctx.deviceName()},
                        {"type", vk::deviceTypeName(ctx.properties().deviceType)},
                        {"driver", ctx.driverInfo()},
                        {"api_version", std::to_string(VK_API_VERSION_MAJOR(api)) + "." + std::to_string(VK_API_VERSION_MINOR(api)) +
                                            "." + std::to_string(VK_API_VERSION_PATCH(api))},
                        {"lp_num_threads", lp ? lp : ""},
                        {"pipeline_statistics", ctx.features().pipelineStatistics}};
    report["git_revision"] = VEDUTE_GIT_REVISION;
    report["date"] = date;
    report["config"] = {{"workload", bench::workloadName(o.workload)}, {"camera_path", pathFile}, {"model", modelPath},
                        {"sizes", sizes}, {"width", o.width}, {"height", o.height}, {"msaa", msaa},
                        {"samples", int(samples)}, {"style", o.style.name}, {"warmup", o.warmup}, {"frames", o.frames},
                        {"seed", seed},
                        {"cull_mode", o.cull == render::CullMode::GpuDriven ? "gpu"
                                      : o.cull == render::CullMode::Direct  ? "direct"
                                                                            : "cpu"},
                        {"gpu_driven", o.cull == render::CullMode::GpuDriven}, {"deterministic_cull", o.deterministic},
                        {"occlusion_culling", o.occlusion}, {"hierarchical_culling", o.hierarchical},
                        {"edge_method", p.str("edge-method")}, {"edge_source", p.str("edge-source")}, {"compare", baselines}};

    report["calibration"] = nullptr;
    if (p.isSet("calibrate")) {
        bench::CalibrationOptions cal;
        cal.width = o.width;
        cal.height = o.height;
        cal.samples = samples;
        cal.style = o.style;
        cal.boxes = calibrateBoxes;
        cal.progress = [&](int done, int total) {
            if (!o.quiet && o.tty) std::fprintf(stderr, "\rvedute-bench: calibrating, frame %d/%d   ", done, total);
        };
        o.calibration = bench::calibrate(ctx, cal);
        report["calibration"] = bench::calibrationJson(*o.calibration);
        if (!o.quiet)
            std::fprintf(stderr, "\rvedute-bench: calibrated: %.2f M triangles/s, %.2f M stroke quads/s, %.2f G pixels/s%10s\n",
                         o.calibration->trianglesPerS * 1e-6, o.calibration->quadsPerS * 1e-6,
                         o.calibration->pixelsPerS * 1e-9, "");
    }

    std::vector<bench::RunRecord> runs;
    const size_t runCount = modelPath.empty() ? sizes.size() : 1;
    const size_t framesTotal = runCount * size_t(o.warmup + o.frames) * (1 + baselines.size());
    size_t framesDone = 0;
    const double sweepStart = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    for (size_t r = 0; r < runCount; ++r) {
        bench::RunRecord run;
        Scene scene;
        resetHostPeak();
        ctx.resetPeakAllocated();
        auto t0 = std::chrono::steady_clock::now();
        city::CityMesh mesh;
        std::string label;
        if (modelPath.empty()) {
            city::GeneratorConfig cfg;
            cfg.buildings = sizes[r];
            cfg.seed = seed;
            cli::ProgressLine progress("vedute-bench: generating " + std::to_string(sizes[r]) + " buildings", !o.quiet);
            city::City c = city::generateCity(cfg, progress);
            run.generateS = secondsSince(t0);
            t0 = std::chrono::steady_clock::now();
            mesh = city::meshCity(c);
            run.meshS = secondsSince(t0);
            run.size = c.buildings.size();
            run.source = "generated";
            scene.framing = render::framingOf(c);
            label = std::to_string(run.size) + " buildings";
        } else {
            models::LoadedModel model = models::loadModel(modelPath, loadOpts);
            run.generateS = secondsSince(t0);
            if (!o.quiet)
                for (const auto& w : model.warnings) std::fprintf(stderr, "vedute-bench: %s: warning: %s\n", modelPath.c_str(), w.c_str());
            mesh = std::move(model.mesh);
            run.size = mesh.buildings.size();
            run.source = "model";
            run.model = std::filesystem::path(modelPath).filename().string();
            scene.framing = render::framingOfBox(mesh.boundsMin, mesh.boundsMax);
            label = run.model + " (" + std::to_string(run.size) + " objects)";
        }
        t0 = std::chrono::steady_clock::now();
        scene.buffers = std::make_unique<render::SceneBuffers>(ctx, mesh, needExpanded);
        run.uploadS = secondsSince(t0);
        run.sceneBytes = scene.buffers->bytes();
        run.triangles = mesh.indices.size() / 3;
        run.edges = mesh.edges.size();
        for (const auto& b : mesh.buildings) {
            scene.directObjects += b.generalized ? 0 : 1;
        }
        mesh = city::CityMesh{};  // the GPU has it now

        const std::string stem = modelPath.empty() ? std::to_string(run.size)
                                                   : std::filesystem::path(modelPath).stem().string();
        auto imageFor = [&](const std::string& mode) {
            return imageDir.empty() ? std::string() : (std::filesystem::path(imageDir) / (stem + "-" + mode + ".png")).string();
        };
        runFrames(ctx, scene, samples, o, run.frames, run, label, sweepStart, &framesDone, framesTotal, imageFor("engine"));
        run.peakHostMiB = hostPeakMiB();
        for (const auto& name : baselines) {
            bench::BaselineRecord b;
            b.name = name;
            runFrames(ctx, scene, samples, baselineOptions(o, name), b.frames, run, label + ", " + name, sweepStart,
                      &framesDone, framesTotal, imageFor(name));
            run.baselines.push_back(std::move(b));
        }
        if (!o.quiet) {
            std::vector<double> wall, gpu;
            for (const auto& f : run.frames) {
                wall.push_back(f.stats.wallMs);
                gpu.push_back(f.stats.gpuMs);
            }
            const double median = bench::summarize(wall).median;
            std::fprintf(stderr, "%svedute-bench: %s: median frame %.1f ms (GPU %.1f ms), %.0f MiB GPU memory%20s\n",
                         o.tty ? "\r" : "", label.c_str(), median, bench::summarize(gpu).median,
                         double(run.gpuMemoryBytes) / 1048576.0, "");
            for (const auto& b : run.baselines) {
                std::vector<double> bw;
                for (const auto& f : b.frames) bw.push_back(f.stats.wallMs);
                const double bm = bench::summarize(bw).median;
                std::fprintf(stderr, "vedute-bench:   %-13s median frame %.1f ms (%.2fx the engine's)\n", b.name.c_str(),
                             bm, median > 0 ? bm / median : 0.0);
            }
        }
        runs.push_back(std::move(run));
    }
    if (ctx.validationErrors() > 0)
        throw Error("validation: " + std::to_string(ctx.validationErrors()) + " Vulkan validation error(s) (see above)");

    report["runs"] = json::array();
    for (const auto& run : runs) report["runs"].push_back(bench::runJson(run));
    report["scaling"] = bench::scalingJson(runs);
    if (!jsonPath.empty()) bench::writeText(jsonPath, report.dump(2) + "\n");
    if (!csvPath.empty()) bench::writeCsv(csvPath, runs);
    if (!plotPath.empty()) {
        const std::string title = "vedute-bench: " + ctx.deviceName() + ", " + bench::workloadName(o.workload) + ", " +
                                  std::to_string(o.width) + "x" + std::to_string(o.height) + ", " + o.style.name;
        bench::writeText(plotPath, bench::plotSvg(bench::plotPoints(runs), title, modelPath.empty() ? "buildings" : "objects"));
    }
    if (jsonPath.empty() && csvPath.empty()) std::printf("%s\n", report.dump(2).c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-bench", [&] { return benchMain(argc, argv); });
}
