// The cull steps of the frame, over the scene's CullPass (compute culling
// into indirect commands). "cull" runs first: with culling off (or on a
// device without indirect counts) it lists everything for direct drawing;
// otherwise the single phase, or with occlusion culling the early phase
// (last frame's visible objects). "cull_late" tests every object against
// the depth pyramid of the early faces and lists the newly visible.
//
// The renderer decides whether occlusion culling is wanted (settings,
// style); a frame without history (a new scene, the first frame) runs the
// single phase even then: nothing is known to be visible, so an early
// phase would draw only the ground and the late phase every face, at the
// cost of two face passes. The single phase records what it drew for the
// next frame.
//
// A still frame (camera, target, scene and every culling input equal to the
// last frame's, and that frame's visibility refined by a late phase, or by
// a still frame after one) needs neither the pyramid nor the late phase:
// what was hidden stays hidden, so one phase draws last frame's visible
// objects, faces and edges (CULL_PHASE_STILL). The test is on the host:
// the cull uniforms, which hold the view and the style's culling values,
// compared byte for byte.
#pragma once

#include "render/frame_pass.hpp"

#include <array>
#include <memory>

namespace vedute::render {

class CullPass;
struct CullPipelines;

// Everything, for direct drawing: one draw of all faces and one of all
// edges (no LOD), in per-slot storage the frame's DrawLists point at.
class DirectDraws {
public:
    void list(FrameContext& f);

private:
    std::array<VkDrawIndexedIndirectCommand, kFramesInFlight> faces_{};
    std::array<VkDrawIndirectCommand, kFramesInFlight> edges_{};
};

class CullFramePass final : public FramePass {
public:
    const char* name() const override { return "cull"; }
    void prepare(FrameContext& f) override;
    bool timed(const FrameContext& f) const override { return f.gpuDriven; }  // else a host list
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;

private:
    // What a frame's visibility depends on (see the still frame above).
    struct Inputs {
        uint64_t scene = 0, target = 0;
        bool hierarchical = false;
        gpu::CullUniforms cull{};
        uint64_t tiles = 0;  // SceneBuffers::tileVersion (residency)
        bool operator==(const Inputs& o) const;
    };
    bool stillFrame(const FrameContext& f, const Inputs& now) const;

    std::shared_ptr<CullPass> cull_;  // for the scene last drawn GPU-driven
    std::shared_ptr<const CullPipelines> pipelines_;  // every scene's (cull_pipelines.hpp)
    DirectDraws everything_;          // culling off
    std::array<VkDrawIndexedIndirectCommand, kFramesInFlight> ground_{};  // per slot
    Inputs last_;          // the last GPU-driven frame's
    bool refined_ = false;  // its visibility came from a late phase (or a still frame after one)
    bool still_ = false;    // this frame is a still frame
};

class LateCullFramePass final : public FramePass {
public:
    const char* name() const override { return "cull_late"; }
    bool active(const FrameContext& f) const override { return f.occlusion; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;
};

}  // namespace vedute::render
