// vedute-capture: renders a city offscreen and writes the frame to an image
// file (PNG, JPEG, TIFF or EXR, by extension).
#include "common/cli.hpp"
#include "common/render_options.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "core/error.hpp"
#include "models/gltf_export.hpp"
#include "image/image_io.hpp"
#include "models/model.hpp"
#include "render/style_file.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/stroke_atlas.hpp"
#include "render/scene_buffers.hpp"
#include "vk/context.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>

using namespace vedute;

namespace {

using cli::secondsSince;

cli::Parser makeParser() {
    cli::Parser p("vedute-capture", "[options]",
                  "Renders a synthetic city (or, later, a loaded model) offscreen in an expressive style and\n"
                  "writes the frame as PNG, JPEG, TIFF (16-bit) or EXR (half float), chosen by --out's extension.");
    p.section("City");
    p.option("buildings", "N", "5000", "number of buildings of the synthetic city (1..16000000)");
    p.option("seed", "S", "1", "seed of the synthetic city (same seed, same city)");
    p.option("model", "FILE", "", "render a real model instead: .gltf/.glb, CityJSON (.json, .jsonl) or OpenStreetMap (.osm)");
    cli::addModelLoadOptions(p);
    p.option("export", "FILE", "", "also write the city or model as glTF 2.0 (.glb or .gltf), one node per building");
    p.section("Camera");
    p.option("camera", "PRESET", "birdseye", std::string("camera preset: ") + render::kCameraPresetNames);
    p.option("eye", "X,Y,Z", "", "explicit eye position in metres (overrides the preset)");
    p.option("target", "X,Y,Z", "", "explicit look-at point (with --eye; default: the city centre)");
    p.option("fov", "DEG", "", "vertical field of view, 1..170 (default: the preset's)");
    p.flag("ortho", "orthographic projection (with --eye; the top preset is always orthographic)");
    p.option("ortho-height", "M", "", "world metres visible vertically in orthographic views (default: fit)");
    p.section("Image");
    p.option("out", "FILE", "vedute.png", "output image: .png, .jpg, .tif or .exr");
    p.option("width", "PX", "1920", "image width in pixels (1..16384)");
    p.option("height", "PX", "1080", "image height in pixels (1..16384)");
    p.option("msaa", "N", "4", "multisample anti-aliasing samples: 1, 2, 4 or 8");
    p.option("style", "NAME|FILE", render::kDefaultStyle, "built-in style name or a style JSON file (see styles/)");
    p.option("frames", "N", "1", "render N timed frames and report the median; with N > 1 one extra warm-up\n"
             "                            frame (shader compilation, first-touch costs) is rendered first (1..1000)");
    p.option("stats", "FILE", "", "write frame statistics as JSON to FILE");
    p.flag("no-cull", "draw every object directly (no GPU culling, no edge LOD); a baseline");
    p.flag("fast-cull", "compact draw commands with atomics: faster, but draw order (and so blended\n"
           "                            strokes) may differ run to run; default: ordered, bit-identical frames");
    p.flag("cpu-cull", "baseline: cull on the host, one draw call per visible object");
    p.flag("no-occlusion", "no two-phase Hi-Z occlusion culling (also: style edges.lod.occlusion_culling)");
    p.flag("no-hierarchy", "test every object, not patches (clusters) first");
    cli::addEdgeBaselineOptions(p);
    p.section("Device");
    p.option("device", "INDEX|NAME", "", "Vulkan device by index or name substring (default: $VEDUTE_DEVICE, else the best)");
    p.flag("validate", "enable the Khronos validation layer; validation errors fail the run");
    p.flag("list-devices", "list Vulkan devices and exit");
    p.flag("quiet", "print nothing but errors");
    return p;
}

int listDevices() {
    auto devs = vk::Context::listDevices();
    if (devs.empty()) throw Error("no Vulkan device: install mesa-vulkan-drivers for CPU rendering", kExitNoDevice);
    for (const auto& d : devs)
        std::printf("%u: %s (%s, Vulkan %u.%u)%s%s\n", d.index, d.name.c_str(), vk::deviceTypeName(d.type),
                    VK_API_VERSION_MAJOR(d.apiVersion), VK_API_VERSION_MINOR(d.apiVersion),
                    d.usable ? "" : " — not usable: ", d.whyNot.c_str());
    return 0;
}

int capture(int argc, char** argv) {
    cli::Parser args = makeParser();
    if (!args.parse(argc, argv)) return 0;
    if (args.isSet("list-devices")) return listDevices();
    const bool quiet = args.isSet("quiet");

    // Validate everything cheap before any expensive work.
    city::GeneratorConfig cityCfg;
    cityCfg.buildings = uint64_t(args.integer("buildings", 1, int64_t(city::kMaxBuildings)));
    cityCfg.seed = uint64_t(args.integer("seed", 0, INT64_MAX));
    const uint32_t width = uint32_t(args.integer("width", 1, 16384));
    const uint32_t height = uint32_t(args.integer("height", 1, 16384));
    const int64_t msaa = args.integer("msaa", 1, 8);
    if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8)
        throw Error("--msaa: must be 1, 2, 4 or 8 (got " + std::to_string(msaa) + ")");
    const int frames = int(args.integer("frames", 1, 1000));
    auto preset = render::parseCameraPreset(args.str("camera"));
    if (!preset) throw Error("--camera: unknown preset '" + args.str("camera") + "' (use " + render::kCameraPresetNames + ")");
    if (args.given("target") && !args.given("eye")) throw Error("--target: needs --eye as well");
    if (args.isSet("ortho") && !args.given("eye")) throw Error("--ortho: needs --eye (or use --camera top)");
    std::optional<glm::vec3> eye, lookAt;
    if (args.given("eye")) eye = args.vec3("eye");
    if (args.given("target")) lookAt = args.vec3("target");
    std::optional<float> fov, orthoHeight;
    if (args.given("fov")) fov = float(args.real("fov", 1.0, 170.0));
    if (args.given("ortho-height")) orthoHeight = float(args.real("ortho-height", 1e-3, 1e7));
    if (eye && lookAt && glm::length(*lookAt - *eye) < 1e-3f) throw Error("--eye/--target: must be different points");
    const std::string out = args.str("out");
    image::checkImageOutput(out);
    const std::string modelPath = args.str("model");
    const models::LoadOptions loadOpts = cli::modelLoadOptions(args);
    const std::string exportPath = args.str("export");
    if (!exportPath.empty()) {
        auto endsWith = [&](const char* e) {
            std::string x(e);
            return exportPath.size() > x.size() && exportPath.compare(exportPath.size() - x.size(), x.size(), x) == 0;
        };
        if (!endsWith(".glb") && !endsWith(".gltf")) throw Error(exportPath + ": --export writes .glb or .gltf", kExitOutput);
    }
    const std::string statsPath = args.str("stats");
    const render::EdgeSource edgeSource = cli::edgeSource(args);
    const render::EdgeMethod edgeMethod = cli::edgeMethod(args);
    if (args.isSet("no-cull") && args.isSet("cpu-cull")) throw Error("--no-cull: cannot be combined with --cpu-cull");
    render::Style style = render::loadStyle(args.str("style"));
    if (style.edges.enabled) (void)render::strokeSetFor(style.edges);  // stroke files readable, with alpha

