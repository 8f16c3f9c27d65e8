// The viewer's statistics overlay: frames per second and a frame-time
// graph (host clock), GPU milliseconds per pass, CPU record time, what
// culling kept (objects drawn, frustum-culled, occluded, generalized),
// edges per LOD tier, the device and its memory (render::FrameStats and
// vk::Context's tally). Pure ImGui calls.
#pragma once

#include "render/frame_stats.hpp"

#include <glm/vec4.hpp>

#include <array>
#include <optional>

namespace vedute::vk { class Context; }

namespace vedute::ui {

class StatsOverlay {
public:
    static constexpr size_t kHistory = 120;  // frames in the graph

    // Each UI frame: the host's frame time, and the newest completed
    // frame's statistics when there is one (pipelined frames: a frame late).
    void update(double deltaTime, const std::optional<render::FrameStats>& stats);
    // Draws the overlay window (top right of the display).
    void draw(const vk::Context& ctx);

    double fps() const;
    const std::optional<render::FrameStats>& latest() const { return latest_; }
    glm::vec4 rect() const { return rect_; }  // points: min x, min y, max x, max y

private:
    void drawCulling(const render::FrameStats& s) const;
    std::array<float, kHistory> frameMs_{};
    size_t next_ = 0, count_ = 0;
    std::optional<render::FrameStats> latest_;
    glm::vec4 rect_{0.0f};
};

}  // namespace vedute::ui
