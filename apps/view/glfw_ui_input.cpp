#include "glfw_ui_input.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <utility>

namespace vedute::view {

namespace {

// The GLFW keys the UI reads (text editing, navigation), as ui::UiKey.
constexpr std::pair<int, ui::UiKey> kKeys[] = {
    {GLFW_KEY_TAB, ui::UiKey::Tab},           {GLFW_KEY_LEFT, ui::UiKey::Left},
    {GLFW_KEY_RIGHT, ui::UiKey::Right},       {GLFW_KEY_UP, ui::UiKey::Up},
    {GLFW_KEY_DOWN, ui::UiKey::Down},         {GLFW_KEY_PAGE_UP, ui::UiKey::PageUp},
    {GLFW_KEY_PAGE_DOWN, ui::UiKey::PageDown}, {GLFW_KEY_HOME, ui::UiKey::Home},
    {GLFW_KEY_END, ui::UiKey::End},           {GLFW_KEY_INSERT, ui::UiKey::Insert},
    {GLFW_KEY_DELETE, ui::UiKey::Delete},     {GLFW_KEY_BACKSPACE, ui::UiKey::Backspace},
    {GLFW_KEY_SPACE, ui::UiKey::Space},       {GLFW_KEY_ENTER, ui::UiKey::Enter},
    {GLFW_KEY_ESCAPE, ui::UiKey::Escape},     {GLFW_KEY_KP_ENTER, ui::UiKey::KeypadEnter},
    {GLFW_KEY_A, ui::UiKey::A},               {GLFW_KEY_C, ui::UiKey::C},
    {GLFW_KEY_V, ui::UiKey::V},               {GLFW_KEY_X, ui::UiKey::X},
    {GLFW_KEY_Y, ui::UiKey::Y},               {GLFW_KEY_Z, ui::UiKey::Z},
};

bool pressedNow(const Input& in, int key) {
    return std::any_of(in.keys.begin(), in.keys.end(), [&](const Input::Key& k) { return k.key == key; });
}

}  // namespace

ui::UiInput toUiInput(const Input& in, double dt, glm::dvec2 windowSize, VkExtent2D framebufferSize,
                      const std::function<bool(int key)>& keyHeld, const std::function<bool(int button)>& buttonHeld) {
    ui::UiInput u;
    u.displaySize = glm::vec2(windowSize);
    u.framebufferScale = glm::vec2(float(double(framebufferSize.width) / windowSize.x),
                                   float(double(framebufferSize.height) / windowSize.y));
    u.deltaTime = dt;
    u.mousePos = glm::vec2(in.cursor);
    u.mouseInWindow = in.cursor.x >= 0.0 && in.cursor.y >= 0.0 && in.cursor.x < windowSize.x && in.cursor.y < windowSize.y;
    // A press released before this frame still counts as down for one frame
    // (a quick click between two polls is not lost).
    const int buttons[3] = {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE};
    for (size_t i = 0; i < 3; ++i) {
        u.mouseDown[i] = buttonHeld(buttons[i]);
        for (const Input::Button& b : in.buttons) u.mouseDown[i] = u.mouseDown[i] || (b.pressed && b.button == buttons[i]);
    }
    u.wheel = glm::vec2(float(in.scrollX), float(in.scroll));
    for (const auto& [glfw, key] : kKeys) u.keysDown[size_t(key)] = keyHeld(glfw) || pressedNow(in, glfw);
    u.ctrl = keyHeld(GLFW_KEY_LEFT_CONTROL) || keyHeld(GLFW_KEY_RIGHT_CONTROL);
    u.shift = keyHeld(GLFW_KEY_LEFT_SHIFT) || keyHeld(GLFW_KEY_RIGHT_SHIFT);
    u.alt = keyHeld(GLFW_KEY_LEFT_ALT) || keyHeld(GLFW_KEY_RIGHT_ALT);
    u.super = keyHeld(GLFW_KEY_LEFT_SUPER) || keyHeld(GLFW_KEY_RIGHT_SUPER);
    u.text = in.text;
    return u;
}

}  // namespace vedute::view
