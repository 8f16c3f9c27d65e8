#include "render/tone_pass.hpp"

#include "render/cpu_cull.hpp"
#include "render/cull_pass.hpp"
#include "render/scene_buffers.hpp"
#include "vk/pipeline.hpp"

#include <cstddef>

namespace vedute::render {

namespace {
// tone.vert's push constants: the scene's colour hint table (SceneBuffers::hintAddress).
struct PushConstants {
    uint32_t hintAddressLo, hintAddressHi;
};
constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT;
}  // namespace

TonePass::TonePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats) {
    VkPushConstantRange push{kPushStages, 0, sizeof(PushConstants)};
    layout_ = vk::createPipelineLayout(ctx, {frameLayout}, {push});
    vk::GraphicsPipelineDesc d;
    d.layout = layout_.get();
    d.vertexShader = "tone.vert";
    d.fragmentShader = "tone.frag";
    d.bindings = {{0, sizeof(FaceVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FaceVertex, pos)},
        {1, 0, VK_FORMAT_R8G8B8A8_SNORM, offsetof(FaceVertex, normal)},
        {2, 0, VK_FORMAT_R32_UINT, offsetof(FaceVertex, material)},
        // The same four bytes as the normal, unsigned: w is the colour hint index.
        {3, 0, VK_FORMAT_R8G8B8A8_UINT, offsetof(FaceVertex, normal)},
    };
    d.cullMode = VK_CULL_MODE_BACK_BIT;  // buildings are closed; ground faces up
    d.colorFormat = formats.color;
    d.depthFormat = formats.depth;
    d.samples = formats.samples;
    pipeline_ = vk::createGraphicsPipeline(ctx, d);
}

void TonePass::bind(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &frameSet, 0, nullptr);
    VkBuffer vb = scene.vertexBuffer();
    VkDeviceSize off = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &off);
    vkCmdBindIndexBuffer(cmd, scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    // Every draw path (record, recordIndirect, recordPerObject) binds here.
    const VkDeviceAddress hints = scene.hintAddress();
    PushConstants pc{uint32_t(hints), uint32_t(hints >> 32)};
    vkCmdPushConstants(cmd, layout_.get(), kPushStages, 0, sizeof pc, &pc);
}

void TonePass::record(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene) const {
    if (scene.indexCount() == 0) return;
    bind(cmd, frameSet, scene);
    vkCmdDrawIndexed(cmd, scene.directIndexCount(), 1, 0, 0, 0);
}

void TonePass::recordIndirect(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene,
                              const CullOutput& cull, bool ground) const {
    if (scene.indexCount() == 0) return;
    bind(cmd, frameSet, scene);
    if (ground && scene.groundIndexCount() > 0)
        vkCmdDrawIndexed(cmd, scene.groundIndexCount(), 1, scene.groundFirstIndex(), 0, 0);
    if (cull.maxDraws > 0)
        vkCmdDrawIndexedIndirectCount(cmd, cull.faceCommands, cull.faceOffset, cull.counters, cull.faceCountOffset,
                                      cull.maxDraws, sizeof(VkDrawIndexedIndirectCommand));
}

void TonePass::recordPerObject(VkCommandBuffer cmd, VkDescriptorSet frameSet, const SceneBuffers& scene,
                               const CpuDrawList& draws) const {
    if (scene.indexCount() == 0) return;
    bind(cmd, frameSet, scene);
    if (scene.groundIndexCount() > 0) vkCmdDrawIndexed(cmd, scene.groundIndexCount(), 1, scene.groundFirstIndex(), 0, 0);
    for (const VkDrawIndexedIndirectCommand& c : draws.faces)
        vkCmdDrawIndexed(cmd, c.indexCount, c.instanceCount, c.firstIndex, c.vertexOffset, c.firstInstance);
}

}  // namespace vedute::render
