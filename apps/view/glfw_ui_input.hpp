// The window's input (GLFW's events and key state) as the UI reads it,
// ui::UiInput: the window in points, the framebuffer scale (HiDPI), the
// frame's delta time, cursor, buttons (a press released before the frame
// still counts for one frame), wheel, the keys ImGui uses, modifiers, text.
#pragma once

#include "window.hpp"

#include "ui/ui_input.hpp"

#include <functional>

namespace vedute::view {

// keyHeld / buttonHeld: whether a GLFW key or mouse button is down now.
ui::UiInput toUiInput(const Input& in, double dt, glm::dvec2 windowSize, VkExtent2D framebufferSize,
                      const std::function<bool(int key)>& keyHeld, const std::function<bool(int button)>& buttonHeld);

}  // namespace vedute::view
