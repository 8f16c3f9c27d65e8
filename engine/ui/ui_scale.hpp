// Sizes in the UI's own units: ImGui's points at a scale of 1 (its default
// 13-pixel font), multiplied by the UI's scale (Ui's UiOptions::scale: the
// monitor's content scale on a HiDPI display), so fixed widths grow with
// the font. Internal to engine/ui; call inside a frame.
#pragma once

#include <imgui.h>

namespace vedute::ui {

constexpr float kBaseFontPixels = 13.0f;  // ImGui's default font (ProggyClean)

inline float scaled(float points) { return points * ImGui::GetFontSize() / kBaseFontPixels; }

}  // namespace vedute::ui
