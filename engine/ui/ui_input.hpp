// What the viewer's UI reads of the window each frame, independent of the
// windowing library (the viewer fills it from GLFW; tests fill it by hand).
#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace vedute::ui {

// The keys the UI uses (text editing and navigation).
enum class UiKey : int {
    Tab, Left, Right, Up, Down, PageUp, PageDown, Home, End, Insert, Delete, Backspace, Space, Enter, Escape,
    KeypadEnter, A, C, V, X, Y, Z,
    Count
};
inline constexpr int kUiKeyCount = int(UiKey::Count);

struct UiInput {
    glm::vec2 displaySize{0.0f};       // the window in points (GLFW: glfwGetWindowSize)
    glm::vec2 framebufferScale{1.0f};  // pixels per point (framebuffer size / window size: HiDPI)
    double deltaTime = 1.0 / 60.0;     // seconds since the last frame
    bool mouseInWindow = false;
    glm::vec2 mousePos{0.0f};          // points from the window's top left
    std::array<bool, 3> mouseDown{};   // left, right, middle
    glm::vec2 wheel{0.0f};             // scrolled this frame (y: vertical, x: horizontal)
    std::array<bool, kUiKeyCount> keysDown{};
    bool ctrl = false, shift = false, alt = false, super = false;
    std::vector<uint32_t> text;        // Unicode characters typed this frame

    void press(UiKey k, bool down = true) { keysDown[size_t(k)] = down; }
};

}  // namespace vedute::ui
