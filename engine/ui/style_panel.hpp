// The style panel: every parameter of render::Style (and the renderer's
// culling switches, render::FrameSettings) as ImGui widgets with immediate
// effect, the built-in presets in a menu, load and save of style JSON, and
// reloading the style file when it changes on disk. Pure ImGui calls; the
// ranges are the style parser's (render/style_limits.hpp), and the rules
// between values the parser checks (dark threshold below light, fog end
// beyond its start, ...) are kept after every edit, so whatever the panel
// makes saves and loads back.
#pragma once

#include "render/frame_pass.hpp"
#include "render/style.hpp"
#include "ui/panel_widgets.hpp"
#include "ui/style_file_watcher.hpp"

#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace vedute::ui {

class StylePanel {
public:
    // Draws the panel window; edits style and settings in place. True when
    // anything changed (a widget, a preset, a load or a reload from disk).
    bool draw(render::Style& style, render::FrameSettings& settings);

    // Reloads `path` into the style whenever it changes on disk.
    void watch(const std::string& path);
    void stopWatching() { watcher_.reset(); }
    bool watching() const { return watcher_.has_value(); }
    // Once per frame (draw() calls it): true when the style was reloaded.
    bool pollWatcher(render::Style& style);

    // The style file the Load and Save buttons use.
    std::string& filePath() { return path_; }
    // The last one-line note: a load or save error, a reload error, "saved ...".
    const std::string& message() const { return message_; }

    // Where a widget was drawn in the last frame, by its label (points).
    std::optional<glm::vec4> widgetRect(std::string_view label) const { return widgets_.rect(label); }
    glm::vec4 rect() const { return rect_; }  // the panel window (points: min x, min y, max x, max y)

private:
    void menu(render::Style& s, bool& changed);
    bool fileRow(render::Style& s);
    bool frameSettings(render::FrameSettings& f);
    bool light(render::LightStyle& l);
    bool lightPad(render::LightStyle& l);
    bool tones(render::Style& s);
    bool palette(render::Style& s);
    bool fog(render::FogStyle& f);
    bool edges(render::EdgeStyle& e);
    bool strokes(render::EdgeStyle& e);
    bool edgeLook(render::EdgeStyle& e);
    bool edgeShape(render::EdgeStyle& e);
    bool edgeClasses(render::EdgeStyle& e);
    bool edgeLod(render::EdgeLodStyle& l);
    bool shadows(render::ShadowStyle& s);
    bool shadowMap(render::ShadowMapStyle& m);
    bool windows(render::WindowStyle& w);
    bool heightScale(render::HeightScaleStyle& h);

    PanelWidgets widgets_;
    std::optional<StyleFileWatcher> watcher_;
    std::string path_ = "style.json";
    std::string message_;
    std::string strokeFiles_[3];  // start, middle, end images being edited
    glm::vec4 rect_{0.0f};
};

// Makes a style satisfy the rules between its values that the parser
// checks, moving the dependent value (the light threshold, the fog's end,
// middle_px, the hatch width, the window height, windows_px, a relative
// overshoot) as little as needed.
void keepStyleConsistent(render::Style& s);

}  // namespace vedute::ui
