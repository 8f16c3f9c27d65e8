#include "viewer.hpp"

#include "common/frame_output.hpp"
#include "common/render_switches.hpp"
#include "core/error.hpp"
#include "render/camera_path_file.hpp"
#include "vk/context.hpp"

#include <GLFW/glfw3.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace vedute::view {

namespace {

render::TargetFormats formatsWith(VkSampleCountFlagBits samples) {
    render::TargetFormats f;
    f.samples = samples;
    return f;
}

double secondsNow() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Viewer::Viewer(const ViewOptions& o, vk::Context& ctx, Window& window, Presenter& presenter)
    : o_(o),
      ctx_(ctx),
      window_(window),
      presenter_(presenter),
      current_{placeholderScene(), nullptr, {}, true},
      samples_(render::supportedSamples(ctx, o.image.msaa)),
      renderer_(ctx, formatsWith(samples_)),
      picker_(renderer_),
      style_(o.style),
      camera_(current_.scene->framing, current_.scene->origin, 1.0f),
      loader_("vedute-view", o.device.quiet, [&ctx, &o](const cli::LoadedScene& s) {
          return std::shared_ptr<render::SceneBuffers>(cli::makeSceneBuffers(ctx, s.mesh, {o.switches}));
      }) {
    current_.buffers = cli::makeSceneBuffers(ctx, current_.scene->mesh, {o.switches});
    cli::configure(renderer_, o.switches);
    fitToWindow();
    frameCamera();
}

// On exit: a running load is abandoned (at its next progress report), its thread waited for.
void Viewer::cancelLoad() {
    const std::optional<LoadStatus> running = loader_.status();
    if (!running) return;
    const double t0 = secondsNow();
    const bool abandoned = loader_.cancel();
    say(std::string(abandoned ? "cancelled" : "closed before taking") + " the load of " + running->name + " at " +
        std::to_string(int(running->fraction * 100.0f)) + " % (its thread ended " +
        std::to_string(int((secondsNow() - t0) * 1000.0)) + " ms after the close)");
}

void Viewer::say(const std::string& line) const {
    if (o_.device.quiet) return;
    std::printf("vedute-view: %s\n", line.c_str());
    std::fflush(stdout);  // a log file or pipe reads each line as it happens
}

float Viewer::aspect() const { return float(target_->width()) / float(target_->height()); }

void Viewer::fitToWindow() {
    const VkExtent2D fb = window_.framebufferSize();
    if (presenter_.fit(fb)) {
        const VkExtent2D e = presenter_.swapchain().extent();
        say("swapchain recreated: " + std::to_string(e.width) + "x" + std::to_string(e.height));
    }
    if (target_ && target_->width() == fb.width && target_->height() == fb.height) return;
    if (target_) {
        if (auto s = renderer_.finish()) latest_ = s;
        ctx_.waitIdle();  // the last present still reads the old target
    }
    target_ = std::make_unique<render::OffscreenTarget>(ctx_, fb.width, fb.height, samples_);
}

void Viewer::scriptedResize() {
    for (const ScriptedResize& r : o_.resizes)
        if (r.frame == frames_) window_.setSize(r.width, r.height);
}

void Viewer::scriptedStyleWrite() {
    for (const ScriptedStyleWrite& w : o_.styleWrites) {
        if (w.frame != frames_) continue;
        std::error_code ec;
        std::filesystem::copy_file(w.from, o_.styleFile, std::filesystem::copy_options::overwrite_existing, ec);
        if (ec) throw Error("--style-replace-at: cannot write " + w.from + " over " + o_.styleFile + ": " + ec.message());
        say("wrote " + w.from + " over " + o_.styleFile);
    }
}

// A scripted click: the left button pressed and released at the point (the
// cursor there for this frame, so the UI judges the same point).
void Viewer::scriptedClicks(Input& in) const {
    for (const ScriptedClick& c : o_.clicks) {
        if (c.frame != frames_) continue;
        const glm::dvec2 at(c.x, c.y);
        in.cursor = at;
        in.buttons.push_back({GLFW_MOUSE_BUTTON_LEFT, 0, true, at});
        in.buttons.push_back({GLFW_MOUSE_BUTTON_LEFT, 0, false, at});
    }
    // A pan: pressed at its frame, moved a step a frame, released a frame
    // after the last step (a release goes before the frame's move).
    for (const ScriptedPan& d : o_.pans) {
        if (frames_ < d.frame || frames_ > d.frame + ScriptedPan::kPanSteps + 1) continue;
        const uint64_t step = frames_ - d.frame;
        const glm::dvec2 from(d.x0, d.y0), to(d.x1, d.y1);
        if (step > ScriptedPan::kPanSteps) {
            in.cursor = to;
            in.buttons.push_back({GLFW_MOUSE_BUTTON_RIGHT, 0, false, to});
            continue;
        }
        const glm::dvec2 at = glm::mix(from, to, double(step) / double(ScriptedPan::kPanSteps));
        const glm::dvec2 before = glm::mix(from, to, double(step == 0 ? 0 : step - 1) / double(ScriptedPan::kPanSteps));
        in.cursor = at;
        in.cursorDelta = at - before;
        if (step == 0) in.buttons.push_back({GLFW_MOUSE_BUTTON_RIGHT, 0, true, at});
    }
}

// Without a UI the viewer watches the --style file itself.
void Viewer::pollStyleFile() {
    if (!watcher_) return;
    switch (watcher_->poll(style_)) {
        case ui::StyleFileWatcher::Event::Reloaded: say("reloaded " + watcher_->path()); break;
        case ui::StyleFileWatcher::Event::Failed: say(watcher_->error()); break;
        case ui::StyleFileWatcher::Event::Unchanged: break;
    }
}

int Viewer::run() {
    if (!onFrame_ && !o_.styleFile.empty()) watcher_.emplace(o_.styleFile);
    say(ctx_.deviceName() + ", " + std::to_string(target_->width()) + "x" + std::to_string(target_->height()) +
        ", present mode " + vk::presentModeName(presenter_.swapchain().presentMode()) + "; H lists the keys");
    if (o_.stream.enabled) startStream();
    else startLoad({o_.city, requestName(o_.city)});
    const double start = secondsNow();
    double last = start;
    while (!window_.shouldClose()) {
        if (const double hiddenS = window_.pollEvents(); hiddenS > 0.0)
            say("minimised for " + std::to_string(hiddenS) + " s: no frames drawn meanwhile");
        if (window_.shouldClose()) break;
        pollLoader();
        // Scripted input once per counted frame, never while a load runs.
        const bool scripted = !loader_.busy() && scriptedAt_ != frames_;
        if (scripted) {
            scriptedAt_ = frames_;
            scriptedResize();
        }
        fitToWindow();
        const double now = secondsNow();
        const double dt = std::clamp(now - last, 0.0, 0.25);  // a stall does not fling the camera
        last = now;
        clockS_ = now - start;
        Input in = window_.takeInput();
        if (scripted) {
            scriptedStyleWrite();
            for (const ScriptedKey& k : o_.keys)
                if (k.frame == frames_) in.keys.push_back({k.key, 0});
            scriptedClicks(in);
            scriptedDrops(in);
        }
        // The UI first: what it claims of the input, the camera does not see.
        if (onFrame_) onFrame_(in, dt, style_, latest_);
        else pollStyleFile();
        handleInput(in);
        handleDrops(in.drops);
        if (player_.playing()) camera_.setCamera(player_.step(dt), true);
        camera_.update(dt);
        shown_ = camera_.camera();
        if (recorder_.tick(shown_, clockS_)) pathUnsaved_ = true;
        const bool counted = !loader_.busy();  // a load started by this frame's input: not counted
        updateStream();
        if (auto s = renderer_.submitOffscreen(*target_, *current_.buffers, shown_, style_)) latest_ = s;
        presenter_.present(*target_);
        ++(counted ? frames_ : loadingFrames_);
        if (!warmedUp_) warmUpPipelines();  // once the window shows a first frame
        takePick();
        if (screenshotAsked_) screenshot(nextScreenshotName());
        screenshotAsked_ = false;
        if (o_.frames > 0 && frames_ >= o_.frames) break;
        ++drawn_;
        if (o_.drawnFrames > 0 && drawn_ >= o_.drawnFrames) break;
    }
    cancelLoad();
    if (auto s = renderer_.finish()) latest_ = s;
    takePick();
    if (!o_.screenshot.empty()) screenshot(o_.screenshot);
    if (pathUnsaved_) savePath();
    const double seconds = secondsNow() - start;
    say(std::to_string(frames_) + " frames in " + std::to_string(seconds) + " s; swapchain recreated " +
        std::to_string(presenter_.recreations()) + " times");
    if (ctx_.validationErrors() > 0)
        throw Error("validation: " + std::to_string(ctx_.validationErrors()) + " Vulkan validation error(s) (see above)");
    // Bad input on the command line exits non-zero, after the window showed why.
    return nothingLoaded_ ? 1 : 0;
}

glm::dvec2 Viewer::ndc(glm::dvec2 cursor) const {
    const glm::dvec2 size = window_.windowSize();
    return cursor / size * 2.0 - 1.0;
}

// The exact point of the newest pick answer when it is still under the
// cursor, else the ray cast against the objects' boxes.
glm::dvec3 Viewer::pointUnder(glm::dvec2 cursor) const {
    const render::Ray world = camera_.ray(ndc(cursor), aspect());
    const double scale = camera_.current().orthographic ? camera_.current().orthoHeight : 0.0;
    if (const auto exact = pivot_.at(targetPixel(cursor), world, scale)) return *exact;
    const render::Ray r = camera_.toLocal(world);
    return camera_.toWorld(render::pointUnderRay(r, current_.boxes, current_.scene->framing.min.z, camera_.current().distance));
}

void Viewer::handleInput(const Input& in) {
    const bool keys = !uiWantsKeyboard_ || !uiWantsKeyboard_();
    const bool mouse = !uiWantsMouse_ || !uiWantsMouse_();
    if (keys)
        for (const Input::Key& k : in.keys) onKey(k);
    flyInput();
    if (!mouse) {
        drag_.reset();
        return;
    }
    for (const Input::Button& b : in.buttons) onButton(b);
    const bool moved = in.cursorDelta.x != 0.0 || in.cursorDelta.y != 0.0;
    if (drag_ && moved) {
        player_.stop();
        if (drag_->pan)
            camera_.pan(drag_->anchor, ndc(in.cursor), aspect());
        else if (camera_.mode() == render::CameraMode::Fly)
            camera_.look(in.cursorDelta.x, in.cursorDelta.y);
        else
            camera_.orbit(drag_->anchor, in.cursorDelta.x, in.cursorDelta.y);
    }
    if (in.scroll != 0.0) {
        player_.stop();
        camera_.zoom(pointUnder(in.cursor), in.scroll);
        requestPivot(in.cursor);  // the next steps zoom toward the exact point
    }
}

// A left press and release within a few screen units of each other is a
// click: it picks (the camera may have orbited by that much, no more).
void Viewer::onButton(const Input::Button& b) {
    const bool left = b.button == GLFW_MOUSE_BUTTON_LEFT && !(b.mods & GLFW_MOD_SHIFT);
    if (!b.pressed) {
        if (drag_ && drag_->button == b.button) drag_.reset();
        if (left && pressAt_ && glm::length(b.at - *pressAt_) <= 3.0) requestPick(b.at);
        if (left) pressAt_.reset();
        return;
    }
    if (left) pressAt_ = b.at;
    const bool pan = b.button == GLFW_MOUSE_BUTTON_RIGHT || b.button == GLFW_MOUSE_BUTTON_MIDDLE ||
                     (b.button == GLFW_MOUSE_BUTTON_LEFT && (b.mods & GLFW_MOD_SHIFT));
    if (b.button != GLFW_MOUSE_BUTTON_LEFT && !pan) return;
    drag_ = Drag{b.button, pan, pointUnder(b.at), targetPixel(b.at), renderer_.frameNumber()};
    requestPivot(b.at);  // its answer makes the anchor exact, a frame or two into the drag
}

void Viewer::flyInput() {
    const bool keys = !uiWantsKeyboard_ || !uiWantsKeyboard_();
    if (!keys || camera_.mode() != render::CameraMode::Fly) {
        camera_.setFlyInput(glm::dvec3(0.0));
        return;
    }
    auto axis = [&](int plus, int minus) { return double(window_.keyHeld(plus)) - double(window_.keyHeld(minus)); };
    const glm::dvec3 move(axis(GLFW_KEY_W, GLFW_KEY_S), axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q));
    if (move != glm::dvec3(0.0)) player_.stop();
    const bool fast = window_.keyHeld(GLFW_KEY_LEFT_SHIFT) || window_.keyHeld(GLFW_KEY_RIGHT_SHIFT);
    camera_.setFlyInput(move, fast ? 4.0 : 1.0);
}

