// The tone-shading pass: every face, two- or three-tone by dot(N, L),
// coloured from the style's palette by semantic class, tinted toward a
// loaded model's own colour where the face has a hint; depth-tested.
#pragma once

#include "vk/handle.hpp"

namespace vedute::vk { class Context; }

namespace vedute::render {

class SceneBuffers;
struct CullOutput;
struct CpuDrawList;

struct TargetFormats {
    VkFormat color = VK_FORMAT_R16G16B16A16_SFLOAT;
    VkFormat depth = VK_FORMAT_D32_SFLOAT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

class TonePass {
public:
    TonePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats);
    // Inside dynamic rendering, with viewport and scissor set.
    void record(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene) const;
    // The ground directly, the objects from the cull pass's commands and count.
    // ground: also draw the ground (once a frame: not in the late occlusion phase).
    void recordIndirect(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene,
                        const CullOutput& cull, bool ground = true) const;

    // Host-culled baseline: the ground directly, then one vkCmdDrawIndexed
    // per entry of draws.faces (one per visible object).
    void recordPerObject(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene,
                         const CpuDrawList& draws) const;

private:
    // Pipeline, frame set, vertex and index buffers, and the push constants
    // (the scene's colour hint table address) for every draw path.
    void bind(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene) const;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace vedute::render
