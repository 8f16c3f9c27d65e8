// The frame's shaders compiled before the first frame that counts.
//
// lavapipe (llvmpipe, Mesa 22.3) turns a pipeline's shaders into machine
// code lazily: at the first draw or dispatch that uses them with a given
// state (framebuffer formats and samples, blend and depth state, the static
// state of the samplers and images bound), not at vkCreate*Pipelines. With
// an empty Mesa shader cache that is 1-2 s of LLVM work inside a process's
// first frame (BENCHMARKS.md, "A first run as fast as the second"); with a
// warm one the machine code is still loaded from the cache there.
//
// warmUpPipelines() renders throwaway frames of a tiny generated city into
// the real target with the real style: every pass, both cull phases, the
// depth pyramid, shadows and strokes meet every pipeline and state the
// frames of that target and style will, so the frames that follow compile
// nothing (the cull pipelines are shared by every scene: cull_pipelines.hpp).
// The target is overwritten by the next frame, and the tiny city's cull
// history is its own: the next scene starts as without the warm-up.
#pragma once

#include <cstdint>

namespace vedute::render {

class Renderer;
class OffscreenTarget;
struct Style;

struct WarmUpResult {
    uint32_t frames = 0;  // rendered
    double seconds = 0;   // wall time, the tiny city's generation included
};

// expandedEdges: build the tiny city's buffers with the pre-expanded edge
// buffer, as the scenes are for a renderer with that baseline installed.
WarmUpResult warmUpPipelines(Renderer& renderer, OffscreenTarget& target, const Style& style,
                             bool expandedEdges = false);

// Frames a warm-up renders: the first frame of a scene (one cull phase, no
// history), then one with history (early and late phases, the real pyramid),
// then a still frame (one phase from that visibility: the cull shaders'
// phase is a push constant, which llvmpipe compiles into a variant of its own).
inline constexpr uint32_t kWarmUpFrames = 3;

}  // namespace vedute::render