void Viewer::onKey(const Input::Key& k) {
    auto preset = [&](render::CameraPreset p) {
        player_.stop();
        camera_.preset(p, aspect());
    };
    switch (k.key) {
        case GLFW_KEY_ESCAPE: window_.requestClose(); break;
        case GLFW_KEY_1: preset(render::CameraPreset::Birdseye); break;
        case GLFW_KEY_2: preset(render::CameraPreset::Oblique); break;
        case GLFW_KEY_3: preset(render::CameraPreset::Top); break;
        case GLFW_KEY_4: preset(render::CameraPreset::Street); break;
        case GLFW_KEY_F: player_.stop(); camera_.frameScene(aspect()); break;
        case GLFW_KEY_TAB:
            camera_.setMode(camera_.mode() == render::CameraMode::Fly ? render::CameraMode::Orbit
                                                                       : render::CameraMode::Fly);
            say(camera_.mode() == render::CameraMode::Fly ? "fly mode" : "orbit mode");
            break;
        case GLFW_KEY_K: recordKeyframe(); break;
        case GLFW_KEY_L:
            recorder_.toggleContinuous();
            say(recorder_.continuous() ? "recording the camera path" : "recording stopped");
            if (!recorder_.continuous()) savePath();
            break;
        case GLFW_KEY_P: togglePlayback(); break;
        case GLFW_KEY_F12: screenshotAsked_ = true; break;
        case GLFW_KEY_H: std::printf("%s\n", keyHelp()); break;
        default: break;
    }
}

