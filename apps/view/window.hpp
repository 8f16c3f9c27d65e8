// The viewer's window (GLFW, no client API: Vulkan presents into it), its
// Vulkan surface, and the input gathered between frames. Only vedute-view
// links GLFW: capture and bench stay headless.
//
// Input comes through GLFW callbacks installed here; a UI library's GLFW
// backend installed later (Dear ImGui's chains to the callbacks it finds)
// sees every event first and says through Viewer::setInputClaim whether it
// keeps the mouse or the keyboard.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/vec2.hpp>

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace vedute::view {

inline constexpr int kExitNoDisplay = 6;  // no window can be opened (no display)

// What happened since the last takeInput(): presses in order, wheel steps,
// the cursor (window coordinates: screen units, not pixels on HiDPI).
struct Input {
    struct Key {
        int key, mods;  // GLFW_KEY_*, GLFW_MOD_*
    };
    struct Button {
        int button, mods;
        bool pressed;  // else released
        glm::dvec2 at;
    };
    std::vector<Key> keys;
    std::vector<Button> buttons;
    double scroll = 0.0;
    glm::dvec2 cursor{0.0}, cursorDelta{0.0};
    double scrollX = 0.0;         // horizontal wheel steps
    std::vector<uint32_t> text;   // Unicode characters typed (for a UI's text fields)
    std::vector<std::string> drops;  // files dropped onto the window (paths, in the order given)
};

class Window {
public:
    // Throws vedute::Error (kExitNoDisplay) when GLFW or the display fails.
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // The instance extensions a surface on this display needs.
    static std::vector<const char*> requiredInstanceExtensions();

    GLFWwindow* get() const { return window_; }
    bool shouldClose() const;
    void requestClose();
    VkExtent2D framebufferSize() const;  // pixels (HiDPI: more than the window size)
    glm::dvec2 windowSize() const;       // screen units, what the cursor is measured in
    double contentScale() const;         // the display's DPI over the platform's default (X11: Xft.dpi / 96)
    void setSize(int width, int height);
    // Polls events; while the window is minimised (no pixels, or iconified)
    // waits for events instead of spinning, until it is back or closed.
    // Returns the seconds it waited (0: it was not minimised).
    double pollEvents();
    bool keyHeld(int key) const;
    bool buttonHeld(int button) const;
    Input takeInput();  // and starts gathering the next

private:
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void onButton(GLFWwindow* w, int button, int action, int mods);
    static void onScroll(GLFWwindow* w, double dx, double dy);
    static void onCursor(GLFWwindow* w, double x, double y);
    static void onChar(GLFWwindow* w, unsigned int codepoint);
    static void onDrop(GLFWwindow* w, int count, const char** paths);

    GLFWwindow* window_ = nullptr;
    Input input_;
    glm::dvec2 lastCursor_{0.0};
};

// The window's VkSurfaceKHR, destroyed before the instance.
class Surface {
public:
    Surface(VkInstance instance, const Window& window);
    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR get() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

}  // namespace vedute::view
