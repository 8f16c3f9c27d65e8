// The viewer's loading window, at the top centre: the file being loaded in
// the background with a progress bar, and a failed load's one-line error,
// which stays until dismissed (its button) or the next load. Pure ImGui
// calls; the viewer says what is loading (apps/view/scene_loader.hpp).
#pragma once

#include <glm/vec4.hpp>

#include <optional>
#include <string>

namespace vedute::ui {

struct LoadProgress {
    std::string name;       // what is loading ("delft.json", "10000 buildings (seed 1)")
    float fraction = 0.0f;  // 0..1
};

class LoadWindow {
public:
    // Draws nothing when there is neither a load nor an error; the Dismiss
    // button clears `error`.
    void draw(const std::optional<LoadProgress>& loading, std::string& error);
    glm::vec4 rect() const { return rect_; }  // points: min x, min y, max x, max y (zero when not drawn)

private:
    glm::vec4 rect_{0.0f};
};

}  // namespace vedute::ui
