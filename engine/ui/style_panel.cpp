#include "ui/style_panel.hpp"
#include "ui/ui_scale.hpp"

#include "core/error.hpp"
#include "render/light_style_file.hpp"
#include "render/style_file.hpp"
#include "render/style_write.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <exception>

namespace vedute::ui {

namespace L = render::limits;

void keepStyleConsistent(render::Style& s) {
    s.tone.lightAbove = std::max(s.tone.lightAbove, s.tone.darkBelow);
    if (s.fog.end <= s.fog.start) {
        s.fog.end = std::min(s.fog.start + 0.01f, L::kFogDistance.hi);
        if (s.fog.end <= s.fog.start) s.fog.start = s.fog.end - 0.01f;
    }
    s.edges.lod.middlePx = std::min(s.edges.lod.middlePx, s.edges.lod.fullPx);
    if (s.edges.relativeLength)
        s.edges.overshoot.mean = std::clamp(s.edges.overshoot.mean, L::kRelativeOvershoot.lo, L::kRelativeOvershoot.hi);
    s.shadows.hatch.width = std::min(s.shadows.hatch.width, s.shadows.hatch.spacing);
    render::WindowStyle& w = s.windows;
    // The parser's sums are float sums: step down until they hold exactly.
    while (w.sill + w.height > 1.0f) w.height = std::nextafter(std::min(w.height, 1.0f - w.sill), 0.0f);
    if (w.windowsPx < w.bandsPx + w.fadePx) w.windowsPx = std::min(w.bandsPx + w.fadePx, L::kWindowsPx.hi);
    if (w.windowsPx < w.bandsPx + w.fadePx) w.fadePx = std::max(0.0f, w.windowsPx - w.bandsPx);
    if (w.windowsPx < w.bandsPx + w.fadePx) {
        w.fadePx = 0.0f;
        w.bandsPx = std::min(w.bandsPx, w.windowsPx);
    }
}

void StylePanel::watch(const std::string& path) { watcher_.emplace(path); }

bool StylePanel::pollWatcher(render::Style& style) {
    if (!watcher_) return false;
    switch (watcher_->poll(style)) {
        case StyleFileWatcher::Event::Reloaded: message_ = "reloaded " + watcher_->path(); return true;
        case StyleFileWatcher::Event::Failed: message_ = watcher_->error(); return false;
        case StyleFileWatcher::Event::Unchanged: break;
    }
    return false;
}

bool StylePanel::draw(render::Style& style, render::FrameSettings& settings) {
    widgets_.beginFrame();
    bool changed = pollWatcher(style);
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(scaled(10.0f), scaled(10.0f)), ImGuiCond_FirstUseEver);
    const ImVec2 initial(std::min(scaled(400.0f), io.DisplaySize.x * 0.6f), std::max(scaled(100.0f), io.DisplaySize.y - scaled(20.0f)));
    ImGui::SetNextWindowSize(initial, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Style", nullptr, ImGuiWindowFlags_MenuBar)) {
        menu(style, changed);
        changed |= fileRow(style);
        if (widgets_.header("Frame")) changed |= frameSettings(settings);
        if (widgets_.header("Light")) changed |= light(style.light);
        if (widgets_.header("Tones")) changed |= tones(style);
        if (widgets_.header("Palette")) changed |= palette(style);
        if (widgets_.header("Fog")) changed |= fog(style.fog);
        if (widgets_.header("Edges")) changed |= edges(style.edges);
        if (widgets_.header("Edge LOD")) changed |= edgeLod(style.edges.lod);
        if (widgets_.header("Ground shadows")) changed |= shadows(style.shadows);
        if (widgets_.header("Shadow map")) changed |= shadowMap(style.shadowMap);
        if (widgets_.header("Windows")) changed |= windows(style.windows);
        if (widgets_.header("Height scale")) changed |= heightScale(style.heightScale);
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect_ = glm::vec4(pos.x, pos.y, pos.x + size.x, pos.y + size.y);
    ImGui::End();
    if (changed) keepStyleConsistent(style);
    return changed;
}

void StylePanel::menu(render::Style& s, bool& changed) {
    if (!ImGui::BeginMenuBar()) return;
    if (ImGui::BeginMenu("Presets")) {
        for (const std::string& name : render::builtinStyleNames())
            if (ImGui::MenuItem(name.c_str(), nullptr, s.name == name)) {
                s = render::loadStyle(name);
                message_ = "preset " + name;
                changed = true;
            }
        ImGui::EndMenu();
    }
    ImGui::EndMenuBar();
}

bool StylePanel::fileRow(render::Style& s) {
    bool changed = false;
    ImGui::InputText("file", &path_);
    widgets_.track("file");
    if (widgets_.button("Load")) {
        try {
            s = render::loadStyle(path_);
            message_ = "loaded " + path_;
            if (watcher_) watch(path_);
            changed = true;
        } catch (const std::exception& e) {
            message_ = e.what();
        }
    }
    ImGui::SameLine();
    if (widgets_.button("Save")) {
        try {
            keepStyleConsistent(s);
            render::saveStyle(s, path_);
            message_ = "saved " + path_;
            if (watcher_ && watcher_->path() == path_) watcher_->markCurrent();
        } catch (const std::exception& e) {
            message_ = e.what();
        }
    }
    ImGui::SameLine();
    bool watchOn = watching();
    if (widgets_.checkbox("reload on change", watchOn)) {
        if (watchOn) watch(path_);
        else stopWatching();
    }
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
    return changed;
}

bool StylePanel::frameSettings(render::FrameSettings& f) {
    bool c = false;
    c |= widgets_.checkbox("GPU culling##frame", f.culling);
    c |= widgets_.checkbox("occlusion culling##frame", f.occlusion);
    c |= widgets_.checkbox("hierarchical culling##frame", f.hierarchical);
    c |= widgets_.checkbox("deterministic order##frame", f.deterministic);
    return c;
}

// A disc seen from above: the direction of the dot from the centre is the
// azimuth (up: north, or the view direction for camera-relative light), its
// distance the elevation (centre 90 degrees, rim 0). Drag to move the light.
bool StylePanel::lightPad(render::LightStyle& l) {
    const float size = scaled(120.0f), radius = size * 0.5f - scaled(4.0f);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 centre(p0.x + size * 0.5f, p0.y + size * 0.5f);
    ImGui::InvisibleButton("light pad", ImVec2(size, size));
    widgets_.track("light pad");
    bool changed = false;
    if (ImGui::IsItemActive()) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        const float dx = m.x - centre.x, dy = m.y - centre.y;
        const float r = std::min(std::sqrt(dx * dx + dy * dy) / radius, 1.0f);
        float az = glm::degrees(std::atan2(dx, -dy));
        if (az < 0.0f) az += 360.0f;
        l.azimuthDeg = az;
        l.elevationDeg = std::clamp(90.0f * (1.0f - r), L::kElevation.lo, L::kElevation.hi);
        changed = true;
    }
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddCircleFilled(centre, radius, IM_COL32(60, 60, 70, 255));
    dl->AddCircle(centre, radius, IM_COL32(200, 200, 200, 255));
    dl->AddLine(ImVec2(centre.x, centre.y - radius), ImVec2(centre.x, centre.y + radius), IM_COL32(120, 120, 120, 255));
    dl->AddLine(ImVec2(centre.x - radius, centre.y), ImVec2(centre.x + radius, centre.y), IM_COL32(120, 120, 120, 255));
    const float r = radius * (1.0f - l.elevationDeg / 90.0f), a = glm::radians(l.azimuthDeg);
    dl->AddCircleFilled(ImVec2(centre.x + r * std::sin(a), centre.y - r * std::cos(a)), scaled(5.0f),
                        IM_COL32(255, 220, 90, 255));
    return changed;
}

