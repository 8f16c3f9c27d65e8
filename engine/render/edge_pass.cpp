#include "render/edge_pass.hpp"

#include "core/error.hpp"
#include "render/edge_buffer.hpp"
#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/pipeline.hpp"

#include <cstddef>
#include <cstring>

namespace vedute::render {

namespace {
struct PushConstants {
    uint32_t addressLo, addressHi;
    uint32_t firstEdge;
    uint32_t hiddenPass;
};
}  // namespace

EdgePass::EdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats) : ctx_(ctx) {
    VkDevice dev = ctx.device();
    VkDescriptorSetLayoutBinding bindings[2] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    };
    VkDescriptorSetLayoutCreateInfo lci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    lci.bindingCount = 2;
    lci.pBindings = bindings;
    VkDescriptorSetLayout layout;
    vk::check(vkCreateDescriptorSetLayout(dev, &lci, nullptr, &layout), "vkCreateDescriptorSetLayout");
    layout_ = vk::DescriptorSetLayout(dev, layout);

    VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSlots},
                                     {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSlots}};
    VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pci.maxSets = kSlots;
    pci.poolSizeCount = 2;
    pci.pPoolSizes = sizes;
    VkDescriptorPool pool;
    vk::check(vkCreateDescriptorPool(dev, &pci, nullptr, &pool), "vkCreateDescriptorPool");
    pool_ = vk::DescriptorPool(dev, pool);

    for (Slot& s : slots_) {
        s.uniforms = vk::Buffer(ctx, sizeof(gpu::EdgeUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                vk::MemoryUse::Upload, "edge uniforms");
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = pool_.get();
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &layout;
        vk::check(vkAllocateDescriptorSets(dev, &ai, &s.set), "vkAllocateDescriptorSets");
        VkDescriptorBufferInfo bi{s.uniforms.get(), 0, sizeof(gpu::EdgeUniforms)};
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = s.set;
        w.dstBinding = 0;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        w.pBufferInfo = &bi;
        vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
    }

    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PushConstants)};
    pipelineLayout_ = vk::createPipelineLayout(ctx, {frameLayout, layout}, {push});
    vk::GraphicsPipelineDesc d;
    d.layout = pipelineLayout_.get();
    d.vertexShader = "edge.vert";
    d.fragmentShader = "edge.frag";
    d.cullMode = VK_CULL_MODE_NONE;  // screen-space quads: either winding
    d.depthWrite = false;
    d.blend = true;
    d.colorFormat = formats.color;
    d.depthFormat = formats.depth;
    d.samples = formats.samples;
    visible_ = vk::createGraphicsPipeline(ctx, d);
    d.depthCompare = VK_COMPARE_OP_LESS;  // reversed Z: behind the faces
    hidden_ = vk::createGraphicsPipeline(ctx, d);

    d.vertexShader = "edge_expanded.vert";
    d.bindings = {{0, sizeof(gpu::GpuEdge), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::GpuEdge, p0)},
                    {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::GpuEdge, p1)},
                    {2, 0, VK_FORMAT_R32G32B32A32_UINT, offsetof(gpu::GpuEdge, info)}};
    hiddenExpanded_ = vk::createGraphicsPipeline(ctx, d);
    d.depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;
    visibleExpanded_ = vk::createGraphicsPipeline(ctx, d);
}

void EdgePass::setStrokes(const StrokeSet& set, vk::DeletionQueue& deletions, uint64_t lastUse) {
    auto next = std::make_unique<StrokeAtlas>(ctx_, set);
    if (atlas_) {
        // Frames in flight may still sample the old textures.
        std::shared_ptr<StrokeAtlas> old(atlas_.release());
        deletions.push(lastUse, [old]() mutable { old.reset(); });
    }
    atlas_ = std::move(next);
    ++atlasVersion_;
}

void EdgePass::prepare(uint32_t slot, const EdgeStyle& style) {
    if (!atlas_) throw Error("edge pass: no stroke textures set");
    Slot& s = slots_[slot % kSlots];
    gpu::EdgeUniforms u = edgeUniforms(style, 0);
    std::memcpy(s.uniforms.mapped(), &u, sizeof u);
    s.uniforms.flush();
    if (s.atlasVersion != atlasVersion_) {
        VkDescriptorImageInfo ii{atlas_->sampler(), atlas_->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = s.set;
        w.dstBinding = 1;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = &ii;
        vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
        s.atlasVersion = atlasVersion_;
    }
}

void EdgePass::record(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frameSet, const EdgeBuffer& edges,
                      bool drawHidden, EdgeSource source) const {
    if (edges.count() == 0) return;
    const bool expanded = source == EdgeSource::Expanded;
    if (expanded && !edges.expandedVertices())
        throw Error("edge pass: the pre-expanded edge buffer was not built for this scene");
    if (expanded) {
        VkBuffer vb = edges.expandedVertices();
        VkDeviceSize off = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &off);
    }
    const Slot& s = slots_[slot % kSlots];
    VkDescriptorSet sets[2] = {frameSet, s.set};
    PushConstants pc{uint32_t(edges.address()), uint32_t(edges.address() >> 32), 0, 0};
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    if (drawHidden) {
        pc.hiddenPass = 1;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, expanded ? hiddenExpanded_.get() : hidden_.get());
        vkCmdPushConstants(cmd, pipelineLayout_.get(), stages, 0, sizeof pc, &pc);
        vkCmdDraw(cmd, edges.count() * 6, 1, 0, 0);
        pc.hiddenPass = 0;
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, expanded ? visibleExpanded_.get() : visible_.get());
    vkCmdPushConstants(cmd, pipelineLayout_.get(), stages, 0, sizeof pc, &pc);
    vkCmdDraw(cmd, edges.count() * 6, 1, 0, 0);
}

}  // namespace vedute::render
