// One frame of UI geometry, copied out of Dear ImGui when the frame ends
// (ui::Ui), so the pass that draws it (ui::UiPass) needs no ImGui and owns
// what it draws for as long as frames in flight use it.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace vedute::ui {

// As ImDrawVert (static_assert in ui.cpp): the vertex shader pulls five words.
struct UiVertex {
    glm::vec2 pos;  // points
    glm::vec2 uv;   // in the font atlas
    uint32_t rgba;  // sRGB, 8 bits a channel, red in the low byte
};

struct UiDrawCommand {
    glm::vec4 clip;  // points: min x, min y, max x, max y
    uint32_t indexCount = 0, firstIndex = 0;
    int32_t vertexOffset = 0;
};

struct UiDrawData {
    std::vector<UiVertex> vertices;
    std::vector<uint16_t> indices;
    std::vector<UiDrawCommand> commands;
    glm::vec2 displayPos{0.0f}, displaySize{0.0f};  // points
    glm::vec2 framebufferScale{1.0f};               // pixels per point
};

// The font atlas: white glyphs, coverage in alpha.
struct UiFontAtlas {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

}  // namespace vedute::ui