bool StylePanel::light(render::LightStyle& l) {
    bool c = lightPad(l);
    c |= widgets_.slider("azimuth##light", l.azimuthDeg, L::kAzimuth, "%.1f deg");
    c |= widgets_.slider("elevation##light", l.elevationDeg, L::kElevation, "%.1f deg");
    static const char* const kSpaces[] = {"world", "camera"};
    int space = l.space == render::LightSpace::World ? 0 : 1;
    if (widgets_.combo("relative to##light", space, kSpaces, 2)) {
        l.space = space == 0 ? render::LightSpace::World : render::LightSpace::Camera;
        c = true;
    }
    for (const render::NamedLight& p : render::lightPresets()) {
        const std::string label = std::string(p.name) + "##lightpreset";
        if (widgets_.button(label.c_str())) {
            l = p.light;
            c = true;
        }
        ImGui::SameLine();
    }
    ImGui::NewLine();
    return c;
}

bool StylePanel::tones(render::Style& s) {
    bool c = widgets_.color("sky##tones", s.sky);
    int levels = s.tone.levels;
    c |= ImGui::RadioButton("2 tones##tones", &levels, 2);
    widgets_.track("2 tones##tones");
    ImGui::SameLine();
    c |= ImGui::RadioButton("3 tones##tones", &levels, 3);
    widgets_.track("3 tones##tones");
    s.tone.levels = levels;
    if (widgets_.slider("dark below##tones", s.tone.darkBelow, L::kToneThreshold)) {
        s.tone.lightAbove = std::max(s.tone.lightAbove, s.tone.darkBelow);
        c = true;
    }
    if (widgets_.slider("light above##tones", s.tone.lightAbove, L::kToneThreshold)) {
        s.tone.darkBelow = std::min(s.tone.darkBelow, s.tone.lightAbove);
        c = true;
    }
    return c;
}

bool StylePanel::palette(render::Style& s) {
    bool c = false;
    static const char* const kTones[] = {"dark", "mid", "light"};
    for (int r = 0; r < render::kPaletteRows; ++r) {
        ImGui::TextUnformatted(render::kPaletteRowNames[r]);
        for (int t = 0; t < 3; ++t) {
            const std::string label = std::string(kTones[t]) + "##palette." + render::kPaletteRowNames[r];
            c |= widgets_.color(label.c_str(), s.palette[r][t]);
        }
    }
    c |= widgets_.slider("model colours##palette", s.modelColors.strength, L::kUnit);
    return c;
}

bool StylePanel::fog(render::FogStyle& f) {
    bool c = widgets_.checkbox("enabled##fog", f.enabled);
    c |= widgets_.color("colour##fog", f.color);
    c |= widgets_.slider("start##fog", f.start, L::kFogDistance, "%.2f", true);
    c |= widgets_.slider("end##fog", f.end, L::kFogDistance, "%.2f", true);
    c |= widgets_.slider("strength##fog", f.strength, L::kUnit);
    return c;
}

}  // namespace vedute::ui
