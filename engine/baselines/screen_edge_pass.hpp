// Benchmark baseline (issue 6c): screen-space edge detection, the usual
// alternative in game engines to object-space strokes. After the tone pass a
// compute shader finds depth discontinuities (silhouettes, 1 px on the
// occluding side) and normal discontinuities (creases, ~2 px; normals
// reconstructed from depth: the tone pass writes none) in the target's depth
// buffer (sample 0 when multisampled) and writes an edge image; a fullscreen
// triangle then blends it over the colour. Colours and alphas are the
// style's `boundary` class (silhouettes) and `crease` class (creases); the
// crease angle is the style's crease_angle; stroke widths, textures, jitter
// and hidden lines do not apply. See shaders/screen_edges.glsl.
#pragma once

#include "render/frame_pass.hpp"
#include "render/target_formats.hpp"
#include "vk/deletion_queue.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <glm/vec4.hpp>

#include <memory>

namespace vedute::vk { class Context; }

namespace vedute::render {
struct Camera;
struct EdgeStyle;
class OffscreenTarget;
}  // namespace vedute::baselines

namespace vedute::baselines {

using render::Camera;
using render::EdgeStyle;
using render::OffscreenTarget;
using render::TargetFormats;

struct ScreenEdgeParams {
    glm::vec4 silhouette{0.0f};  // linear rgb, alpha (0: off)
    glm::vec4 crease{0.0f};
    float depthThreshold = 0.02f;  // relative gap in view depth (see screen_edges.glsl)
    float creaseCos = 0.866f;      // cos of the crease angle
};
ScreenEdgeParams screenEdgeParams(const EdgeStyle& e);

// Takes the place of the frame's "edges" pass.
class ScreenEdgePass final : public render::FramePass {
public:
    ScreenEdgePass(vk::Context& ctx, const TargetFormats& formats);
    ~ScreenEdgePass() override;

    const char* name() const override { return "screen_edges"; }
    bool active(const render::FrameContext& f) const override;
    bool rendersToTarget() const override { return true; }
    std::vector<render::ResourceUse> uses(const render::FrameContext& f) const override;
    void record(render::FrameContext& f) override;

private:

    // Outside rendering, after the tone pass (depth in DEPTH_ATTACHMENT_OPTIMAL,
    // returned to it): detects edges into the pass's edge image. Per-target
    // state replaced for another target is freed once frame `lastUse` completed.
    void detect(VkCommandBuffer cmd, const OffscreenTarget& target, const Camera& cam, const ScreenEdgeParams& p,
                vk::DeletionQueue& deletions, uint64_t lastUse);
    // Inside a later rendering of the same target: blends the edges over it.
    void composite(VkCommandBuffer cmd) const;

    struct PerTarget;
    vk::Context& ctx_;
    TargetFormats formats_;
    vk::DescriptorSetLayout layout_;
    vk::PipelineLayout detectLayout_, compositeLayout_;
    vk::Pipeline detect_, composite_;
    vk::Sampler sampler_;
    std::shared_ptr<PerTarget> target_;
};

}  // namespace vedute::baselines
