// Ground shadows (paper section 7): for every object the frame draws, the
// region its shape shadows on the ground along the light, generated on the
// GPU from the scene's buffers (no per-frame host loop) and drawn between the
// faces and the strokes:
//  1. commands (GPU-driven frames): the objects of the cull pass's face
//     lists append their casting edges to one list, drawn by one indirect
//     draw (shadow_commands.comp: most edges, at ground level, vertical or
//     off the outline the light sees, cast nothing and would cost vertices;
//     a tree casts one quad; it tests only each object's candidates, the
//     edges that may cast under some light, listed once per scene by
//     shadow_candidates.comp); without GPU culling every edge is drawn
//     directly (a baseline that culls on the host lists its objects' edges,
//     DrawList::casters);
//  2. mask: each casting edge becomes a quad on the ground between its foot
//     and its shadow, each tree one quad (shadow.vert; indexed, four
//     vertices a quad), rendered into a one-channel mask of the target's
//     size and sample count with MAX blending, depth-tested (not written)
//     against the target's depth, so faces in front are never shadowed and
//     overlapping shadows count once; hard or hatched (world-anchored
//     lines) in shadow.frag, soft (penumbra) in shadow_soft.frag;
//  3. composite: a full-screen triangle blends the style's shadow colour over
//     the target by mask x opacity.
// The cull pass grows each object's bounds by its shadow (shadow_uniforms.hpp),
// so a building out of view whose shadow falls inside still casts it.
#pragma once

#include "render/frame_pass.hpp"
#include "render/target_formats.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <array>
#include <memory>

namespace vedute::render {

class ShadowPass final : public FramePass {
public:
    static constexpr uint32_t kSlots = kFramesInFlight;
    // Threads of the command step, which stride over the cull's counted
    // face commands: enough to spread a city's drawn objects over a GPU's
    // cores, few enough that a street view's few hundred cost little more
    // than themselves on lavapipe.
    static constexpr uint32_t kCommandThreads = 256 * 64;

    ShadowPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats);
    ~ShadowPass() override;

    const char* name() const override { return "shadows"; }
    // The mask for the target, the slot's descriptors and command buffer.
    void prepare(FrameContext& f) override;
    // When the style draws shadows and the scene has objects with edges.
    bool active(const FrameContext& f) const override;
    bool rendersToTarget() const override { return true; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;

private:
    struct Slot {
        vk::Buffer uniforms;
        VkDescriptorSet set = VK_NULL_HANDLE;          // uniforms, objects, mask
        VkDescriptorSet commandSet = VK_NULL_HANDLE;   // the command step's buffers
        std::unique_ptr<vk::Buffer> commands;          // the frame's caster count and draws (shadow_draws.comp)
        std::unique_ptr<vk::Buffer> casters;           // the command step's caster list (edge indices)
        uint64_t sceneId = 0;       // the scene `commands` and `casters` are sized for
        uint64_t maskVersion = 0;   // of the mask bound in `set`
        uint64_t candidateVersion = 0;  // of the candidates bound in `commandSet`
    };
    void prepareSlot(FrameContext& f, Slot& s);
    void createQuadIndices();
    void prepareCandidates(FrameContext& f);
    void recordCommands(FrameContext& f, const Slot& s) const;
    void recordMask(FrameContext& f, const Slot& s) const;
    void recordComposite(FrameContext& f, const Slot& s) const;

    vk::Context& ctx_;
    TargetFormats formats_;
    vk::DescriptorSetLayout layout_, commandLayout_, candidateLayout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_, commandPipelineLayout_, candidatePipelineLayout_;
    vk::Pipeline mask_, maskSoft_, composite_, commandStep_, drawStep_, candidateStep_;
    vk::Sampler sampler_;
    std::unique_ptr<vk::Image> maskImage_;  // for the target last drawn
    uint64_t targetId_ = 0, maskVersion_ = 0;
    std::array<Slot, kSlots> slots_;
    // The mask's index buffer: SHADOW_QUAD_INDICES indices for each of kDrawQuads quads.
    vk::Buffer quadIndices_;
    // Each object's candidate casters and their counts, for the scene
    // candidateScene_ as its tiles were at candidateTiles_ (a streamed
    // scene's content changes with its tile version).
    VkDescriptorSet candidateSet_ = VK_NULL_HANDLE;
    std::unique_ptr<vk::Buffer> candidates_, candidateCounts_;
    uint64_t candidateScene_ = 0, candidateTiles_ = 0, candidateVersion_ = 0;
};

}  // namespace vedute::render
