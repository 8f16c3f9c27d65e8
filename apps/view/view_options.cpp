#include "view_options.hpp"

#include "core/error.hpp"
#include "image/image_io.hpp"
#include "render/camera_path_file.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace vedute::view {

namespace {

const char* kKeys =
    "Keys: left drag orbits about the point under the cursor (fly mode: looks around), right or\n"
    "middle drag (or shift + left) pans, the wheel zooms toward the cursor; Tab switches orbit and fly\n"
    "mode (W A S D move, Q E down and up, shift faster); 1 bird's-eye, 2 oblique, 3 top (orthographic),\n"
    "4 street level; F frames the city; K records a keyframe, L records continuously (again: stops),\n"
    "P plays the camera path (again: stops); F12 writes a screenshot; H prints this; Esc quits.\n"
    "F1 shows the style panel, F2 the statistics; a left click (no drag) on a building selects it.\n"
    "A model file dropped onto the window loads in the background (the first, if several) and replaces the scene.";

VkPresentModeKHR parsePresentMode(const std::string& s) {
    if (s == "fifo") return VK_PRESENT_MODE_FIFO_KHR;
    if (s == "mailbox") return VK_PRESENT_MODE_MAILBOX_KHR;
    if (s == "immediate") return VK_PRESENT_MODE_IMMEDIATE_KHR;
    throw Error("--present: must be fifo, mailbox or immediate (got " + s + ")");
}

}  // namespace

const char* keyHelp() { return kKeys; }

cli::Parser makeViewParser() {
    cli::Parser p("vedute-view", "[options]",
                  std::string("Shows a synthetic city (or a loaded model) in a window, drawn by the same renderer as\n"
                              "vedute-capture, with a camera you move.\n\n") + kKeys);
    p.section("City");
    cli::addBuildingsOption(p);
    cli::addCityOptions(p);
    p.section("Camera (the first view)");
    cli::addCameraOptions(p);
    p.section("Window");
    cli::addImageOptions(p, {1280, 720, 4});
    cli::addStyleOption(p);
    p.option("present", "fifo|mailbox|immediate", "fifo",
             "present mode (fifo: in step with the display; falls back to fifo with a warning)");
    p.section("Screenshots and camera paths");
    p.option("screenshot", "FILE", "", "on exit, write the last frame as vedute-capture would (.png, .jpg, .tif, .exr)");
    p.option("screenshot-scale", "K", "1", "screenshots (F12, --screenshot) at K times the window's size (1..8)");
    p.option("camera-path", "FILE", "", "camera path JSON (format: README) that P plays");
    p.flag("play", "play --camera-path at once");
    p.option("record-path", "FILE", "vedute-path.json", "where K and L save the recorded camera path");
    p.section("Scripted runs (tests, demos)");
    p.option("frames", "N", "0",
             "quit after N frames (0: when the window is closed); frames drawn while a scene loads are not counted, "
             "and scripted input (--*-at) waits for loads too");
    p.option("resize-at", "FRAME:WxH,...", "", "resize the window after FRAME frames to W x H (screen units)");
    p.option("keys-at", "FRAME:KEY,...", "", "press KEY after FRAME frames (0-9, A-Z, F1-F12, TAB, ESC), e.g. 2:K,5:2,9:F12");
    p.section("Style panel and statistics");
    p.flag("no-ui", "no style panel, statistics or selection window (frames exactly as vedute-capture's)");
    p.flag("stats", "the statistics overlay open at start (F2 toggles it)");
    p.option("ui-scale", "S", "0", "the panel's and overlays' size (0.5..4; 0: the display's content scale, "
                                   "e.g. 2 where Xft.dpi is 192)");
    p.flag("screenshot-ui", "screenshots (F12, --screenshot) with the panel and overlay in them (else left out)");
    p.option("style-replace-at", "FRAME:FILE,...", "",
             "after FRAME frames write FILE over the --style file, as an editor would (tests of reloading)");
    p.option("click-at", "FRAME:X:Y,...", "", "click (left, no drag) at X, Y (screen units) after FRAME frames");
    p.option("pan-at", "FRAME:X0:Y0:X1:Y1,...", "",
             "drag with the right button (pan) from X0, Y0 to X1, Y1 over the 4 frames after FRAME, released at the 5th");
    p.option("drop-at", "FRAME:FILE,...", "", "drop FILE (a model) onto the window after FRAME frames");
    p.option("drawn-frames", "N", "0",
             "quit after N frames drawn, those while loading included (a close during a load: it is cancelled)");
    p.section("Streaming (a tileset larger than memory)");
    cli::addStreamOptions(p);
    p.section("Culling and edges (baselines)");
    cli::addRenderSwitches(p);
    p.flag("no-pipeline-warmup", "no throwaway frames of a tiny city while the first scene loads (they make\n"
                                 "                            lavapipe compile every shader then; without: the scene's first frames do)");
    p.section("Device");
    cli::addDeviceOptions(p);
    return p;
}

