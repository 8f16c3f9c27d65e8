// The viewer's UI: a Dear ImGui context with the style panel and the stats
// overlay, drawn by its own frame pass at the end of the renderer's frame.
// Plugging it into a viewer is one call, the constructor; then once a frame:
//
//     ui::Ui ui(renderer);                       // adds the "ui" pass (before the read-back)
//     ...
//     ui.frame(input, style, stats);             // input from the window; edits style in place
//     if (!ui.wantsMouse()) camera.handle(...);  // the UI first
//     stats = renderer.submitOffscreen(target, scene, cam, style);
//
// No windowing library here: the viewer fills ui::UiInput from its own.
#pragma once

#include "render/frame_stats.hpp"
#include "render/style.hpp"
#include "ui/load_window.hpp"
#include "ui/object_window.hpp"
#include "ui/stats_overlay.hpp"
#include "ui/style_panel.hpp"
#include "ui/ui_input.hpp"

#include <memory>
#include <optional>
#include <string>

struct ImGuiContext;

namespace vedute::render { class Renderer; }

namespace vedute::ui {

struct UiChannel;

struct UiOptions {
    bool panelOpen = true;
    bool statsOpen = false;
    float fontScale = 1.0f;  // beyond the framebuffer scale (HiDPI is the viewer's framebufferScale)
    // Everything (the font's pixels, padding, fixed widths) times this, for
    // displays whose content scale is above 1 at the framebuffer's own scale
    // (X11, Windows: Xft.dpi 192 is 2); the font is rasterized at the size.
    float scale = 1.0f;
};

class Ui {
public:
    // Creates the ImGui context and the font atlas, and adds the UI pass to
    // the renderer, which keeps it (it draws nothing once the Ui is gone).
    // The renderer must outlive the Ui.
    explicit Ui(render::Renderer& renderer, const UiOptions& options = {});
    ~Ui();
    Ui(const Ui&) = delete;
    Ui& operator=(const Ui&) = delete;

    // One frame of UI: feeds the input, draws the panel (editing `style` and
    // the renderer's settings in place) and the overlay (from `stats`, the
    // newest completed frame's, when there is one), and hands the geometry
    // to the pass for the next frame submitted. True when the style changed.
    bool frame(const UiInput& input, render::Style& style, const std::optional<render::FrameStats>& stats = {});

    // After frame(): whether the UI uses the mouse / keyboard (then the
    // viewer's camera should not).
    bool wantsMouse() const;
    bool wantsKeyboard() const;

    void setPanelOpen(bool open) { options_.panelOpen = open; }
    bool panelOpen() const { return options_.panelOpen; }
    float scale() const { return options_.scale; }
    void setStatsOpen(bool open) { options_.statsOpen = open; }
    bool statsOpen() const { return options_.statsOpen; }
    // The switch for screenshots: off, frames have no UI in them.
    void setDrawnInFrames(bool on);
    bool drawnInFrames() const;

    // Reloads this style file into the style whenever it changes on disk.
    void watchStyleFile(const std::string& path) { panel_.watch(path); }

    // The selection window's contents (a picked object); nullopt: no window.
    void showObject(std::optional<ObjectInfo> info) { object_ = std::move(info); }
    const std::optional<ObjectInfo>& shownObject() const { return object_; }

    StylePanel& panel() { return panel_; }
    StatsOverlay& stats() { return stats_; }
    const StylePanel& panel() const { return panel_; }
    const StatsOverlay& stats() const { return stats_; }
    const ObjectWindow& objectWindow() const { return objectWindow_; }

    // A background load's progress bar (nullopt: none), and a failed load's
    // one line, shown until dismissed or replaced ("" clears it).
    void showLoading(std::optional<LoadProgress> loading) { loading_ = std::move(loading); }
    void showLoadError(std::string line) { loadError_ = std::move(line); }
    const std::string& loadError() const { return loadError_; }
    const LoadWindow& loadWindow() const { return loadWindow_; }

private:
    void feed(const UiInput& in);
    void snapshot();  // ImGui's draw data to the pass

    render::Renderer& renderer_;
    UiOptions options_;
    ImGuiContext* context_ = nullptr;
    std::shared_ptr<UiChannel> channel_;  // to the pass, which the renderer owns
    StylePanel panel_;
    StatsOverlay stats_;
    std::optional<ObjectInfo> object_;
    ObjectWindow objectWindow_;
    std::optional<LoadProgress> loading_;
    std::string loadError_;
    LoadWindow loadWindow_;
};

}  // namespace vedute::ui
