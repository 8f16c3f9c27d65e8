// The tone-shading pass: every face, two- or three-tone by dot(N, L),
// coloured from the style's palette by semantic class, tinted toward a
// loaded model's own colour where the face has a hint; depth-tested. It
// draws the frame's face list: "tone" the single (or early) phase's,
// "tone_late" the late occlusion phase's.
#pragma once

#include "render/frame_pass.hpp"
#include "render/target_formats.hpp"
#include "vk/handle.hpp"

#include <memory>

namespace vedute::render {

class TonePass final : public FramePass {
public:
    enum class Phase { Main, Late };
    TonePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats);
    // The late phase's pass, drawing with the same pipeline.
    TonePass(const TonePass& main, Phase phase) : phase_(phase), pipeline_(main.pipeline_) {}

    const char* name() const override { return phase_ == Phase::Late ? "tone_late" : "tone"; }
    bool active(const FrameContext& f) const override { return phase_ == Phase::Main || f.occlusion; }
    bool rendersToTarget() const override { return true; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;

private:
    struct Pipeline {
        vk::PipelineLayout layout;
        vk::Pipeline pipeline;
    };
    Phase phase_;
    std::shared_ptr<const Pipeline> pipeline_;
};

}  // namespace vedute::render
