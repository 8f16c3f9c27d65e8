// The style panel's widgets: ImGui sliders, checkboxes and colour edits over
// style values, each clamped to the range the style parser accepts
// (render/style_limits.hpp), each remembering where it was drawn so tests
// and scripts can click it by its label.
#pragma once

#include "render/style_limits.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace vedute::ui {

class PanelWidgets {
public:
    void beginFrame() { rects_.clear(); }
    // Linear (or logarithmic, for ranges over decades) slider in [r.lo, r.hi].
    bool slider(const char* label, float& v, render::limits::Range r, const char* format = "%.3f", bool log = false);
    bool sliderInt(const char* label, int& v, int lo, int hi);
    bool checkbox(const char* label, bool& v);
    // Edits a linear colour as sRGB (as the style files write it).
    bool color(const char* label, glm::vec3& linear);
    bool combo(const char* label, int& index, const char* const* items, int count);
    bool button(const char* label);
    bool header(const char* label, bool open = false);  // a collapsing section

    // Where the widget of this label was drawn in the last frame (points:
    // min x, min y, max x, max y); nullopt when it was not drawn.
    std::optional<glm::vec4> rect(std::string_view label) const;
    void track(const char* label);  // the last ImGui item, under this label

private:
    std::map<std::string, glm::vec4, std::less<>> rects_;
};

}  // namespace vedute::ui
