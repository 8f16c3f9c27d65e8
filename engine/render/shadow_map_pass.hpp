// The shadow map pass (beyond the paper; ShadowMapStyle): up to
// SHADOW_CASCADES_MAX cascades, each the light's view of a farther slice of
// the main view (render/light_view.hpp), culled by its own instance of the
// cull pass (the same compute culling, one phase, generalized like the main
// view) and drawn depth-only into one layer of the map. The tone pass then
// gives lit faces of buildings that the map says another object hides from
// the light the palette's dark tone (tone.frag). The map is bound in the
// frame descriptor set (FRAME_BINDING_SHADOW_MAP) every frame: a 1x1
// "nothing shadowed" map while the style has none.
#pragma once

#include "render/frame_pass.hpp"
#include "render/light_view.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <array>
#include <memory>
#include <vector>

namespace vedute::render {

struct CullPipelines;

class ShadowMapPass final : public FramePass {
public:
    ShadowMapPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout);

    const char* name() const override { return "shadow_map"; }
    void prepare(FrameContext& f) override;
    bool active(const FrameContext& f) const override;
    // The lights' cull output and the map are the pass's own; it orders
    // them itself (the tone pass reads the map after the end-of-pass
    // barrier). It reads which objects the main view's cull drew.
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;
    // With occlusion culling, after the late cull (ShadowMapLatePass): the
    // casters of the faces drawn late, added to the map.
    void recordLate(FrameContext& f);

    static constexpr VkFormat kFormat = VK_FORMAT_D32_SFLOAT;

    // The map: layers (cascades) of one depth image, an array view for the
    // tone pass and a view per layer to render into.
    struct Map {
        vk::Image image;
        vk::ImageView array;
        std::vector<vk::ImageView> layers;
        uint32_t resolution = 0;
    };

private:
    void ensureMap(FrameContext& f, uint32_t resolution, uint32_t cascades);
    void ensureCulls(FrameContext& f, size_t cascades);
    DrawList cullCascade(FrameContext& f, uint32_t cascade, bool late);
    void drawCascade(FrameContext& f, uint32_t cascade, const DrawList& faces, bool keep) const;
    // The receiver grids of every cascade from the faces the main view's
    // cull drew in this phase (SHADOW_RECEIVER_GRID).
    void markReceivers(FrameContext& f);
    void drawCascades(FrameContext& f, bool keep);

    vk::Context& ctx_;
    vk::PipelineLayout layout_;
    vk::Pipeline twoSided_;     // any mesh
    vk::Pipeline lightFacing_;  // closed shells (SceneBuffers::closedShells): back faces culled
    vk::Sampler sampler_;      // comparison sampler
    std::shared_ptr<Map> emptyMap_;  // 1x1, depth 0 (far): nothing shadowed
    std::shared_ptr<Map> map_;
    std::vector<std::shared_ptr<CullPass>> culls_;  // one per cascade
    std::shared_ptr<const CullPipelines> cullPipelines_;  // theirs, for every scene (cull_pipelines.hpp)
    std::array<VkDrawIndexedIndirectCommand, kFramesInFlight> direct_{};
    std::vector<LightView> lights_;  // this frame's cascades, from prepare()
    // Receivers (GPU-driven frames): shadow_receivers.comp, and per frame
    // slot a grid of SHADOW_RECEIVER_WORDS per cascade and its set.
    vk::DescriptorSetLayout receiverSetLayout_;
    vk::DescriptorPool receiverPool_;
    vk::PipelineLayout receiverLayout_;
    vk::Pipeline markReceivers_;
    std::array<vk::Buffer, kFramesInFlight> receiverGrids_;
    std::array<VkDescriptorSet, kFramesInFlight> receiverSets_{};
};

// The shadow map's second half with occlusion culling: the faces the late
// cull finds have their casters added to the map before the late tone pass.
class ShadowMapLatePass final : public FramePass {
public:
    explicit ShadowMapLatePass(ShadowMapPass& map) : map_(map) {}
    const char* name() const override { return "shadow_map_late"; }
    bool active(const FrameContext& f) const override { return map_.active(f) && f.gpuDriven && f.occlusion; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override { return map_.uses(f); }
    void record(FrameContext& f) override { map_.recordLate(f); }

private:
    ShadowMapPass& map_;
};

}  // namespace vedute::render
