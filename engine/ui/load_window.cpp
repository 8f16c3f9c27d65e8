#include "ui/load_window.hpp"
#include "ui/ui_scale.hpp"

#include <imgui.h>

#include <algorithm>

namespace vedute::ui {

void LoadWindow::draw(const std::optional<LoadProgress>& loading, std::string& error) {
    rect_ = glm::vec4(0.0f);
    if (!loading && error.empty()) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, scaled(10.0f)), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowBgAlpha(1.0f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("Loading", nullptr, flags)) {
        if (loading) {
            ImGui::Text("Loading %s", loading->name.c_str());
            ImGui::ProgressBar(std::clamp(loading->fraction, 0.0f, 1.0f), ImVec2(scaled(300.0f), 0.0f));
        }
        if (!error.empty()) {
            if (loading) ImGui::Separator();
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
            ImGui::TextUnformatted(error.c_str());
            ImGui::PopStyleColor();
            if (ImGui::Button("Dismiss")) error.clear();
        }
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect_ = glm::vec4(pos.x, pos.y, pos.x + size.x, pos.y + size.y);
    ImGui::End();
}

}  // namespace vedute::ui