    auto t0 = std::chrono::steady_clock::now();
    cli::ProgressLine progress("generating " + std::to_string(cityCfg.buildings) + " buildings", !quiet);
    // The scene: a synthetic city, or a model loaded from a file.
    city::City c;
    city::CityMesh mesh;
    models::LoadedModel model;
    double genS = 0.0, meshS = 0.0;
    if (modelPath.empty()) {
        c = city::generateCity(cityCfg, progress);
        genS = secondsSince(t0);
        t0 = std::chrono::steady_clock::now();
        mesh = city::meshCity(c);
        meshS = secondsSince(t0);
    } else {
        model = models::loadModel(modelPath, loadOpts);
        mesh = std::move(model.mesh);
        genS = secondsSince(t0);
        if (!quiet)
            for (const auto& w : model.warnings) std::fprintf(stderr, "vedute-capture: %s: warning: %s\n", modelPath.c_str(), w.c_str());
    }
    const size_t objectCount = modelPath.empty() ? c.buildings.size() : model.objectNames.size();
    if (!exportPath.empty()) models::writeGltf(exportPath, mesh, model.origin, model.objectNames);

    vk::ContextOptions co;
    co.validate = args.isSet("validate");
    co.device = args.str("device");
    co.quiet = quiet;
    vk::Context ctx(co);

    t0 = std::chrono::steady_clock::now();
    render::SceneBuffers scene(ctx, mesh, edgeSource == render::EdgeSource::Expanded);
    double uploadS = secondsSince(t0);

    const float aspect = float(width) / float(height);
    render::Framing framing =
        modelPath.empty() ? render::framingOf(c) : render::framingOfBox(mesh.boundsMin, mesh.boundsMax);
    render::Camera cam = render::presetCamera(*preset, framing, aspect);
    if (eye) {
        cam = render::Camera{};
        cam.eye = *eye;
        cam.target = lookAt ? *lookAt : (framing.min + framing.max) * 0.5f * glm::vec3(1, 1, 0);
        if (glm::length(cam.target - cam.eye) < 1e-3f) throw Error("--eye: must differ from the city centre (give --target)");
        cam.orthographic = args.isSet("ortho");
        cam.orthoHeight = glm::length(framing.max - framing.min) * 0.6f;
        cam.fovYDeg = 35.0f;
        render::fitClipPlanes(cam, framing);
    }
    if (fov) cam.fovYDeg = *fov;
    if (orthoHeight) cam.orthoHeight = *orthoHeight;

