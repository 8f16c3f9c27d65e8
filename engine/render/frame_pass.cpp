#include "render/frame_pass.hpp"

#include "render/offscreen_target.hpp"
#include "render/style.hpp"

namespace vedute::render {

void FrameContext::beginRendering() {
    const float clear[4] = {style.sky.r, style.sky.g, style.sky.b, 1.0f};
    target.beginPass(cmd, !cleared, lastRendering, clear);
    cleared = true;
}

void FrameContext::endRendering() { target.endPass(cmd); }

}  // namespace vedute::render
