// A window manager's one act, for the viewer's minimise test on Xvfb (which
// has none): sets the ICCCM WM_STATE of the top-level window named NAME to
// Iconic or Normal, as a window manager does when it minimises or restores
// it; GLFW reads the property (glfwGetWindowAttrib GLFW_ICONIFIED) and is
// woken by its PropertyNotify.
//   x11_window_state NAME iconic|normal   (waits up to 10 s for the window)
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

namespace {

Window findNamed(Display* d, Window w, const char* name) {
    char* n = nullptr;
    if (XFetchName(d, w, &n) && n) {
        const bool match = std::strcmp(n, name) == 0;
        XFree(n);
        if (match) return w;
    }
    Window root = 0, parent = 0, *children = nullptr;
    unsigned count = 0;
    if (!XQueryTree(d, w, &root, &parent, &children, &count)) return 0;
    Window found = 0;
    for (unsigned i = 0; i < count && !found; ++i) found = findNamed(d, children[i], name);
    if (children) XFree(children);
    return found;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 || (std::strcmp(argv[2], "iconic") != 0 && std::strcmp(argv[2], "normal") != 0)) {
        std::fprintf(stderr, "usage: x11_window_state NAME iconic|normal\n");
        return 2;
    }
    Display* d = XOpenDisplay(nullptr);
    if (!d) {
        std::fprintf(stderr, "x11_window_state: cannot open the display\n");
        return 1;
    }
    Window w = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!(w = findNamed(d, DefaultRootWindow(d), argv[1])) && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!w) {
        std::fprintf(stderr, "x11_window_state: no window named %s\n", argv[1]);
        XCloseDisplay(d);
        return 1;
    }
    const Atom wmState = XInternAtom(d, "WM_STATE", False);
    const long state[2] = {std::strcmp(argv[2], "iconic") == 0 ? IconicState : NormalState, None};
    XChangeProperty(d, w, wmState, wmState, 32, PropModeReplace, reinterpret_cast<const unsigned char*>(state), 2);
    XSync(d, False);
    XCloseDisplay(d);
    return 0;
}
