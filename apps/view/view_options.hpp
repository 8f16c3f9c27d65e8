// vedute-view's options: the groups it shares with vedute-capture and
// vedute-bench (city, camera, image, style, culling switches, device; the
// same parsing code, apps/common) and its own (presenting, scripted runs,
// screenshots, camera paths).
#pragma once

#include "common/app_options.hpp"
#include "common/camera_options.hpp"
#include "common/cli.hpp"
#include "common/render_switches.hpp"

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

}  // namespace vedute::view
