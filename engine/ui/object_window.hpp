// The selection window: what the viewer knows of the picked object (its id
// and a list of named values), drawn at the bottom left. Pure ImGui calls;
// the viewer says what the rows are (apps/view/object_info.hpp). A model's
// object may have many rows and long values: the window grows to
// kMaxWidth points wide and half the screen high, then values wrap and the
// rows scroll (mouse wheel over the window); values are shown up to
// kMaxShownBytes.
#pragma once

#include <glm/vec4.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace vedute::ui {

struct ObjectInfo {
    std::string title;                                        // "building 42"
    std::vector<std::pair<std::string, std::string>> rows;    // name, value
};

class ObjectWindow {
public:
    static constexpr float kMaxWidth = 460.0f;
    static constexpr size_t kMaxShownBytes = 600;

    void draw(const ObjectInfo& info);
    glm::vec4 rect() const { return rect_; }  // points: min x, min y, max x, max y

private:
    glm::vec4 rect_{0.0f};
};

}  // namespace vedute::ui
