#include "options.hpp"

#include "baselines/baseline.hpp"
#include "city/generator.hpp"
#include "core/error.hpp"
#include "render/camera_path_file.hpp"
#include "render/stroke_atlas.hpp"
#include "render/style_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace vedute::bench {

namespace {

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

std::vector<std::string> parseBaselines(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
        try {
            (void)baselines::find(item);  // --compare: the engine's baselines, by name
        } catch (const Error& e) {
            throw Error(std::string("--compare: ") + e.what());
        }
        if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
    }
    return out;
}

// Fails now, not after an hour of sweeping, when an output cannot be written.
void checkWritable(const std::string& path) {
    if (path.empty()) return;
    const std::string probe = path + ".tmp";
    std::ofstream f(probe);
    if (!f) throw Error(path + ": cannot write: " + std::strerror(errno), kExitOutput);
    f.close();
    std::remove(probe.c_str());
}

void declareSweepOptions(cli::Parser& p) {
    p.option("workload", "orbit|street|path", "orbit", "bird's-eye orbit, street-level fly-through, or --camera-path");
    p.option("camera-path", "FILE", "", "camera path JSON for --workload path (format: README)");
    p.option("warmup", "N", "2", "untimed warm-up frames per size");
    p.flag("no-pipeline-warmup", "no throwaway frames of a tiny city before each size's frames (they make\n"
                                 "                            lavapipe compile every shader up front; without: the first frames do)");
    p.option("frames", "N", "10", "timed frames per size");
    std::string compare = "comma-separated baselines run after each size on the same scene and cameras,\n"
                          "                            reported side by side with their frame-time ratio:";
    for (const baselines::Baseline& b : baselines::all())
        compare += "\n                              " + std::string(b.name) + ": " + b.summary;
    p.option("compare", "LIST", "", compare);
    p.option("images", "DIR", "", "write the last timed frame of each size and baseline as DIR/<size>-<mode>.png");
    p.flag("calibrate", "first measure this device's triangle, stroke-quad and fill rates; report each frame's floor");
    p.option("calibrate-boxes", "N", "10000", "boxes in the calibration scene (fewer: quicker, noisier)");
}

}  // namespace

cli::Parser makeParser() {
    cli::Parser p("vedute-bench", "[options]",
                  "Measures real-time throughput on synthetic cities of several sizes, or on one model (headless).\n"
                  "Writes per-frame and summary statistics as JSON (--json) and CSV (--csv), a chart of frame time\n"
                  "against size (--plot); a progress line goes to stderr.");
    p.section("Scenes");
    p.option("sizes", "N,N,...", "1000,10000,100000,1000000", "city sizes in buildings (a run each)");
    cli::addCityOptions(p);
    p.section("Frames");
    cli::addImageOptions(p, Options{}.image);
    cli::addStyleOption(p);
    declareSweepOptions(p);
    p.section("Soak");
    p.option("soak", "N", "",
             "instead of the sweep: N pipelined frames of one scene (the first --sizes value, or --model)\n"
             "                            orbiting and climbing, the style changing every 50 frames through every\n"
             "                            preset (--style first); host RSS and device memory sampled every 100\n"
             "                            frames into --json/--csv; exits 8 when either grew after the warm-up\n"
             "                            (the most of 20 %, 200 frames and one style cycle; host: 1 MiB allowed)");
    p.option("soak-styles", "LIST", "", "comma-separated style names or files the soak cycles instead");
    p.flag("cluster-cones", "instead of the sweep: the normal cones of the scene's culled records (a model's\n"
                            "                            cut parts, the first --sizes city's objects) and the share of triangles\n"
                            "                            a back-facing cone test would cull from street level and from above;\n"
                            "                            prints JSON, needs no device");
    p.section("Streaming (instead of the sweep: the --model tileset along the workload)");
    cli::addStreamOptions(p);
    p.section("Culling and edges (the engine's run; --compare adds baselines)");
    cli::addRenderSwitches(p);
    p.section("Output");
    p.option("json", "FILE", "", "write the report as JSON (default without --json/--csv: to stdout)");
    p.option("csv", "FILE", "", "write one row per timed frame as CSV");
    p.option("plot", "FILE", "", "write an SVG of median frame time against size, stacked by pass");
    p.section("Device");
    cli::addDeviceOptions(p);
    return p;
}

