// The viewer's background loading: one scene at a time (a synthetic city
// generated and meshed, or a model file loaded, cli::loadScene) on a thread
// of its own, with the share done for a progress bar, uploaded there too
// (the buffers' packing is seconds of CPU work at 100k buildings; the
// context locks its queue); the viewer takes the finished scene (or its
// one-line error) between frames and puts it in place.
// Closing the viewer cancels a load (at its next progress report) and
// waits for the thread: it never outlives the loader.
#pragma once

#include "common/scene_source.hpp"
#include "render/scene_buffers.hpp"
#include "render/scene_ray.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace vedute::view {

// What to load and the name it is shown by (the file's name, or "N buildings").
struct LoadRequest {
    cli::CityOptions city;
    std::string name;
};

// A load's end: the scene (with its objects' boxes, for the camera's
// point-under-cursor), or the error's one line.
struct LoadResult {
    std::string name;
    std::unique_ptr<cli::LoadedScene> scene;  // null: failed
    std::shared_ptr<render::SceneBuffers> buffers;  // the scene's, uploaded
    std::vector<render::Box> boxes;
    std::string error;
    double seconds = 0.0;        // on the loading thread, the upload included
    double uploadSeconds = 0.0;  // of which the upload
};

struct LoadStatus {
    std::string name;
    float fraction = 0.0f;  // 0..1
};

// What a request is called: a model's file name, or the city's size and seed.
std::string requestName(const cli::CityOptions& city);
// The cheap checks of a model file before any window opens (exists, is a
// file, can be opened): throws vedute::Error "<file>: <reason>".
void checkModelReadable(const std::string& path);

class SceneLoader {
public:
    // `upload` makes a loaded scene's GPU buffers, on the loading thread.
    using Upload = std::function<std::shared_ptr<render::SceneBuffers>(const cli::LoadedScene&)>;
    SceneLoader(std::string program, bool quiet, Upload upload)
        : program_(std::move(program)), quiet_(quiet), upload_(std::move(upload)) {}
    ~SceneLoader();  // cancels and joins
    SceneLoader(const SceneLoader&) = delete;
    SceneLoader& operator=(const SceneLoader&) = delete;

    // Starts a load; only when none is running (busy() false).
    void start(LoadRequest request);
    bool busy() const { return running_.has_value(); }
    // The running load's name and share done; nullopt when none.
    std::optional<LoadStatus> status() const;
    // The finished load, once (then the loader is free); nullopt while it runs or when none.
    std::optional<LoadResult> take();
    // Abandons the running load at its next progress report and waits for
    // its thread; true when it was abandoned (false: none ran, or it had
    // finished). The loader is free after.
    bool cancel();

private:
    struct Cancelled {};  // thrown from the progress report: not a std::exception, passes the loaders
    void load(const LoadRequest& request);
    void join();

    std::string program_;
    bool quiet_;
    Upload upload_;
    std::thread thread_;
    std::optional<std::string> running_;  // the running (or finished, not taken) load's name
    std::atomic<float> fraction_{0.0f};
    std::atomic<bool> cancel_{false}, done_{false};
    std::mutex mutex_;  // guards result_
    std::optional<LoadResult> result_;
};

}  // namespace vedute::view