std::vector<ScriptedResize> parseResizes(const std::string& s) {
    std::vector<ScriptedResize> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
        ScriptedResize r;
        unsigned long long frame = 0;
        int w = 0, h = 0;
        char colon = 0, x = 0, extra = 0;
        std::istringstream one(item);
        if (!(one >> frame >> colon >> w >> x >> h) || colon != ':' || (x != 'x' && x != 'X') || (one >> extra) ||
            w < 1 || h < 1 || w > 16384 || h > 16384)
            throw Error("--resize-at: expected FRAME:WxH with W and H in 1..16384 (got '" + item + "')");
        if (!out.empty() && frame <= out.back().frame)
            throw Error("--resize-at: frames must increase (got '" + item + "')");
        r.frame = frame;
        r.width = w;
        r.height = h;
        out.push_back(r);
    }
    return out;
}

namespace {
int keyCode(const std::string& name) {
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
    if (name == "TAB") return GLFW_KEY_TAB;
    if (name == "ESC") return GLFW_KEY_ESCAPE;
    if (name.size() >= 2 && name.size() <= 3 && name[0] == 'F') {
        const int n = std::atoi(name.c_str() + 1);
        if (n >= 1 && n <= 12 && name.find_first_not_of("0123456789", 1) == std::string::npos) return GLFW_KEY_F1 + n - 1;
    }
    return 0;
}

// "FRAME:REST" items of a comma list, frames not decreasing; `option` names the error.
template <class Item, class Parse>
std::vector<Item> parseFrameList(const std::string& s, const char* option, const char* form, Parse parseRest) {
    std::vector<Item> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
        const size_t colon = item.find(':');
        char* end = nullptr;
        const unsigned long long frame = colon == std::string::npos ? 0 : std::strtoull(item.c_str(), &end, 10);
        Item one;
        if (colon == std::string::npos || colon == 0 || end != item.c_str() + colon ||
            !parseRest(item.substr(colon + 1), one))
            throw Error(std::string(option) + ": expected " + form + " (got '" + item + "')");
        one.frame = frame;
        if (!out.empty() && frame < out.back().frame)
            throw Error(std::string(option) + ": frames must not decrease (got '" + item + "')");
        out.push_back(std::move(one));
    }
    return out;
}
}  // namespace

std::vector<ScriptedKey> parseKeys(const std::string& s) {
    return parseFrameList<ScriptedKey>(s, "--keys-at", "FRAME:KEY with KEY one of 0-9, A-Z, F1-F12, TAB, ESC",
                                       [](const std::string& rest, ScriptedKey& k) {
                                           k.key = keyCode(rest);
                                           return k.key != 0;
                                       });
}

std::vector<ScriptedStyleWrite> parseStyleWrites(const std::string& s) {
    return parseFrameList<ScriptedStyleWrite>(s, "--style-replace-at", "FRAME:FILE", [](const std::string& rest,
                                                                                      ScriptedStyleWrite& w) {
        w.from = rest;
        return !rest.empty();
    });
}

std::vector<ScriptedClick> parseClicks(const std::string& s) {
    return parseFrameList<ScriptedClick>(s, "--click-at", "FRAME:X:Y with X, Y >= 0", [](const std::string& rest,
                                                                                       ScriptedClick& c) {
        std::istringstream one(rest);
        char colon = 0, extra = 0;
        return bool(one >> c.x >> colon >> c.y) && colon == ':' && !(one >> extra) && c.x >= 0.0 && c.y >= 0.0;
    });
}

