#include "view_ui.hpp"

#include "glfw_ui_input.hpp"
#include "object_info.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace vedute::view {

namespace {

bool pressedNow(const Input& in, int key) {
    return std::any_of(in.keys.begin(), in.keys.end(), [&](const Input::Key& k) { return k.key == key; });
}

std::string pixels(glm::vec4 r, glm::vec2 scale) {
    char s[96];
    std::snprintf(s, sizeof s, "%.0f,%.0f-%.0f,%.0f", double(r.x * scale.x), double(r.y * scale.y),
                  double(r.z * scale.x), double(r.w * scale.y));
    return s;
}

}  // namespace

namespace {

// The UI's scale: as asked, or the display's content scale beyond what the
// framebuffer already has (macOS: a 2x framebuffer and content scale 2 is 1;
// X11 with Xft.dpi 192: the same framebuffer, content scale 2 is 2).
float uiScaleFor(const ViewOptions& o, const Window& window) {
    if (o.uiScale > 0.0f) return o.uiScale;
    const double framebuffer = double(window.framebufferSize().width) / window.windowSize().x;
    return std::clamp(float(window.contentScale() / std::max(framebuffer, 1e-3)), 0.5f, 4.0f);
}

}  // namespace

ViewUi::ViewUi(Viewer& viewer, Window& window, const ViewOptions& o)
    : viewer_(viewer),
      window_(window),
      o_(o),
      ui_(viewer.renderer(), {.panelOpen = false, .statsOpen = o.statsAtStart, .scale = uiScaleFor(o, window)}) {
    if (ui_.scale() != 1.0f) say("UI scale " + std::to_string(ui_.scale()));
    if (!o.styleFile.empty()) {
        ui_.watchStyleFile(o.styleFile);
        ui_.panel().filePath() = o.styleFile;
    }
    viewer.setFrameCallback([this](const Input& in, double dt, render::Style& style,
                                   const std::optional<render::FrameStats>& latest) { frame(in, dt, style, latest); });
    viewer.setInputClaim([this] { return ui_.wantsMouse(); }, [this] { return ui_.wantsKeyboard(); });
    viewer.setUiInFrames([this](bool on) { ui_.setDrawnInFrames(on); });
    viewer.setSelectionCallback([this](std::optional<uint32_t> object) {
        if (object) ui_.showObject(describeObject(viewer_.scene(), *object, viewer_.streamer()));
        else ui_.showObject(std::nullopt);
    });
    viewer.setLoadCallback([this](const Viewer::LoadEvent& e) {
        if (e.kind == Viewer::LoadEvent::Kind::Started) ui_.showLoadError("");
        if (e.kind == Viewer::LoadEvent::Kind::Failed) ui_.showLoadError(e.error);
    });
}

void ViewUi::say(const std::string& line) const {
    if (!o_.device.quiet) std::printf("vedute-view: %s\n", line.c_str());
}

ui::UiInput ViewUi::uiInput(const Input& in, double dt) const {
    return toUiInput(in, dt, window_.windowSize(), window_.framebufferSize(),
                     [this](int k) { return window_.keyHeld(k); }, [this](int b) { return window_.buttonHeld(b); });
}

void ViewUi::frame(const Input& in, double dt, render::Style& style, const std::optional<render::FrameStats>& latest) {
    if (pressedNow(in, GLFW_KEY_F1)) ui_.setPanelOpen(!ui_.panelOpen());
    if (pressedNow(in, GLFW_KEY_F2)) ui_.setStatsOpen(!ui_.statsOpen());
    const std::optional<LoadStatus> loading = viewer_.loading();
    if (loading) ui_.showLoading(ui::LoadProgress{loading->name, loading->fraction});
    else ui_.showLoading(std::nullopt);
    ui_.frame(uiInput(in, dt), style, latest);
    // Reloads and their errors, loads and saves: the panel's line, printed too.
    if (ui_.panel().message() != lastMessage_) {
        lastMessage_ = ui_.panel().message();
        if (!lastMessage_.empty()) say(lastMessage_);
    }
}

void ViewUi::sayLayout() const {
    const VkExtent2D fb = window_.framebufferSize();
    const glm::dvec2 size = window_.windowSize();
    const glm::vec2 scale(float(double(fb.width) / size.x), float(double(fb.height) / size.y));
    if (ui_.panelOpen()) say("style panel at " + pixels(ui_.panel().rect(), scale) + " (pixels)");
    if (ui_.statsOpen()) say("statistics at " + pixels(ui_.stats().rect(), scale) + " (pixels)");
    if (!ui_.loadError().empty())
        say("load error at " + pixels(ui_.loadWindow().rect(), scale) + " (pixels): " + ui_.loadError());
    if (!ui_.shownObject()) return;
    say("selection window at " + pixels(ui_.objectWindow().rect(), scale) + " (pixels): " + ui_.shownObject()->title);
    for (const auto& [name, value] : ui_.shownObject()->rows) say("  " + name + ": " + value);
}

}  // namespace vedute::view
