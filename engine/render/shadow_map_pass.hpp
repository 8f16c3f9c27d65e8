// The shadow map pass (beyond the paper; ShadowMapStyle): the light's view
// (render/light_view.hpp) is culled by a second instance of the cull pass
// (the same compute culling, one phase, generalized like the main view),
// and the faces it keeps are drawn depth-only into the map. The tone pass
// then gives lit faces of buildings the map says another object hides from
// the light the palette's dark tone (tone.frag). The map is bound in the
// frame descriptor set (FRAME_BINDING_SHADOW_MAP) every frame: a 1x1
// "nothing shadowed" map while the style has none.
#pragma once

#include "render/frame_pass.hpp"
#include "render/light_view.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <array>
#include <memory>

namespace vedute::render {

class ShadowMapPass final : public FramePass {
public:
    ShadowMapPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout);

    const char* name() const override { return "shadow_map"; }
    void prepare(FrameContext& f) override;
    bool active(const FrameContext& f) const override;
    // The light's cull output and the map are the pass's own; it orders
    // them itself (the tone pass reads the map after the end-of-pass barrier).
    std::vector<ResourceUse> uses(const FrameContext&) const override { return {}; }
    void record(FrameContext& f) override;

    static constexpr VkFormat kFormat = VK_FORMAT_D32_SFLOAT;

private:
    void ensureMap(FrameContext& f, uint32_t resolution);
    void drawFaces(FrameContext& f, const DrawList& faces) const;

    vk::Context& ctx_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
    vk::Sampler sampler_;      // comparison sampler
    vk::Image emptyMap_;       // 1x1, depth 0 (far): nothing shadowed
    std::shared_ptr<vk::Image> map_;
    std::shared_ptr<CullPass> cull_;  // the light's view
    std::array<VkDrawIndexedIndirectCommand, kFramesInFlight> direct_{};
    LightView light_;          // this frame's, from prepare()
};

}  // namespace vedute::render
