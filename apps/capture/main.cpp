// vedute-capture: renders a city offscreen and writes the frame to an image
// file (PNG, JPEG, TIFF or EXR, by extension); images larger than a tile as
// posters, tile by tile (poster.hpp); a camera path's frames to numbered
// images or a video (sequence.hpp); posters and sequences sharded across
// processes and assembled (assemble.hpp).
#include "assemble.hpp"
#include "job_key.hpp"
#include "poster.hpp"
#include "poster_options.hpp"
#include "poster_tiles.hpp"
#include "report.hpp"
#include "sequence.hpp"

#include "common/app_options.hpp"
#include "common/camera_options.hpp"
#include "common/export_facts.hpp"
#include "common/cli.hpp"
#include "common/frame_output.hpp"
#include "common/render_switches.hpp"
#include "common/scene_source.hpp"
#include "common/stream_options.hpp"

#include "core/error.hpp"
#include "models/gltf_export.hpp"
#include "models/tileset_export.hpp"
#include "models/tileset_stream.hpp"
#include "image/image_io.hpp"
#include "render/camera.hpp"
#include "render/geometry_lod.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "stream/tile_streamer.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdio>
#include <optional>

using namespace vedute;

namespace {

struct Options {
    cli::CityOptions city;
    cli::CameraOptions camera;
    cli::ImageOptions image;
    cli::RenderSwitches switches;
    cli::DeviceOptions device;
    render::Style style;
    capture::PosterOptions poster;
    std::string out, exportPath, statsPath;
    int frames = 1;
    std::optional<capture::SequenceOptions> sequence;  // --camera-path
    std::string jobKey;                                 // a sequence's (job_key.hpp)
    bool implicitTiling = false;                        // --export-tiling implicit
    cli::StreamOptions stream;                          // --stream: a tileset streamed, settled, then rendered
};

cli::Parser makeParser() {
    cli::Parser p("vedute-capture", "[options]",
                  "Renders a synthetic city (or a loaded model) offscreen in an expressive style and writes the\n"
                  "frame as PNG, JPEG, TIFF (16-bit) or EXR (half float), chosen by --out's extension.");
    p.section("City");
    cli::addBuildingsOption(p);
    cli::addCityOptions(p);
    p.option("export", "FILE", "", "also write the city or model as glTF 2.0 (.glb or .gltf), one node per building,\n"
             "                            or as a 3D Tiles 1.1 tileset (DIR/tileset.json: GLB tiles in DIR/content)");
    p.option("export-tiling", "T", "explicit", "a tileset's tree: explicit (tiles in tileset.json) or implicit\n"
             "                            (3D Tiles 1.1 implicit tiling: a subtree file, content/{level}/{x}/{y}.glb)");
    p.section("Camera");
    cli::addCameraOptions(p);
    p.section("Image");
    p.option("out", "FILE", "vedute.png", "output image: .png, .jpg, .tif or .exr");
    cli::addImageOptions(p, {1920, 1080, 4}, capture::kMaxImageSide);
    cli::addStyleOption(p);
    p.option("frames", "N", "1", "render N timed frames and report the median; with N > 1 one extra warm-up\n"
             "                            frame (shader compilation, first-touch costs) is rendered first (1..1000);\n"
             "                            with --camera-path a range A:B: frames A to B, B not included (from 0)");
    p.option("stats", "FILE", "", "write frame statistics as JSON to FILE");
    p.section("Sequences and shards");
    capture::addSequenceOptions(p);  // first: its --shard and --assemble serve posters too
    p.section("Posters (images larger than the device renders at once)");
    capture::addPosterOptions(p);
    p.section("Streaming (a tileset larger than memory)");
    cli::addStreamOptions(p);
    p.section("Culling and edges (baselines)");
    cli::addRenderSwitches(p);
    p.section("Device");
    cli::addDeviceOptions(p);
    return p;
}

void checkExportPath(const std::string& path) {
    auto endsWith = [&](const std::string& e) {
        return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
    };
    if (!endsWith(".glb") && !endsWith(".gltf") && !endsWith(".json"))
        throw Error(path + ": --export writes .glb, .gltf or a tileset's .json", kExitOutput);
}

// Everything cheap is checked here, before any expensive work.
Options readOptions(const cli::Parser& args, int argc, char** argv) {
    Options o;
    o.device = cli::readDeviceOptions(args);
    o.city = cli::readCityOptions(args);
    const bool sequence = args.given("camera-path");
    // A sequence's frames are single renders: the device's size limit.
    o.image = sequence ? cli::readImageOptions(args) : cli::readImageOptions(args, capture::kMaxImageSide);
    if (sequence && (args.given("tile") || args.given("paper") || args.given("tiles-dir")))
        throw Error("--camera-path: a sequence's frames are not posters: not with --tile, --paper or --tiles-dir",
                    kExitUsage);
    if (!sequence) {
        o.poster = capture::readPosterOptions(args, o.image.width, o.image.height);
        o.frames = int(args.integer("frames", 1, 1000));
        const bool poster = o.poster.tile || o.poster.paper || o.poster.sharded ||
                            std::max(o.image.width, o.image.height) > capture::kDefaultTile;
        if (o.frames > 1 && poster)
            throw Error("--frames: a poster renders each tile once: not with --tile, --paper, --shard or an image "
                        "larger than " + std::to_string(capture::kDefaultTile) + " px");
    }
    o.camera = cli::readCameraOptions(args);
    o.out = args.str("out");
    if (!sequence) image::checkImageOutput(o.out);
    o.exportPath = args.str("export");
    if (!o.exportPath.empty()) checkExportPath(o.exportPath);
    const std::string tiling = args.str("export-tiling");
    if (tiling != "explicit" && tiling != "implicit")
        throw Error("--export-tiling: \"" + tiling + "\" is not explicit or implicit", kExitUsage);
    o.implicitTiling = tiling == "implicit";
    o.statsPath = args.str("stats");
    o.switches = cli::readRenderSwitches(args);
    o.stream = cli::readStreamOptions(args, o.city.model);
    if (o.stream.enabled && (!o.exportPath.empty() || !o.statsPath.empty()))
        throw Error("--stream: not with --export or --stats (a streamed scene is never whole)", kExitUsage);
    if (o.stream.enabled && o.switches.cull != cli::CullMode::GpuDriven)
        throw Error("--stream: needs GPU culling (drop --no-cull/--cpu-cull)", kExitUsage);
    cli::checkStrokePath(o.switches.strokePath, o.image.msaa);
    o.style = cli::readStyle(args);
    if (sequence) {  // last: it makes the frames' folder
        o.sequence = capture::readSequenceOptions(args);
        o.jobKey = capture::jobKeyOf(argc, argv, capture::outputOnlyOptions());
    }
    return o;
}

// Renders the timed frames (after one warm-up frame when there are several)
// and writes the last one to the output image.
void renderFrames(vk::Context& ctx, const render::SceneBuffers& scene, const render::Camera& cam, const Options& o,
                  capture::CaptureRecord& r) {
    const VkSampleCountFlagBits samples = render::supportedSamples(ctx, o.image.msaa);
    r.samples = int(samples);
    render::OffscreenTarget target(ctx, o.image.width, o.image.height, samples);
    render::Renderer renderer(ctx, target.formats());
    cli::configure(renderer, o.switches);
    if (o.frames > 1) renderer.renderOffscreen(target, scene, cam, o.style);  // warm-up, not counted
    for (int i = 0; i < o.frames; ++i) r.frames.push_back(renderer.renderOffscreen(target, scene, cam, o.style));
    r.median = capture::medianFrame(r.frames);
    cli::writeFrame(o.out, target);
}

void exportScene(const std::string& path, const cli::LoadedScene& scene, bool implicitTiling) {
    models::TilesetExportOptions opts;
    opts.facts = cli::exportFacts(scene);
    opts.implicitTiling = implicitTiling;
    if (path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0)
        models::writeTileset(path, scene.mesh, scene.origin, scene.geoFrame, scene.objectNames, opts);
    else
        models::writeGltf(path, scene.mesh, scene.origin, scene.objectNames);
}

// A sequence's frames are rendered whole: no larger than the device's images.
void checkFrameSize(const cli::ImageOptions& image, const vk::Context& ctx) {
    const uint32_t deviceMax = ctx.properties().limits.maxImageDimension2D;
    if (std::max(image.width, image.height) > deviceMax)
        throw Error("--width/--height: a sequence's frames are at most " + std::to_string(deviceMax) + " px a side on " +
                        ctx.deviceName() + " (posters are tiled; sequences are not)",
                    kExitUsage);
}

void checkValidation(const vk::Context& ctx) {
    if (ctx.validationErrors() > 0)
        throw Error("validation: " + std::to_string(ctx.validationErrors()) + " Vulkan validation error(s) (see above)");
}

int runSequence(vk::Context& ctx, const render::SceneBuffers& buffers, const cli::LoadedScene& scene,
                const Options& o) {
    const capture::FrameSetup setup{o.image, o.switches, o.style, scene.framing, o.device.quiet};
    const capture::FrameScene loaded = [&](const render::Camera&, render::Renderer&) -> const render::SceneBuffers& {
        return buffers;
    };
    const capture::SequenceResult r = capture::renderSequence(ctx, loaded, setup, *o.sequence, o.jobKey);
    checkValidation(ctx);
    if (!o.device.quiet) capture::printSequenceSummary(*o.sequence, r);
    return 0;
}

capture::CaptureRecord recordOf(const Options& o) {
    capture::CaptureRecord r;
    r.out = o.out;
    r.exportPath = o.exportPath;
    r.modelPath = o.city.model;
    r.width = o.image.width;
    r.height = o.image.height;
    r.seed = o.city.seed;
    r.edgeSource = cli::edgeSourceName(o.switches.edgeSource);
    r.style = o.style.name;
    r.camera = render::cameraPresetName(o.camera.preset);
    r.cameraShown = cli::cameraName(o.camera);
    return r;
}

// Whether the image is rendered as a poster, in tiles of `tile` px.
bool isPoster(const Options& o, uint32_t tile) {
    return o.poster.tile || o.poster.paper || o.poster.sharded || std::max(o.image.width, o.image.height) > tile;
}

// Into --out, or a shard's tiles into the tile folder (jobKey: posterJobKey).
void renderPosterTo(vk::Context& ctx, const render::SceneBuffers& scene, const render::Camera& cam, const Options& o,
                    uint32_t tile, const std::string& jobKey, capture::CaptureRecord& r) {
    if (o.frames > 1)
        throw Error("--frames: a poster renders each tile once: not with an image larger than a tile (" +
                    std::to_string(tile) + " px)");
    // The default tile no larger than the image needs (a small --paper).
    const uint32_t side = std::max(o.image.width, o.image.height);
    if (!o.poster.tile) tile = std::min(tile, (side + 15) / 16 * 16);
    const capture::PosterJob job{scene, cam, o.style, o.switches, o.image.msaa,
                                 {o.image.width, o.image.height, tile}, o.device.quiet};
    std::unique_ptr<capture::TileSink> sink;
    if (o.poster.sharded) {
        capture::PosterRecord& p = r.poster.emplace();
        p.shard = o.poster.shard.name();
        p.tilesDir = o.poster.tilesDir.empty() ? capture::defaultTilesDir(o.out) : o.poster.tilesDir;
        sink = capture::shardSink(p.tilesDir, job.grid, o.poster.shard, jobKey, o.out);
    } else {
        sink = capture::streamSink(o.out, job.grid);
    }
    capture::renderPoster(ctx, job, *sink, r);
}

// --stream: for each view (the still's, a poster's whole image, or each
// frame of a sequence) the tileset's tiles it wants streamed in within the
// budgets (coarser ones where the GPU budget holds no more) and settled,
// then the view drawn.
int captureStreamed(const Options& o, int argc, char** argv) {
    const auto t0 = std::chrono::steady_clock::now();
    vk::Context ctx(cli::contextOptions(o.device));
    if (o.sequence) checkFrameSize(o.image, ctx);
    stream::TileStreamer streamer(ctx, models::openStreamedTileset(o.city.model, {}), o.stream.budgets, {});
    const models::StreamedTileset& ts = streamer.tileset();
    const render::Framing framing = render::framingOfBox(ts.boundsMin, ts.boundsMax);
    // The view's tiles in (idle: the frames in flight finish first); the
    // frame's tile selection's screen-space error.
    auto settle = [&](const render::Camera& cam, const std::function<void()>& idle) {
        if (!streamer.settle(cam, o.image.width, o.image.height, o.switches.maxScreenSpaceError, idle, 3600.0))
            throw Error(o.city.model + ": the view's tiles did not all arrive within an hour");
        for (const std::string& w : streamer.takeWarnings())
            if (!o.device.quiet) std::fprintf(stderr, "vedute-capture: %s: warning: %s\n", o.city.model.c_str(), w.c_str());
        return streamer.maxScreenSpaceError(o.switches.maxScreenSpaceError);
    };
    const capture::FrameScene settled = [&](const render::Camera& cam,
                                            render::Renderer& renderer) -> const render::SceneBuffers& {
        renderer.settings().maxScreenSpaceError = settle(cam, [&] { renderer.finish(); });
        return streamer.scene();
    };
    std::vector<render::FrameStats> frames;
    if (o.sequence) {
        const capture::FrameSetup setup{o.image, o.switches, o.style, framing, o.device.quiet};
        const capture::SequenceResult r = capture::renderSequence(ctx, settled, setup, *o.sequence, o.jobKey);
        checkValidation(ctx);
        if (!o.device.quiet) capture::printSequenceSummary(*o.sequence, r);
    } else if (const uint32_t tile = capture::tileSizeFor(o.poster, ctx.properties().limits.maxImageDimension2D,
                                                          ctx.deviceName());
               isPoster(o, tile)) {
        // The whole image's tiles in first (its resolution sets the
        // screen-space error), then drawn tile by tile from them.
        const render::Camera cam = cli::makeCamera(o.camera, framing, o.image.aspect());
        Options poster = o;
        poster.switches.maxScreenSpaceError = settle(cam, {});
        capture::CaptureRecord r = recordOf(o);
        renderPosterTo(ctx, streamer.scene(), cam, poster, tile, capture::posterJobKey(argc, argv, cam), r);
        checkValidation(ctx);
    } else {
        const render::Camera cam = cli::makeCamera(o.camera, framing, o.image.aspect());
        const VkSampleCountFlagBits samples = render::supportedSamples(ctx, o.image.msaa);
        render::OffscreenTarget target(ctx, o.image.width, o.image.height, samples);
        render::Renderer renderer(ctx, target.formats());
        cli::configure(renderer, o.switches);
        const render::SceneBuffers& scene = settled(cam, renderer);
        if (o.frames > 1) renderer.renderOffscreen(target, scene, cam, o.style);  // warm-up, not counted
        for (int i = 0; i < o.frames; ++i) frames.push_back(renderer.renderOffscreen(target, scene, cam, o.style));
        cli::writeFrame(o.out, target);
        checkValidation(ctx);
    }
    const stream::StreamStats s = streamer.stats();
    if (!o.device.quiet) {
        std::fprintf(stderr,
                     "vedute-capture: %s: %u of %u tiles streamed in %.2f s (screen-space error x%.2f, %u tiles held "
                     "coarser by the GPU budget, %u failed), GPU %.1f of %.1f MiB",
                     o.out.c_str(), s.resident, s.tiles, cli::secondsSince(t0), double(s.sseScale), s.refused, s.failed,
                     double(s.gpuBytesUsed) / 1048576.0, double(o.stream.budgets.gpuBytes) / 1048576.0);
        if (!frames.empty()) std::fprintf(stderr, "; frame %.1f ms GPU", capture::medianFrame(frames).gpuMs);
        std::fprintf(stderr, "\n");
    }
    return 0;
}

int captureMain(int argc, char** argv) {
    cli::Parser args = makeParser();
    if (!args.parse(argc, argv)) return 0;
    if (cli::readDeviceOptions(args).listDevices) return cli::listDevices();
    if (args.given("assemble"))
        return capture::assemble(args.str("assemble"), args.given("out") ? args.str("out") : "",
                                 cli::readDeviceOptions(args).quiet);
    const Options o = readOptions(args, argc, argv);
    if (o.sequence && o.exportPath.empty()) {
        if (const auto done = capture::alreadyComplete(*o.sequence, o.jobKey)) {
            if (!o.device.quiet) capture::printSequenceSummary(*o.sequence, *done);
            return 0;
        }
    }

    if (o.stream.enabled) return captureStreamed(o, argc, argv);
    const cli::LoadedScene scene = cli::loadScene(o.city, "vedute-capture", o.device.quiet);
    vk::Context ctx(cli::contextOptions(o.device));
    // A tile beyond the device is an error before anything is written.
    const uint32_t tile =
        o.sequence ? 0 : capture::tileSizeFor(o.poster, ctx.properties().limits.maxImageDimension2D, ctx.deviceName());
    if (o.sequence) checkFrameSize(o.image, ctx);
    // Shards of one job export the same scene: the first one writes it, so
    // shards never write one file at once.
    const cli::Shard shard = o.sequence ? o.sequence->shard : o.poster.sharded ? o.poster.shard : cli::Shard{};
    if (!o.exportPath.empty() && shard.index == 0) exportScene(o.exportPath, scene, o.implicitTiling);
    capture::CaptureRecord r = recordOf(o);
    const auto t0 = std::chrono::steady_clock::now();
    const auto buffers =
        cli::makeSceneBuffers(ctx, scene.mesh, {o.switches}, render::usesCoarseForms(o.style.geometryLod));
    r.uploadS = cli::secondsSince(t0);
    if (o.sequence) return runSequence(ctx, *buffers, scene, o);
    const render::Camera cam = cli::makeCamera(o.camera, scene.framing, o.image.aspect());
    if (isPoster(o, tile))
        renderPosterTo(ctx, *buffers, cam, o, tile, capture::posterJobKey(argc, argv, cam), r);
    else
        renderFrames(ctx, *buffers, cam, o, r);
    checkValidation(ctx);

    if (!o.statsPath.empty()) capture::writeStats(o.statsPath, capture::statsJson(r, scene, ctx));
    if (!o.device.quiet) capture::printSummary(r, scene, ctx);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-capture", [&] { return captureMain(argc, argv); });
}
