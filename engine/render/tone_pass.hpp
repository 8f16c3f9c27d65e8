// The tone-shading pass: every face, two- or three-tone by dot(N, L),
// coloured from the style's palette by semantic class, tinted toward a
// loaded model's own colour where the face has a hint; depth-tested. It
// draws the frame's face list: "tone" the single (or early) phase's,
// "tone_late" the late occlusion phase's.
//
// Its shaders' optional features (shadow-map lookups, procedural windows,
// fog, colour hints, height scaling) are specialization constants
// (shaders/tone_features.glsl): each frame draws with the variant holding
// the code of those its style uses, built at its first use (the pipeline
// warm-up's frames meet it), since lavapipe runs the code of a branch on
// a uniform whether it is taken or not (BENCHMARKS.md "Face pass cost").
// FrameSettings::generalFaceShader draws with the general one instead.
#pragma once

#include "render/frame_pass.hpp"
#include "render/target_formats.hpp"
#include "vk/handle.hpp"

#include <array>
#include <cstdint>
#include <memory>

namespace vedute::render {

// The tone shaders' optional features, one bit each (constant_id = bit index).
enum ToneFeature : uint32_t {
    kToneShadowMap = 1u << 0,
    kToneWindows = 1u << 1,
    kToneFog = 1u << 2,
    kToneHints = 1u << 3,
    kToneHeightScale = 1u << 4,
    kToneAllFeatures = (1u << 5) - 1u,
};

// The features a frame may use: those its style turns on, and any its
// uniforms do (a variant without a feature draws as if it were off).
uint32_t toneFeaturesOf(const Style& style, const gpu::FrameUniforms& u);

class TonePass final : public FramePass {
public:
    enum class Phase { Main, Late };
    TonePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats);
    // The late phase's pass, drawing with the same pipelines.
    TonePass(const TonePass& main, Phase phase) : phase_(phase), pipelines_(main.pipelines_) {}

    const char* name() const override { return phase_ == Phase::Late ? "tone_late" : "tone"; }
    bool active(const FrameContext& f) const override { return phase_ == Phase::Main || f.occlusion; }
    bool rendersToTarget() const override { return true; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;

private:
    // The layout and every variant built so far, by feature bits.
    struct Pipelines {
        TargetFormats formats;
        vk::PipelineLayout layout;
        std::array<vk::Pipeline, kToneAllFeatures + 1> variants;
        VkPipeline variant(vk::Context& ctx, uint32_t features);
    };
    Phase phase_;
    std::shared_ptr<Pipelines> pipelines_;
};

}  // namespace vedute::render
