// The viewer's scene loading (viewer.hpp): requests from the command line
// and from files dropped onto the window, the background load's end taken
// between frames, and the new scene uploaded and put in place.
#include "viewer.hpp"

#include "baselines/baseline.hpp"
#include "common/render_switches.hpp"
#include "render/pipeline_warmup.hpp"
#include "render/camera_path_file.hpp"
#include "models/tileset_stream.hpp"

#include <chrono>
#include <cstdio>

namespace vedute::view {

namespace {

std::string fixed(double v, int digits) {
    char s[32];
    std::snprintf(s, sizeof s, "%.*f", digits, v);
    return s;
}

}  // namespace

// A dropped file replaces the scene; of several dropped at once the first.
void Viewer::handleDrops(const std::vector<std::string>& files) {
    if (files.empty()) return;
    if (files.size() > 1)
        say(std::to_string(files.size()) + " files dropped: loading the first, " + files.front() + "; the other " +
            std::to_string(files.size() - 1) + " ignored");
    cli::CityOptions city = o_.city;
    city.model = files.front();
    requestLoad({city, requestName(city)});
}

void Viewer::scriptedDrops(Input& in) const {
    for (const ScriptedDrop& d : o_.drops)
        if (d.frame == frames_) in.drops.push_back(d.file);
}

// One load at a time: a request while one runs waits, and a newer one
// replaces it (only the newest is worth loading).
void Viewer::requestLoad(LoadRequest r) {
    if (!loader_.busy()) {
        startLoad(std::move(r));
        return;
    }
    say(r.name + " loads once " + loader_.status()->name + " is in" +
        (queued_ ? " (instead of " + queued_->name + ")" : std::string()));
    queued_ = std::move(r);
}

void Viewer::startLoad(LoadRequest r) {
    say("loading " + r.name + " in the background");
    const std::string name = r.name;
    loadingFrames_ = 0;
    loader_.start(std::move(r));
    if (onLoad_) onLoad_({LoadEvent::Kind::Started, name, {}});
}

// Between frames: a finished load goes in (or its error out), then the
// queued request starts. A load ends only after at least one frame was
// drawn during it, so a window always opens on a frame of its own.
void Viewer::pollLoader() {
    if (!loader_.busy() || loadingFrames_ == 0) return;
    std::optional<LoadResult> r = loader_.take();
    if (!r) return;
    if (r->scene) {
        install(*r);
    } else {
        std::fprintf(stderr, "vedute-view: %s\n", r->error.c_str());
        // Nothing loaded yet: the command line's scene failed (the exit code says so).
        if (current_.placeholder) nothingLoaded_ = true;
        if (onLoad_) onLoad_({LoadEvent::Kind::Failed, r->name, r->error});
    }
    if (queued_) {
        LoadRequest next = std::move(*queued_);
        queued_.reset();
        startLoad(std::move(next));
    }
}

// The loaded scene (uploaded on the loading thread) shown from the next
// frame; the old buffers go once the frames in flight that read them are
// done.
void Viewer::install(LoadResult& r) {
    const double uploadS = r.uploadSeconds;
    streamer_.reset();  // a model loaded over a streamed tileset: no more streaming
    renderer_.deletionQueue().retire(renderer_.frameNumber(), std::move(current_.buffers));
    const bool first = current_.placeholder;
    nothingLoaded_ = false;
    current_ = {std::move(r.scene), std::move(r.buffers), std::move(r.boxes), false};
    sceneSince_ = renderer_.frameNumber() + 1;
    picker_.select(std::nullopt);
    drag_.reset();
    pressAt_.reset();
    selectAt_.reset();  // its answer, if it comes, is the old scene's (takePick drops it)
    pivot_ = PickPivot{};
    frameCamera();
    if (o_.play && first) player_.start(render::loadCameraPath(o_.cameraPath));
    if (!current_.buffers->streamed())
        say("loaded " + r.name + ": " + std::to_string(current_.scene->objects) + " objects, " +
        std::to_string(current_.buffers->indexCount() / 3) + " triangles in " + fixed(r.seconds, 2) +
        " s in the background (" + std::to_string(loadingFrames_) + " frames drawn meanwhile), of which the upload " +
        fixed(uploadS, 3) + " s (" + fixed(double(current_.buffers->bytes()) / 1048576.0, 1) + " MiB)");
    if (onLoad_) onLoad_({LoadEvent::Kind::Loaded, r.name, {}});
    if (onSelect_) onSelect_(std::nullopt);
}

// Once, after the first frame and while the first scene loads on its
// thread: lavapipe compiles the frame's shaders on throwaway frames of a
// tiny city now, overlapping the load, instead of in the scene's first
// frames (render/pipeline_warmup.hpp).
void Viewer::warmUpPipelines() {
    warmedUp_ = true;
    if (!o_.pipelineWarmUp) return;
    if (auto s = renderer_.finish()) latest_ = s;  // the frames in flight first: the warm-up waits for its own
    bool expanded = false;  // as makeSceneBuffers() builds the scenes for these switches
    for (const auto& name : cli::baselinesOf(o_.switches)) expanded = expanded || baselines::find(name).expandedEdges;
    const render::WarmUpResult w = render::warmUpPipelines(renderer_, *target_, style_, expanded);
    say("shaders compiled up front on " + std::to_string(w.frames) + " frames of a tiny city in " + fixed(w.seconds, 2) +
        " s" + (loader_.busy() ? " while the scene loads" : ""));
}

// The command line's camera (an explicit one as given, a preset framed on
// the scene), for each new scene.
void Viewer::startStream() {
    const auto t0 = std::chrono::steady_clock::now();
    stream::StreamBudgets budgets = o_.stream.budgets;
    budgets.keepObjectFacts = true;  // the selection window names what was picked
    auto streamer = std::make_unique<stream::TileStreamer>(ctx_, models::openStreamedTileset(o_.city.model, {}),
                                                           budgets, models::LoadOptions{});
    const models::StreamedTileset& ts = streamer->tileset();
    LoadResult r;
    r.name = o_.city.model;
    r.scene = std::make_unique<cli::LoadedScene>();
    r.scene->isModel = true;
    r.scene->format = "3D Tiles (streamed)";
    r.scene->framing = render::framingOfBox(ts.boundsMin, ts.boundsMax);
    r.scene->origin = ts.origin;
    r.scene->geoFrame = ts.geoFrame;
    r.buffers = streamer->sharedScene();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (auto s = renderer_.finish()) latest_ = s;
    install(r);
    streamer_ = std::move(streamer);
    streamSettledSaid_ = false;
    say("streaming " + o_.city.model + ": " + std::to_string(ts.tiles.size()) + " tiles, GPU budget " +
        std::to_string(o_.stream.budgets.gpuBytes >> 20) + " MiB, host budget " +
        std::to_string(o_.stream.budgets.hostBytes >> 20) + " MiB");
}

void Viewer::updateStream() {
    if (!streamer_) return;
    streamer_->update(shown_, target_->width(), target_->height(), o_.switches.maxScreenSpaceError, [&] {
        if (auto s = renderer_.finish()) latest_ = s;
    });
    renderer_.settings().maxScreenSpaceError = streamer_->maxScreenSpaceError(o_.switches.maxScreenSpaceError);
    if (streamer_->evictions() != streamEvictions_) {
        streamEvictions_ = streamer_->evictions();
        streamPlacedSince_ = renderer_.frameNumber() + 1;
    }
    // A selection names a pool record: gone with its tile when that is
    // evicted (and the record perhaps reused by another tile).
    if (const std::optional<uint32_t> sel = picker_.selected()) {
        const std::optional<uint32_t> tile = streamer_->scene().pools()->tileOfRecord(*sel);
        const bool same = *sel != selectedRecord_ || (tile && *tile == selectedTile_);
        if (!tile || !same) {
            picker_.select(std::nullopt);
            if (onSelect_) onSelect_(std::nullopt);
        } else {
            selectedRecord_ = *sel, selectedTile_ = *tile;
        }
    }
    for (const std::string& w : streamer_->takeWarnings()) say("warning: " + w);
    const stream::StreamStats s = streamer_->stats();
    if (s.settled && !streamSettledSaid_)
        say("streamed the view: " + std::to_string(s.resident) + " tiles resident, " +
            fixed(double(s.gpuBytesUsed) / 1048576.0, 1) + " MiB of the GPU budget" +
            (s.sseScale > 1.0f ? ", screen-space error x" + fixed(s.sseScale, 2) + " (the budget holds no finer)" : ""));
    streamSettledSaid_ = s.settled;
}

void Viewer::frameCamera() {
    const cli::LoadedScene& s = *current_.scene;
    camera_ = render::CameraController(s.framing, s.origin, 1.0f);
    camera_.setCamera(cli::makeCamera(o_.camera, s.framing, aspect()), true);
    if (!o_.camera.eye && o_.camera.preset == render::CameraPreset::Street) camera_.setMode(render::CameraMode::Fly);
}

}  // namespace vedute::view
