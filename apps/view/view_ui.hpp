// vedute-view's UI: the style panel and the stats overlay (engine/ui, Dear
// ImGui) over the city, plugged into the viewer through its hooks. Each
// frame the window's input becomes ui::UiInput (points, framebuffer scale,
// delta time, mouse, wheel, keys, text) and reaches the UI before the
// camera; F1 shows or hides the panel, F2 the statistics. The --style file
// is watched (a reload or a parse error is the panel's one line, also
// printed); screenshots leave the UI out unless --screenshot-ui. A pick
// opens the selection window with what the scene knows of the object. A
// background load shows its progress bar; a failed one its error, until
// dismissed or the next load; a new scene closes the selection window.
#pragma once

#include "view_options.hpp"
#include "viewer.hpp"
#include "window.hpp"

#include "ui/ui.hpp"

#include <functional>
#include <string>

namespace vedute::view {

class ViewUi {
public:
    ViewUi(Viewer& viewer, Window& window, const ViewOptions& o);
    // After the run: where the open panel and overlay were (pixels), for
    // scripted runs that compare screenshots with and without the UI, and
    // what the selection window lists ("  name: value" lines).
    void sayLayout() const;

private:
    void frame(const Input& in, double dt, render::Style& style, const std::optional<render::FrameStats>& latest);
    ui::UiInput uiInput(const Input& in, double dt) const;
    void say(const std::string& line) const;

    Viewer& viewer_;
    Window& window_;
    const ViewOptions& o_;
    ui::Ui ui_;
    std::string lastMessage_;
};

}  // namespace vedute::view