    VkSampleCountFlagBits samples = render::supportedSamples(ctx, uint32_t(msaa));
    render::OffscreenTarget target(ctx, width, height, samples);
    render::Renderer renderer(ctx, target.formats());
    renderer.setEdgeSource(edgeSource);
    renderer.setEdgeMethod(edgeMethod);
    renderer.setCulling(!args.isSet("no-cull"));
    if (args.isSet("cpu-cull")) renderer.setCullMode(render::CullMode::CpuPerObject);
    renderer.setOcclusionCulling(!args.isSet("no-occlusion"));
    renderer.setHierarchicalCulling(!args.isSet("no-hierarchy"));
    renderer.setDeterministicCulling(!args.isSet("fast-cull"));
    std::vector<render::FrameStats> stats;
    if (frames > 1) renderer.renderOffscreen(target, scene, cam, style);  // warm-up, not counted
    for (int i = 0; i < frames; ++i) stats.push_back(renderer.renderOffscreen(target, scene, cam, style));
    std::vector<render::FrameStats> sorted = stats;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.wallMs < b.wallMs; });
    const render::FrameStats& median = sorted[sorted.size() / 2];

    image::writeImage(out, target.read());
    if (ctx.validationErrors() > 0)
        throw Error("validation: " + std::to_string(ctx.validationErrors()) + " Vulkan validation error(s) (see above)");

    if (!statsPath.empty()) {
        nlohmann::json j;
        j["image"] = {{"path", out}, {"width", width}, {"height", height}, {"samples", int(samples)}};
        j["device"] = {{"name", ctx.deviceName()}, {"type", vk::deviceTypeName(ctx.properties().deviceType)},
                       {"driver", ctx.driverInfo()}};
        j["city"] = {{"buildings", objectCount}, {"patches", c.patches.size()}, {"seed", cityCfg.seed},
                     {"model", modelPath},
                     {"triangles", mesh.indices.size() / 3}, {"edges", mesh.edges.size()}};
        j["edge_source"] = args.str("edge-source");
        j["times_s"] = {{"generate", genS}, {"mesh", meshS}, {"upload", uploadS}};
        j["style"] = style.name;
        j["camera"] = render::cameraPresetName(*preset);
        nlohmann::json fr = nlohmann::json::array();
        for (const auto& s : stats) {
            nlohmann::json passes = nlohmann::json::object();
            for (const auto& p : s.passes) passes[p.name] = p.ms;
            fr.push_back({{"gpu_ms", s.gpuMs}, {"wall_ms", s.wallMs}, {"cpu_record_ms", s.cpuRecordMs},
                          {"passes_ms", passes}, {"triangles_submitted", s.trianglesSubmitted},
                          {"edges_submitted", s.edgesSubmitted}, {"gpu_driven", s.gpuDriven},
                          {"objects_drawn", s.cull.faceDraws}, {"objects_frustum_culled", s.cull.frustumCulled},
                          {"objects_occluded", s.cull.occluded}, {"clusters_visible", s.cull.clustersVisible},
                          {"clusters_occluded", s.cull.clustersOccluded},
                          {"edge_draws_full", s.cull.fullTier}, {"edge_draws_middle", s.cull.middleTier},
                          {"edges_drawn", s.gpuDriven ? uint64_t(s.cull.edgesDrawn) : s.edgesSubmitted}});
        }
        j["frames"] = fr;
        nlohmann::json medianPasses = nlohmann::json::object();
        for (const auto& p : median.passes) medianPasses[p.name] = p.ms;
        j["median"] = {{"gpu_ms", median.gpuMs}, {"wall_ms", median.wallMs}, {"passes_ms", medianPasses}};
        std::ofstream f(statsPath);
        f << j.dump(2) << "\n";
        if (!f) throw Error(statsPath + ": cannot write statistics", kExitOutput);
    }
    if (!quiet) {
        std::printf("wrote %s (%ux%u, %zu %s, style %s, %s camera)\n", out.c_str(), width, height, objectCount,
                    modelPath.empty() ? "buildings" : "objects", style.name.c_str(),
                    args.given("eye") ? "explicit" : render::cameraPresetName(*preset));
        if (!exportPath.empty()) std::printf("exported %s\n", exportPath.c_str());
        std::printf("device: %s\n", ctx.describe().c_str());
        std::string passes;
        for (const auto& pt : median.passes) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%s%s %.2f", passes.empty() ? "" : ", ", pt.name.c_str(), pt.ms);
            passes += buf;
        }
        std::printf("frame time: %.2f ms GPU (%s), %.2f ms wall%s; %zu triangles, %llu edges\n", median.gpuMs,
                    passes.c_str(), median.wallMs, frames > 1 ? " (median)" : "", (size_t)median.trianglesSubmitted,
                    (unsigned long long)median.edgesSubmitted);
        if (median.gpuDriven)
            std::printf("drawn: %u of %zu objects (%u outside the view, %u occluded); edges: %u drawn (%u objects full "
                        "strokes, %u middle only)\n",
                        median.cull.faceDraws, objectCount, median.cull.frustumCulled, median.cull.occluded,
                        median.cull.edgesDrawn, median.cull.fullTier, median.cull.middleTier);
        if (modelPath.empty())
            std::printf("city: generated in %.3f s, meshed in %.3f s, uploaded in %.3f s\n", genS, meshS, uploadS);
        else
            std::printf("model: %s (%s) loaded in %.3f s, uploaded in %.3f s\n", modelPath.c_str(), model.format.c_str(),
                        genS, uploadS);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-capture", [&] { return capture(argc, argv); });
}
