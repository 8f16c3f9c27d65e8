// vedute-view's frame loop: input to the camera controller, the frame drawn
// by the renderer (the same passes as vedute-capture) into an offscreen
// target the size of the window's framebuffer, and presented; screenshots,
// camera-path recording and playback, scripted resizes, key presses,
// clicks, style-file writes and frame counts; picking (a left click without
// a drag selects the object under the cursor, render/pick_pass.hpp).
//
// Hooks for a UI drawn over the city (view_ui.hpp: the Dear ImGui panel):
// its pass goes in with renderer().addPass(pass) (drawn after the city,
// before the read-back); setFrameCallback runs before each frame, before the
// camera sees the input, with the input, the style it may change and the
// latest statistics; setInputClaim lets it keep the mouse or the keyboard
// (WantCaptureMouse / WantCaptureKeyboard); setUiInFrames switches its pass
// off for screenshots; setSelectionCallback hears of each pick.
#pragma once

#include "path_recorder.hpp"
#include "pick_pivot.hpp"
#include "presenter.hpp"
#include "scene_loader.hpp"
#include "view_options.hpp"
#include "view_scene.hpp"
#include "window.hpp"

#include "common/scene_source.hpp"
#include "render/camera_controller.hpp"
#include "render/pick_pass.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "stream/tile_streamer.hpp"
#include "ui/style_file_watcher.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace vedute::view {

class Viewer {
public:
    using FrameCallback = std::function<void(const Input& in, double dt, render::Style& style,
                                             const std::optional<render::FrameStats>& latest)>;
    using SelectionCallback = std::function<void(std::optional<uint32_t> object)>;
    struct LoadEvent {
        enum class Kind { Started, Loaded, Failed } kind;
        std::string name;
        std::string error;  // Failed: the one line
    };
    using LoadCallback = std::function<void(const LoadEvent&)>;

    // Shows a placeholder until run() has loaded o.city.
    Viewer(const ViewOptions& o, vk::Context& ctx, Window& window, Presenter& presenter);

    render::Renderer& renderer() { return renderer_; }
    void setFrameCallback(FrameCallback f) { onFrame_ = std::move(f); }
    void setInputClaim(std::function<bool()> wantsMouse, std::function<bool()> wantsKeyboard) {
        uiWantsMouse_ = std::move(wantsMouse);
        uiWantsKeyboard_ = std::move(wantsKeyboard);
    }
    void setUiInFrames(std::function<void(bool on)> f) { uiInFrames_ = std::move(f); }
    void setSelectionCallback(SelectionCallback f) { onSelect_ = std::move(f); }
    void setLoadCallback(LoadCallback f) { onLoad_ = std::move(f); }
    render::Picker& picker() { return picker_; }
    // The scene shown (the placeholder's has no objects until the first load is in).
    const cli::LoadedScene& scene() const { return *current_.scene; }
    // The streamer of a streamed tileset (--stream); nullptr otherwise.
    const stream::TileStreamer* streamer() const { return streamer_.get(); }
    std::optional<LoadStatus> loading() const { return loader_.status(); }

    // Runs until the window closes, Esc, or --frames; then writes
    // --screenshot. Returns the exit code.
    int run();

private:
    struct Drag {
        int button;
        bool pan;
        glm::dvec3 anchor;  // world: the point under the cursor at the press
        glm::uvec2 pixel;   // the press's target pixel: its pick answer makes the anchor exact
        uint64_t since = 0;  // the renderer's frame at the press: answers from before are not its
        bool exact = false;
    };
    void fitToWindow();
    void requestLoad(LoadRequest r);
    void startLoad(LoadRequest r);
    void pollLoader();
    void cancelLoad();
    void install(LoadResult& r);
    void frameCamera();
    void startStream();   // --stream: the tileset's tree, its tiles streamed in frame by frame
    void updateStream();  // before each frame: what arrived placed, what the view wants asked for
    void warmUpPipelines();  // viewer_loading.cpp
    void handleDrops(const std::vector<std::string>& files);
    void scriptedDrops(Input& in) const;
    void scriptedResize();
    void scriptedStyleWrite();
    void scriptedClicks(Input& in) const;
    void pollStyleFile();
    void requestPick(glm::dvec2 cursor);
    glm::uvec2 targetPixel(glm::dvec2 cursor) const;
    void requestPivot(glm::dvec2 cursor);
    void takePick();
    void handleInput(const Input& in);
    void onKey(const Input::Key& k);
    void onButton(const Input::Button& b);
    void flyInput();
    glm::dvec2 ndc(glm::dvec2 cursor) const;
    glm::dvec3 pointUnder(glm::dvec2 cursor) const;
    float aspect() const;
    void recordKeyframe();
    void savePath();
    void togglePlayback();
    void screenshot(const std::string& path);
    std::string nextScreenshotName() const;
    void say(const std::string& line) const;

    const ViewOptions& o_;
    vk::Context& ctx_;
    Window& window_;
    Presenter& presenter_;
    ViewScene current_;
    VkSampleCountFlagBits samples_;
    std::unique_ptr<render::OffscreenTarget> target_;
    render::Renderer renderer_;
    render::Picker picker_;
    render::Style style_;
    render::CameraController camera_;
    render::Camera shown_;  // the last frame's camera
    PathRecorder recorder_;
    PathPlayer player_;
    std::optional<Drag> drag_;
    FrameCallback onFrame_;
    std::function<bool()> uiWantsMouse_, uiWantsKeyboard_;
    std::function<void(bool)> uiInFrames_;
    SelectionCallback onSelect_;
    LoadCallback onLoad_;
    std::optional<ui::StyleFileWatcher> watcher_;  // the --style file, without a UI (the panel watches it otherwise)
    std::optional<glm::dvec2> pressAt_;            // where the left button went down (a click, unless it drags)
    PickPivot pivot_;                              // the newest pick's exact point under the cursor
    std::optional<glm::uvec2> selectAt_;           // a click's pixel: its pick answer selects
    double selectAskedS_ = 0.0;                    // when (secondsNow) and at which frame it was asked
    uint64_t selectAskedFrame_ = 0;
    std::optional<render::FrameStats> latest_;
    uint64_t frames_ = 0;                // counted: drawn while no load ran
    uint64_t scriptedAt_ = UINT64_MAX;   // the frame count whose scripted input has been given
    uint64_t loadingFrames_ = 0;         // drawn while the running load ran
    uint64_t drawn_ = 0;                 // every frame drawn (--drawn-frames)
    uint64_t sceneSince_ = 0;            // the renderer's first frame of the current scene (picks before are stale)
    uint64_t streamPlacedSince_ = 0;     // the first frame after the streamer last evicted a tile (picks before name records placed again)
    uint64_t streamEvictions_ = 0;
    double clockS_ = 0.0;  // seconds since the loop started
    bool screenshotAsked_ = false, pathUnsaved_ = false;
    bool nothingLoaded_ = false;  // the command line's scene failed to load, and nothing since
    bool warmedUp_ = false;       // warmUpPipelines() has run (or is off)
    std::optional<LoadRequest> queued_;  // the newest request made while a load ran
    std::unique_ptr<stream::TileStreamer> streamer_;  // --stream (a dropped model replaces it)
    bool streamSettledSaid_ = false;
    uint32_t selectedRecord_ = UINT32_MAX, selectedTile_ = UINT32_MAX;  // a streamed selection and its tile
    SceneLoader loader_;                 // last: its thread ends before anything else goes
};

}  // namespace vedute::view
