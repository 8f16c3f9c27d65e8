#include "ui/object_window.hpp"
#include "ui/ui_scale.hpp"

#include <imgui.h>

#include <algorithm>

namespace vedute::ui {

namespace {

// A value cut for the window: the rest of a long value would only scroll by.
std::string clipped(const std::string& v) {
    if (v.size() <= ObjectWindow::kMaxShownBytes) return v;
    size_t cut = ObjectWindow::kMaxShownBytes;
    while (cut > 0 && (static_cast<unsigned char>(v[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    return v.substr(0, cut) + "...";
}

// The window's size limits: as wide as its rows up to maxWidth (then long
// values wrap), as high as its rows up to half the screen (then it scrolls).
// True when a row is wider than that: its value wraps.
bool sizeConstraints(const ObjectInfo& info) {
    const ImGuiIO& io = ImGui::GetIO();
    const float maxWidth = std::max(scaled(120.0f), std::min(scaled(ObjectWindow::kMaxWidth), io.DisplaySize.x - scaled(20.0f)));
    const float maxHeight = std::max(scaled(80.0f), io.DisplaySize.y * 0.5f);
    const float gap = ImGui::GetStyle().CellPadding.x * 4.0f + ImGui::GetStyle().WindowPadding.x * 2.0f;
    float names = 0.0f, values = 0.0f;  // the table's columns fit their widest cell
    for (const auto& [name, value] : info.rows) {
        names = std::max(names, ImGui::CalcTextSize(name.c_str()).x);
        values = std::max(values, ImGui::CalcTextSize(clipped(value).c_str()).x);
    }
    const float widest = std::max(ImGui::CalcTextSize(info.title.c_str()).x, names + values + gap);
    const float minWidth = widest > maxWidth ? maxWidth : 0.0f;
    ImGui::SetNextWindowSizeConstraints(ImVec2(minWidth, 0.0f), ImVec2(maxWidth, maxHeight));
    return widest > maxWidth;
}

}  // namespace

void ObjectWindow::draw(const ObjectInfo& info) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(scaled(10.0f), io.DisplaySize.y - scaled(10.0f)), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(1.0f);
    const bool wrap = sizeConstraints(info);
    // No NoDecoration: it would take the scrollbar too.
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("Selection", nullptr, flags)) {
        ImGui::TextUnformatted(info.title.c_str());
        ImGui::Separator();
        if (ImGui::BeginTable("selection rows", 2, ImGuiTableFlags_SizingFixedFit)) {
            // Wrapping only in a window held at its widest: in an auto-sized
            // one a wrapped column would shrink to a letter. Names take at
            // most 40 % of it then, the values the rest.
            float nameWidth = 0.0f;
            for (const auto& row : info.rows) nameWidth = std::max(nameWidth, ImGui::CalcTextSize(row.first.c_str()).x);
            if (wrap) {
                ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed,
                                        std::min(nameWidth, 0.4f * ObjectWindow::kMaxWidth));
                ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
            }
            for (const auto& [name, value] : info.rows) {
                ImGui::TableNextRow();
                for (int column = 0; column < 2; ++column) {
                    ImGui::TableSetColumnIndex(column);
                    if (wrap) ImGui::PushTextWrapPos(0.0f);  // at the cell's right edge
                    ImGui::TextUnformatted(column == 0 ? name.c_str() : clipped(value).c_str());
                    if (wrap) ImGui::PopTextWrapPos();
                }
            }
            ImGui::EndTable();
        }
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect_ = glm::vec4(pos.x, pos.y, pos.x + size.x, pos.y + size.y);
    ImGui::End();
}

}  // namespace vedute::ui