namespace {

void readScenes(const cli::Parser& p, Options& o) {
    const std::string model = p.str("model");
    if (!model.empty() && p.given("sizes")) throw Error("--model: cannot be combined with --sizes");
    if (!model.empty() && !std::filesystem::is_regular_file(model))
        throw Error(model + ": cannot read model: no such file");
    if (model.empty()) o.sizes = parseSizes(p.str("sizes"));
    o.city = cli::readCityOptions(p);
}

void readWorkload(const cli::Parser& p, Options& o) {
    o.workload = parseWorkload(p.str("workload"));
    o.pathFile = p.str("camera-path");
    if (o.workload == Workload::Path && o.pathFile.empty()) throw Error("--workload path: needs --camera-path FILE");
    if (o.workload != Workload::Path && !o.pathFile.empty()) throw Error("--camera-path: needs --workload path");
    if (!o.pathFile.empty()) o.path = render::loadCameraPath(o.pathFile);
}

void readImageDir(const cli::Parser& p, Options& o) {
    o.imageDir = p.str("images");
    if (o.imageDir.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(o.imageDir, ec);
    checkWritable((std::filesystem::path(o.imageDir) / "probe").string());
}

void readOutputs(const cli::Parser& p, Options& o) {
    o.jsonPath = p.str("json");
    o.csvPath = p.str("csv");
    o.plotPath = p.str("plot");
    for (const auto& out : {o.jsonPath, o.csvPath, o.plotPath}) checkWritable(out);
}

std::vector<render::Style> loadStyles(const std::string& list) {
    std::vector<render::Style> out;
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (item.empty()) throw Error("--soak-styles: an empty name in '" + list + "'");
        out.push_back(render::loadStyle(item));
        if (out.back().edges.enabled) (void)render::strokeSetFor(out.back().edges);  // stroke files readable
    }
    return out;
}

// --soak draws its own cameras and styles, untimed, with the engine's switches only.
void readSoak(const cli::Parser& p, Options& o) {
    if (!p.given("soak")) {
        if (p.given("soak-styles")) throw Error("--soak-styles: needs --soak N");
        return;
    }
    o.soakFrames = uint64_t(p.integer("soak", 1, 100000000));
    if (p.given("soak-styles")) o.soakStyles = loadStyles(p.str("soak-styles"));
    for (const char* other : {"workload", "camera-path", "warmup", "frames", "compare", "images", "calibrate", "plot"})
        if (p.given(other)) throw Error(std::string("--") + other + ": cannot be combined with --soak");
}

// --stream: one tileset, the engine's switches, no sweep of sizes.
void readStream(const cli::Parser& p, Options& o) {
    o.stream = cli::readStreamOptions(p, o.city.model);
    if (!o.stream.enabled) return;
    for (const char* other : {"compare", "calibrate", "soak", "images", "plot", "csv"})
        if (p.given(other)) throw Error(std::string("--") + other + ": cannot be combined with --stream");
    if (o.switches.cull != cli::CullMode::GpuDriven) throw Error("--stream: needs GPU culling (drop --no-cull/--cpu-cull)");
}

}  // namespace

Options readOptions(const cli::Parser& p) {
    Options o;
    o.device = cli::readDeviceOptions(p);
    readScenes(p, o);
    readSoak(p, o);
    readWorkload(p, o);
    o.image = cli::readImageOptions(p);
    o.warmup = int(p.integer("warmup", 0, 1000));
    o.pipelineWarmUp = !p.isSet("no-pipeline-warmup");
    o.frames = int(p.integer("frames", 1, 100000));
    o.calibrate = p.isSet("calibrate");
    o.clusterCones = p.isSet("cluster-cones");
    o.calibrateBoxes = uint32_t(p.integer("calibrate-boxes", 1, 4000000));
    o.tty = ::isatty(2) != 0;
    o.switches = cli::readRenderSwitches(p);
    readStream(p, o);
    o.baselines = parseBaselines(p.str("compare"));
    for (const cli::RenderSwitches& s : everyRunsSwitches(o)) cli::checkStrokePath(s.strokePath, o.image.msaa);
    readImageDir(p, o);
    o.style = cli::readStyle(p);
    readOutputs(p, o);
    return o;
}

cli::RenderSwitches baselineSwitches(cli::RenderSwitches s, const std::string& name) {
    if (name == "direct") s.cull = cli::CullMode::Direct;
    else if (name == "cpu-cull") s.cull = cli::CullMode::CpuPerObject;
    else if (name == "no-occlusion") s.occlusion = false;
    else if (name == "no-hierarchy") s.hierarchical = false;
    else if (name == "expanded") s.edgeSource = cli::EdgeSource::Expanded;
    else if (name == "geometry") s.edgeSource = cli::EdgeSource::Geometry;
    else if (name == "screen-edges") s.edgeMethod = cli::EdgeMethod::ScreenSpace;
    else if (name == "compute-strokes") s.strokePath = render::StrokePath::Compute;
    else if (name == "quad-strokes") s.strokePath = render::StrokePath::Quads;
    else if (name == "general-faces") s.generalFaceShader = true;
    else if (name == "unmerged") s.mergeDraws = false;
    else throw Error("--compare: no switches for baseline '" + name + "'");  // a new baseline: say how here
    return s;
}

std::vector<cli::RenderSwitches> everyRunsSwitches(const Options& o) {
    std::vector<cli::RenderSwitches> all = {o.switches};
    for (const auto& name : o.baselines) all.push_back(baselineSwitches(o.switches, name));
    return all;
}

}  // namespace vedute::bench