glm::uvec2 Viewer::targetPixel(glm::dvec2 cursor) const {
    const glm::dvec2 size = window_.windowSize();
    const glm::dvec2 px = glm::floor(cursor / size * glm::dvec2(target_->width(), target_->height()));
    return glm::uvec2(glm::max(px, glm::dvec2(0.0)));
}

void Viewer::requestPick(glm::dvec2 cursor) {
    selectAt_ = targetPixel(cursor);
    selectAskedS_ = secondsNow();
    selectAskedFrame_ = frames_;
    picker_.pick(*selectAt_);
}

// A pick for the point under the cursor only (no selection); a click's
// pending pick answers that too, and is not replaced.
void Viewer::requestPivot(glm::dvec2 cursor) {
    if (!selectAt_) picker_.pick(targetPixel(cursor));
}

// A pick's answer, once its frame completed: the exact point under the
// cursor (a drag's anchor from its press); a click's selects (or clears).
void Viewer::takePick() {
    const std::optional<render::PickHit> hit = picker_.take();
    if (!hit || hit->frame < sceneSince_) return;  // from a frame of the scene before
    pivot_.update(*hit, camera_.origin());
    if (drag_ && !drag_->exact && drag_->pixel == hit->pixel && hit->frame > drag_->since && hit->point) {
        drag_->anchor = camera_.toWorld(*hit->point);
        drag_->exact = true;
    }
    if (selectAt_ != hit->pixel) return;
    if (hit->frame < streamPlacedSince_) {  // a streamed tile evicted since: its records may name another object now
        picker_.pick(hit->pixel);
        return;
    }
    selectAt_.reset();
    picker_.select(hit->object);
    say("picked pixel " + std::to_string(hit->pixel.x) + "," + std::to_string(hit->pixel.y) + ": " +
        (hit->object ? "object " + std::to_string(*hit->object) : std::string("nothing (ground or sky)")) +
        " (pick pass " + std::to_string(hit->gpuMs) + " ms GPU; answered " +
        std::to_string((secondsNow() - selectAskedS_) * 1000.0) + " ms, " +
        std::to_string(frames_ - selectAskedFrame_) + " frames after the click)");
    if (onSelect_) onSelect_(hit->object);
}