std::vector<ScriptedPan> parsePans(const std::string& s) {
    return parseFrameList<ScriptedPan>(s, "--pan-at", "FRAME:X0:Y0:X1:Y1 with every coordinate >= 0",
                                       [](const std::string& rest, ScriptedPan& d) {
        std::istringstream one(rest);
        char c1 = 0, c2 = 0, c3 = 0, extra = 0;
        return bool(one >> d.x0 >> c1 >> d.y0 >> c2 >> d.x1 >> c3 >> d.y1) && c1 == ':' && c2 == ':' && c3 == ':' &&
               !(one >> extra) && std::min({d.x0, d.y0, d.x1, d.y1}) >= 0.0;
    });
}

std::vector<ScriptedDrop> parseDrops(const std::string& s) {
    return parseFrameList<ScriptedDrop>(s, "--drop-at", "FRAME:FILE", [](const std::string& rest, ScriptedDrop& d) {
        d.file = rest;
        return !rest.empty();
    });
}

ViewOptions readViewOptions(const cli::Parser& p) {
    ViewOptions o;
    o.device = cli::readDeviceOptions(p);
    o.city = cli::readCityOptions(p);
    o.image = cli::readImageOptions(p);
    o.camera = cli::readCameraOptions(p);
    o.switches = cli::readRenderSwitches(p);
    cli::checkStrokePath(o.switches.strokePath, o.image.msaa);
    o.stream = cli::readStreamOptions(p, o.city.model);
    if (o.stream.enabled && o.switches.cull != cli::CullMode::GpuDriven)
        throw Error("--stream: needs GPU culling (drop --no-cull/--cpu-cull)");
    o.present = parsePresentMode(p.str("present"));
    o.frames = uint64_t(p.integer("frames", 0, INT64_MAX));
    o.screenshot = p.str("screenshot");
    if (!o.screenshot.empty()) image::checkImageOutput(o.screenshot);
    o.screenshotScale = uint32_t(p.integer("screenshot-scale", 1, 8));
    if (std::max(o.image.width, o.image.height) * o.screenshotScale > 16384)
        throw Error("--screenshot-scale: the screenshot would be over 16384 pixels wide or high");
    o.resizes = parseResizes(p.str("resize-at"));
    o.keys = parseKeys(p.str("keys-at"));
    o.cameraPath = p.str("camera-path");
    o.play = p.isSet("play");
    if (o.play && o.cameraPath.empty()) throw Error("--play: needs --camera-path FILE");
    if (!o.cameraPath.empty()) (void)render::loadCameraPath(o.cameraPath);  // a broken file fails now
    o.recordPath = p.str("record-path");
    o.style = cli::readStyle(p);
    o.noUi = p.isSet("no-ui");
    o.pipelineWarmUp = !p.isSet("no-pipeline-warmup");
    o.statsAtStart = p.isSet("stats");
    o.uiScale = float(p.real("ui-scale", 0.0, 4.0));
    if (o.uiScale > 0.0f && o.uiScale < 0.5f) throw Error("--ui-scale: " + std::to_string(o.uiScale) +
                                                          " is below 0.5 (0 takes the display's)");
    o.screenshotUi = p.isSet("screenshot-ui");
    if (o.screenshotUi && o.noUi) throw Error("--screenshot-ui: there is no UI with --no-ui");
    if (o.screenshotUi && o.screenshotScale != 1)
        throw Error("--screenshot-ui: only at --screenshot-scale 1 (the UI is laid out for the window)");
    // A style file (not a built-in name, which loadStyle tells by its having no '/' or '.') is watched.
    const std::string style = p.str("style");
    if (style.find_first_of("/.") != std::string::npos) o.styleFile = style;
    o.styleWrites = parseStyleWrites(p.str("style-replace-at"));
    if (!o.styleWrites.empty() && o.styleFile.empty())
        throw Error("--style-replace-at: needs --style FILE (the file to write over)");
    o.clicks = parseClicks(p.str("click-at"));
    o.drops = parseDrops(p.str("drop-at"));
    o.pans = parsePans(p.str("pan-at"));
    o.drawnFrames = uint64_t(p.integer("drawn-frames", 0, INT64_MAX));
    return o;
}

}  // namespace vedute::view
