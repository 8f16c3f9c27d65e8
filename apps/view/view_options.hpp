// vedute-view's options: the groups it shares with vedute-capture and
// vedute-bench (city, camera, image, style, culling switches, device; the
// same parsing code, apps/common) and its own (presenting, scripted runs,
// screenshots, camera paths).
#pragma once

#include "common/app_options.hpp"
#include "common/camera_options.hpp"
#include "common/cli.hpp"
#include "common/render_switches.hpp"
#include "common/stream_options.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::view {

// --resize-at FRAME:WxH: after that many frames the window is resized (tests).
struct ScriptedResize {
    uint64_t frame = 0;
    int width = 0, height = 0;
};

// --keys-at FRAME:KEY: after that many frames the key is pressed (tests,
// demos), handled as a real press.
struct ScriptedKey {
    uint64_t frame = 0;
    int key = 0;  // GLFW_KEY_*
};

// --style-replace-at FRAME:FILE: after that many frames FILE's contents are
// written over the --style file, as an editor saving it would (tests of the
// reload on change: deterministic, through the same watcher).
struct ScriptedStyleWrite {
    uint64_t frame = 0;
    std::string from;
};

// --click-at FRAME:X:Y: after that many frames a left click (press and
// release, no drag) at X, Y (screen units from the top left): picking.
struct ScriptedClick {
    uint64_t frame = 0;
    double x = 0.0, y = 0.0;
};

// --pan-at FRAME:X0:Y0:X1:Y1: the right button pressed at (X0, Y0) at that
// frame, the cursor moved to (X1, Y1) over the next kPanSteps frames, then
// released: a pan drag as the mouse does it.
struct ScriptedPan {
    static constexpr uint64_t kPanSteps = 4;
    uint64_t frame = 0;
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

// --drop-at FRAME:FILE: after that many frames FILE is dropped onto the
// window, as a file manager would (tests of loading: the same handling).
struct ScriptedDrop {
    uint64_t frame = 0;
    std::string file;
};

struct ViewOptions {
    cli::CityOptions city;
    cli::CameraOptions camera;
    cli::ImageOptions image;  // the window's size (screen units) and the samples
    cli::RenderSwitches switches;
    cli::DeviceOptions device;
    render::Style style;
    VkPresentModeKHR present = VK_PRESENT_MODE_FIFO_KHR;
    uint64_t frames = 0;         // 0: until the window is closed
    std::string screenshot;      // written from the last frame on exit
    uint32_t screenshotScale = 1;
    std::vector<ScriptedResize> resizes;  // by frame
    std::vector<ScriptedKey> keys;        // by frame
    std::string cameraPath;      // played back with P (or at once with --play)
    bool play = false;
    std::string recordPath = "vedute-path.json";  // where K and L record to
    // The UI (view_ui.hpp): off with --no-ui; the statistics open at start;
    // screenshots with the UI in them; the --style file, watched (empty: a
    // built-in style).
    bool noUi = false, statsAtStart = false, screenshotUi = false;
    float uiScale = 0.0f;  // 0: the window's content scale over its framebuffer scale
    std::string styleFile;
    std::vector<ScriptedStyleWrite> styleWrites;  // by frame
    std::vector<ScriptedClick> clicks;            // by frame
    std::vector<ScriptedDrop> drops;              // by frame
    std::vector<ScriptedPan> pans;                // by frame
    uint64_t drawnFrames = 0;  // --drawn-frames: quit after this many frames, loading or not (0: no limit)
    // After the first frame, throwaway frames of a tiny city while the scene
    // loads (render/pipeline_warmup.hpp); off: --no-pipeline-warmup.
    bool pipelineWarmUp = true;
    cli::StreamOptions stream;  // --stream: the --model tileset streamed within its budgets
};

cli::Parser makeViewParser();
const char* keyHelp();  // the keys and mouse, for --help and H
// Reads and checks everything cheap before a window opens; throws
// vedute::Error with the option's one-line message.
ViewOptions readViewOptions(const cli::Parser& p);

// "40:640x480,80:800x600" (frames increasing).
std::vector<ScriptedResize> parseResizes(const std::string& s);
// "2:K,5:2,9:F12" (frames not decreasing); keys 0-9, A-Z, F1-F12, TAB, ESC.
std::vector<ScriptedKey> parseKeys(const std::string& s);

// "3:b.json,6:c.json" (frames not decreasing).
std::vector<ScriptedStyleWrite> parseStyleWrites(const std::string& s);
// "4:160:100,9:10:10" (frames not decreasing; X, Y >= 0).
std::vector<ScriptedClick> parseClicks(const std::string& s);
// "3:city.json,9:other.glb" (frames not decreasing).
std::vector<ScriptedDrop> parseDrops(const std::string& s);
// "5:320:200:400:260" (frames not decreasing).
std::vector<ScriptedPan> parsePans(const std::string& s);

}  // namespace vedute::view