void Viewer::recordKeyframe() {
    std::string why;
    if (!recorder_.add(shown_, clockS_, &why)) {
        say(why);
        return;
    }
    say("keyframe " + std::to_string(recorder_.path().keyframes.size()) + " at " +
        std::to_string(recorder_.path().keyframes.back().time) + " s");
    savePath();
}

void Viewer::savePath() {
    if (recorder_.empty()) return;
    try {
        render::writeCameraPath(o_.recordPath, recorder_.path());
        say("camera path saved to " + o_.recordPath);
        pathUnsaved_ = false;
    } catch (const Error& e) {
        std::fprintf(stderr, "vedute-view: %s\n", e.what());
    }
}

void Viewer::togglePlayback() {
    if (player_.playing()) {
        player_.stop();
        say("playback stopped");
    } else if (!o_.cameraPath.empty()) {
        player_.start(render::loadCameraPath(o_.cameraPath));
        say("playing " + o_.cameraPath);
    } else if (!recorder_.empty()) {
        player_.start(recorder_.path());
        say("playing the recorded path");
    } else {
        say("no camera path to play: record one (K, L) or give --camera-path");
    }
}

std::string Viewer::nextScreenshotName() const {
    for (int i = 1;; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "vedute-view-%03d.png", i);
        if (!std::filesystem::exists(name)) return name;
    }
}

// Through the capture's code: the frame's read-back written as vedute-capture
// writes it; at a multiple of the window's size, or without the UI and the
// selection's highlight (unless --screenshot-ui), the same camera rendered
// again into a target of its own.
void Viewer::screenshot(const std::string& path) {
    if (auto s = renderer_.finish()) latest_ = s;
    const uint32_t k = o_.screenshotScale;
    const std::optional<uint32_t> selected = picker_.selected();
    const bool plain = !o_.screenshotUi && (uiInFrames_ || selected);
    if (k == 1 && !plain) {
        cli::writeFrame(path, *target_);
    } else {
        if (plain && uiInFrames_) uiInFrames_(false);
        if (plain) picker_.select(std::nullopt);
        render::OffscreenTarget big(ctx_, target_->width() * k, target_->height() * k, samples_);
        renderer_.renderOffscreen(big, *current_.buffers, shown_, style_);
        if (plain && uiInFrames_) uiInFrames_(true);
        picker_.select(selected);
        cli::writeFrame(path, big);
        ctx_.waitIdle();
    }
    say("wrote " + path + " (" + std::to_string(target_->width() * k) + "x" + std::to_string(target_->height() * k) +
        ")");
}

}  // namespace vedute::view
