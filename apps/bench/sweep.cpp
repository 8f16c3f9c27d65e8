#include "sweep.hpp"

#include "workload.hpp"

#include "baselines/baseline.hpp"
#include "common/cli.hpp"
#include "common/scene_source.hpp"

#include "image/image_io.hpp"
#include "render/geometry_lod.hpp"
#include "render/offscreen_target.hpp"
#include "render/pipeline_warmup.hpp"
#include "render/renderer.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace vedute::bench {

namespace {

double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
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

std::string runLabel(const RunRecord& run) {
    return run.source == "model" ? run.model + " (" + std::to_string(run.size) + " objects)"
                                 : std::to_string(run.size) + " buildings";
}

double medianWallMs(const std::vector<FrameRecord>& frames) {
    std::vector<double> wall;
    for (const auto& f : frames) wall.push_back(f.stats.wallMs);
    return summarize(wall).median;
}

void printRunSummary(const RunRecord& run, const std::string& label, bool tty) {
    std::vector<double> gpu;
    for (const auto& f : run.frames) gpu.push_back(f.stats.gpuMs);
    const double median = medianWallMs(run.frames);
    std::fprintf(stderr, "%svedute-bench: %s: median frame %.1f ms (GPU %.1f ms), %.0f MiB GPU memory%20s\n",
                 tty ? "\r" : "", label.c_str(), median, summarize(gpu).median,
                 double(run.gpuMemoryBytes) / 1048576.0, "");
    std::vector<double> engineFloor, deviceFloor;  // ratios, with --calibrate
    for (const auto& f : run.frames)
        if (f.floorMs && f.deviceFloorMs && *f.floorMs > 0 && *f.deviceFloorMs > 0) {
            engineFloor.push_back(f.stats.wallMs / *f.floorMs);
            deviceFloor.push_back(f.stats.wallMs / *f.deviceFloorMs);
        }
    if (!engineFloor.empty())
        std::fprintf(stderr, "vedute-bench:   median floor ratio %.2f (engine floor), %.2f (device floor)\n",
                     summarize(engineFloor).median, summarize(deviceFloor).median);
    for (const auto& b : run.baselines) {
        const double bm = medianWallMs(b.frames);
        std::fprintf(stderr, "vedute-bench:   %-13s median frame %.1f ms (%.2fx the engine's)\n", b.name.c_str(), bm,
                     median > 0 ? bm / median : 0.0);
    }
}

}  // namespace

Sweep::Sweep(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples, std::optional<Calibration> calibration)
    : ctx_(ctx), o_(o), samples_(samples), calibration_(std::move(calibration)), start_(nowSeconds()) {
    framesTotal_ = runCount() * size_t(o.warmup + o.frames) * (1 + o.baselines.size());
}

size_t Sweep::runCount() const { return o_.city.model.empty() ? o_.sizes.size() : 1; }

RunRecord Sweep::run(size_t r) {
    RunRecord run;
    resetHostPeak();
    ctx_.resetPeakAllocated();
    const Scene scene = upload(r, run);
    const std::string label = runLabel(run);
    runFrames(scene, o_.switches, run.frames, label, imagePath(run, "engine"), &run);
    run.peakHostMiB = hostPeakMiB();
    for (const auto& name : o_.baselines) {
        BaselineRecord b;
        b.name = name;
        runFrames(scene, baselineSwitches(o_.switches, name), b.frames, label + ", " + name, imagePath(run, name),
                  nullptr);
        run.baselines.push_back(std::move(b));
    }
    if (!o_.device.quiet) printRunSummary(run, label, o_.tty);
    return run;
}

Sweep::Scene Sweep::upload(size_t r, RunRecord& run) {
    cli::CityOptions city = o_.city;
    if (!o_.sizes.empty()) city.buildings = o_.sizes[r];
    const cli::LoadedScene loaded = cli::loadScene(city, "vedute-bench", o_.device.quiet);
    run.generateS = loaded.generateS;
    run.meshS = loaded.meshS;
    run.size = loaded.objects;
    run.source = loaded.isModel ? "model" : "generated";
    if (loaded.isModel) run.model = std::filesystem::path(o_.city.model).filename().string();
    Scene scene;
    scene.framing = loaded.framing;
    const auto t0 = std::chrono::steady_clock::now();
    scene.buffers = cli::makeSceneBuffers(ctx_, loaded.mesh, everyRunsSwitches(o_),
                                           render::usesCoarseForms(o_.style.geometryLod));
    run.uploadS = cli::secondsSince(t0);
    run.sceneBytes = scene.buffers->bytes();
    run.triangles = loaded.mesh.indices.size() / 3;
    run.edges = loaded.mesh.edges.size();
    for (const auto& b : loaded.mesh.buildings) scene.directObjects += b.generalized ? 0 : 1;
    run.objects = scene.directObjects;
    run.parts = scene.buffers->objects().partCount();
    return scene;  // the mesh is freed: the GPU has it now
}

std::string Sweep::imagePath(const RunRecord& run, const std::string& mode) const {
    if (o_.imageDir.empty()) return {};
    const std::string stem = o_.city.model.empty() ? std::to_string(run.size)
                                                   : std::filesystem::path(o_.city.model).stem().string();
    return (std::filesystem::path(o_.imageDir) / (stem + "-" + mode + ".png")).string();
}

