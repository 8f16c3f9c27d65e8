#include "window.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace vedute::view {

namespace {

std::string glfwReason() {
    const char* why = nullptr;
    glfwGetError(&why);
    return why ? why : "unknown reason";
}

Window& owner(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Window::Window(int width, int height, const std::string& title) {
    if (!glfwInit())
        throw Error("cannot open a window: " + glfwReason() + " (no display? set DISPLAY, or run under xvfb-run)",
                    kExitNoDisplay);
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw Error("cannot open a window: GLFW finds no Vulkan loader", kExitNoDisplay);
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = glfwReason();
        glfwTerminate();
        throw Error("cannot open a window: " + why, kExitNoDisplay);
    }
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, onKey);
    glfwSetMouseButtonCallback(window_, onButton);
    glfwSetScrollCallback(window_, onScroll);
    glfwSetCursorPosCallback(window_, onCursor);
    glfwSetCharCallback(window_, onChar);
    glfwSetDropCallback(window_, onDrop);
    glfwGetCursorPos(window_, &lastCursor_.x, &lastCursor_.y);
    input_.cursor = lastCursor_;
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<const char*> Window::requiredInstanceExtensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names) throw Error("cannot open a window: no Vulkan surface for this display (" + glfwReason() + ")",
                            kExitNoDisplay);
    return {names, names + n};
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

VkExtent2D Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

glm::dvec2 Window::windowSize() const {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    return {double(std::max(w, 1)), double(std::max(h, 1))};
}

double Window::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return std::isfinite(x) && x > 0.0f ? double(x) : 1.0;
}

void Window::setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

double Window::pollEvents() {
    glfwPollEvents();
    // Minimised: sleep until something happens. Windows and Wayland report
    // a 0 x 0 framebuffer; X11 keeps the size and only says iconified.
    const auto hidden = [this] {
        const VkExtent2D fb = framebufferSize();
        return fb.width == 0 || fb.height == 0 || glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE;
    };
    if (!hidden()) return 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    while (hidden() && !shouldClose()) glfwWaitEvents();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool Window::keyHeld(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool Window::buttonHeld(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }

Input Window::takeInput() {
    Input out = std::move(input_);
    input_ = Input{};
    input_.cursor = out.cursor;
    return out;
}

void Window::onKey(GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_PRESS) owner(w).input_.keys.push_back({key, mods});
}

void Window::onButton(GLFWwindow* w, int button, int action, int mods) {
    Window& self = owner(w);
    self.input_.buttons.push_back({button, mods, action == GLFW_PRESS, self.input_.cursor});
}

void Window::onScroll(GLFWwindow* w, double dx, double dy) {
    owner(w).input_.scroll += dy;
    owner(w).input_.scrollX += dx;
}

void Window::onChar(GLFWwindow* w, unsigned int codepoint) { owner(w).input_.text.push_back(codepoint); }

void Window::onDrop(GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) owner(w).input_.drops.emplace_back(paths[i]);
}

void Window::onCursor(GLFWwindow* w, double x, double y) {
    Window& self = owner(w);
    const glm::dvec2 p(x, y);
    self.input_.cursorDelta += p - self.lastCursor_;
    self.input_.cursor = p;
    self.lastCursor_ = p;
}

Surface::Surface(VkInstance instance, const Window& window) : instance_(instance) {
    vk::check(glfwCreateWindowSurface(instance, window.get(), nullptr, &surface_), "glfwCreateWindowSurface");
}

Surface::~Surface() { vkDestroySurfaceKHR(instance_, surface_, nullptr); }

}  // namespace vedute::view
