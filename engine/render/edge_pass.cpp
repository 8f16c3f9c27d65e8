#include "render/edge_pass.hpp"

#include "core/error.hpp"
#include "render/edge_push_constants.hpp"
#include "render/edge_buffer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/deletion_queue.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include <cstring>

namespace vedute::render {

namespace {
using PushConstants = EdgePushConstants;

std::string strokeKey(const EdgeStyle& e) {
    return e.startImage.empty() ? "procedural:" + e.procedural : e.startImage + "|" + e.middleImage + "|" + e.endImage;
}
}  // namespace

EdgePass::EdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats,
                   const EdgeShaders& shaders)
    : ctx_(ctx) {
    pushStages_ = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT |
                  (shaders.geometryShader ? VkShaderStageFlags(VK_SHADER_STAGE_GEOMETRY_BIT) : 0u);
    layout_ = vk::createSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, pushStages_, nullptr},
              {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    pool_ = vk::createPool(ctx, kSlots,
                           {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSlots}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSlots}});
    for (Slot& s : slots_) {
        s.uniforms = vk::Buffer(ctx, sizeof(gpu::EdgeUniforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryUse::Upload, "edge uniforms");
        s.set = vk::allocateSet(ctx, pool_.get(), layout_.get());
        vk::writeStorageBuffer(ctx, s.set, 0, s.uniforms.get());
    }

    VkPushConstantRange push{pushStages_, 0, sizeof(PushConstants)};
    pipelineLayout_ = vk::createPipelineLayout(ctx, {frameLayout, layout_.get()}, {push});
    vk::GraphicsPipelineDesc d;
    d.layout = pipelineLayout_.get();
    d.vertexShader = shaders.vertexShader;
    d.geometryShader = shaders.geometryShader;
    d.fragmentShader = "edge.frag";
    d.bindings = shaders.bindings;
    d.attributes = shaders.attributes;
    d.topology = shaders.topology;
    d.cullMode = VK_CULL_MODE_NONE;  // screen-space quads: either winding
    d.depthWrite = false;
    d.blend = true;
    d.colorFormat = formats.color;
    d.depthFormat = formats.depth;
    d.samples = formats.samples;
    visible_ = vk::createGraphicsPipeline(ctx, d);
    d.depthCompare = VK_COMPARE_OP_LESS;  // reversed Z: behind the faces
    hidden_ = vk::createGraphicsPipeline(ctx, d);
}

void EdgePass::setStrokes(const EdgeStyle& style, FrameContext& f) {
    std::string key = strokeKey(style);
    if (atlas_ && key == strokeKey_) return;
    auto next = std::make_unique<StrokeAtlas>(ctx_, strokeSetFor(style));
    // Frames up to the last submitted one may still sample the old textures.
    f.retireUnused(std::move(atlas_));
    atlas_ = std::move(next);
    strokeKey_ = std::move(key);
    ++atlasVersion_;
}

void EdgePass::prepare(FrameContext& f) {
    if (!f.strokes) return;
    setStrokes(f.style.edges, f);
    Slot& s = slots_[f.slot % kSlots];
    gpu::EdgeUniforms u = edgeUniforms(f.style.edges);
    std::memcpy(s.uniforms.mapped(), &u, sizeof u);
    s.uniforms.flush();
    if (s.atlasVersion != atlasVersion_) {
        vk::writeSampledImage(ctx_, s.set, 1, atlas_->sampler(), atlas_->view());
        s.atlasVersion = atlasVersion_;
    }
}

std::vector<ResourceUse> EdgePass::uses(const FrameContext&) const {
    VkPipelineStageFlags2 pulling = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
    if (pushStages_ & VK_SHADER_STAGE_GEOMETRY_BIT) pulling |= VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT;
    return {{FrameResource::Draws, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | pulling,
             VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT},
            {FrameResource::Color, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
             VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
            {FrameResource::Depth,
             VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
             VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT}};
}

void EdgePass::record(FrameContext& f) {
    f.beginRendering();
    const EdgeBuffer& edges = f.scene.edges();
    const DrawList& draws = f.edges;
    if (edges.count() > 0 && draws.hasEdges()) {
        bindSource(f.cmd, edges);
        const Slot& s = slots_[f.slot % kSlots];
        VkDescriptorSet sets[2] = {f.frameSet, s.set};
        const VkDeviceAddress lod = draws.objectLod;
        const VkDeviceAddress objects = f.scene.objects().address();
        PushConstants pc{uint32_t(edges.address()), uint32_t(edges.address() >> 32), uint32_t(lod),
                         uint32_t(lod >> 32), 0, 0, lod ? 1u : 0u, f.scene.objects().count(),
                         uint32_t(objects), uint32_t(objects >> 32)};
        vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
        auto draw = [&](bool hidden) {
            pc.hiddenPass = hidden ? 1u : 0u;
            vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, hidden ? hidden_.get() : visible_.get());
            vkCmdPushConstants(f.cmd, pipelineLayout_.get(), pushStages_, 0, sizeof pc, &pc);
            draws.recordEdges(f.cmd);
        };
        if (f.style.edges.hiddenEnabled) draw(true);
        draw(false);
    }
    f.endRendering();
}

}  // namespace vedute::render
