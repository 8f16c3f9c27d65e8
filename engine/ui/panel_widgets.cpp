#include "ui/panel_widgets.hpp"

#include "core/json_checks.hpp"
#include "image/image_io.hpp"

#include <imgui.h>

#include <algorithm>

namespace vedute::ui {

void PanelWidgets::track(const char* label) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    rects_[label] = glm::vec4(lo.x, lo.y, hi.x, hi.y);
}

std::optional<glm::vec4> PanelWidgets::rect(std::string_view label) const {
    auto it = rects_.find(label);
    if (it == rects_.end()) return std::nullopt;
    return it->second;
}

bool PanelWidgets::slider(const char* label, float& v, render::limits::Range r, const char* format, bool log) {
    ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp;
    if (log) flags |= ImGuiSliderFlags_Logarithmic;
    float x = std::clamp(v, r.lo, r.hi);
    const bool changed = ImGui::SliderFloat(label, &x, r.lo, r.hi, format, flags);
    track(label);
    if (changed) v = std::clamp(x, r.lo, r.hi);
    return changed;
}

bool PanelWidgets::sliderInt(const char* label, int& v, int lo, int hi) {
    int x = std::clamp(v, lo, hi);
    const bool changed = ImGui::SliderInt(label, &x, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
    track(label);
    if (changed) v = std::clamp(x, lo, hi);
    return changed;
}

bool PanelWidgets::checkbox(const char* label, bool& v) {
    const bool changed = ImGui::Checkbox(label, &v);
    track(label);
    return changed;
}

bool PanelWidgets::color(const char* label, glm::vec3& linear) {
    float srgb[3];
    for (int i = 0; i < 3; ++i) srgb[i] = image::linearToSrgb(std::clamp(linear[i], 0.0f, 1.0f));
    const bool changed = ImGui::ColorEdit3(label, srgb, ImGuiColorEditFlags_Float);
    track(label);
    // Written back only when edited: an untouched colour keeps its exact value.
    if (changed)
        for (int i = 0; i < 3; ++i) linear[i] = json_checks::srgbToLinear(std::clamp(srgb[i], 0.0f, 1.0f));
    return changed;
}

bool PanelWidgets::combo(const char* label, int& index, const char* const* items, int count) {
    const bool changed = ImGui::Combo(label, &index, items, count);
    track(label);
    return changed;
}

bool PanelWidgets::button(const char* label) {
    const bool pressed = ImGui::Button(label);
    track(label);
    return pressed;
}

bool PanelWidgets::header(const char* label, bool open) {
    const bool shown = ImGui::CollapsingHeader(label, open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    track(label);
    return shown;
}

}  // namespace vedute::ui