void Sweep::runFrames(const Scene& scene, const cli::RenderSwitches& switches, std::vector<FrameRecord>& frames,
                      const std::string& label, const std::string& image, RunRecord* engineRun) {
    render::OffscreenTarget target(ctx_, o_.image.width, o_.image.height, samples_);
    render::Renderer renderer(ctx_, target.formats());
    cli::configure(renderer, switches);
    if (o_.pipelineWarmUp) {
        bool expanded = false;  // as makeSceneBuffers() built the scene for these switches
        for (const auto& name : cli::baselinesOf(switches)) expanded = expanded || baselines::find(name).expandedEdges;
        const render::WarmUpResult w = render::warmUpPipelines(renderer, target, o_.style, expanded);
        if (engineRun) engineRun->pipelineWarmUpS = w.seconds;
    }
    uint64_t gpuPeak = 0;
    for (int k = 0; k < o_.warmup + o_.frames; ++k) {
        const bool timed = k >= o_.warmup;
        const render::Camera cam = workloadCamera(o_.workload, scene.framing, o_.image.aspect(),
                                                  timed ? k - o_.warmup : 0, o_.frames, o_.path ? &*o_.path : nullptr);
        const render::FrameStats s = renderer.renderOffscreen(target, *scene.buffers, cam, o_.style);
        gpuPeak = std::max(gpuPeak, ctx_.peakAllocatedBytes());
        showProgress(label, k, timed);
        if (!timed) continue;
        frames.push_back(frameRecord(s, scene));
        ctx_.resetPeakAllocated();  // the statistics read-back is not the frame's memory
    }
    if (engineRun) {
        engineRun->gpuMemoryBytes = ctx_.allocatedBytes();
        engineRun->gpuMemoryPeakBytes = std::max(gpuPeak, ctx_.peakAllocatedBytes());
    }
    if (!image.empty()) image::writeImage(image, target.read());
}

void Sweep::showProgress(const std::string& label, int k, bool timed) {
    ++framesDone_;
    if (o_.device.quiet || !o_.tty) return;
    const double elapsed = nowSeconds() - start_;
    const double eta = elapsed / double(framesDone_) * double(framesTotal_ - framesDone_);
    std::fprintf(stderr, "\rvedute-bench: %s, frame %d/%d%s, ETA %.0f s   ", label.c_str(), k + 1, o_.warmup + o_.frames,
                 timed ? "" : " (warm-up)", eta);
}

FrameRecord Sweep::frameRecord(const render::FrameStats& s, const Scene& scene) const {
    FrameRecord f;
    f.stats = s;
    const render::SceneBuffers& b = *scene.buffers;
    const bool strokes = s.edgesSubmitted > 0;  // the renderer drew the edge pass
    const bool culled = s.gpuDriven || s.cpuCulled;
    f.trianglesSubmitted = culled ? b.indexCount() / 3 : s.trianglesSubmitted;
    f.edgesSubmitted = !strokes ? 0 : culled ? b.edges().count() : s.edgesSubmitted;
    f.objectsDrawn = culled ? s.cull.faceDraws : scene.directObjects;
    f.faceDraws = s.gpuDriven ? s.cull.mergedFaceDraws : s.cpuCulled ? s.cull.faceDraws : 1;
    f.edgeDraws = !strokes ? 0 : s.gpuDriven ? s.cull.mergedEdgeDraws : s.cpuCulled ? s.cull.edgeDraws : 1;
    f.edgesDrawn = !strokes ? 0 : culled ? s.cull.edgesDrawn : s.edgesSubmitted;
    if (!strokes || !culled) {
        f.edgesFull = f.edgesDrawn;  // no LOD: every drawn edge is full
        f.edgesMiddle = 0;
    } else {
        // Counted by the cull pass (or the host culling) as it chose the tiers.
        f.edgesFull = s.cull.edgesFull;
        f.edgesMiddle = s.cull.edgesDrawn - s.cull.edgesFull;
    }
    f.quadsDrawn = f.edgesDrawn * (o_.style.edges.hiddenEnabled ? 2 : 1);
    if (!s.pipeline.empty()) {
        uint64_t tone = 0;  // "tone", and "tone_late" with occlusion culling
        for (const auto& p : s.pipeline)
            if (p.name.rfind("tone", 0) == 0) tone += p.counts.inputAssemblyPrimitives;
        f.trianglesDrawn = tone;
        f.shadedPixels = vk::total(s.pipeline).fragmentInvocations;
    } else {
        f.shadedPixels = uint64_t(o_.image.width) * o_.image.height;
    }
    if (calibration_) {
        const uint64_t triangles = f.trianglesDrawn.value_or(f.trianglesSubmitted);
        f.floorMs = floorMs(*calibration_, triangles, f.quadsDrawn, f.shadedPixels);
        f.deviceFloorMs = deviceFloorMs(*calibration_, triangles, f.quadsDrawn, f.shadedPixels);
    }
    return f;
}

}  // namespace vedute::bench
