#include "ui/object_window.hpp"

#include <imgui.h>

namespace vedute::ui {

void ObjectWindow::draw(const ObjectInfo& info) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(10.0f, io.DisplaySize.y - 10.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(1.0f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("Selection", nullptr, flags)) {
        ImGui::TextUnformatted(info.title.c_str());
        ImGui::Separator();
        if (ImGui::BeginTable("selection rows", 2)) {
            for (const auto& [name, value] : info.rows) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(name.c_str());
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(value.c_str());
            }
            ImGui::EndTable();
        }
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect_ = glm::vec4(pos.x, pos.y, pos.x + size.x, pos.y + size.y);
    ImGui::End();
}

}  // namespace vedute::ui
