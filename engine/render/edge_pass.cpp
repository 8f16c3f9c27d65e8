#include "render/edge_pass.hpp"

#include "core/error.hpp"
#include "render/cpu_cull.hpp"
#include "render/cull_pass.hpp"
#include "render/edge_buffer.hpp"
#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace vedute::render {

namespace {
struct PushConstants {
    uint32_t addressLo, addressHi;
    uint32_t lodLo, lodHi;
    uint32_t firstEdge;
    uint32_t hiddenPass;
    uint32_t useLod;
};
}  // namespace

EdgePass::EdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats) : ctx_(ctx) {
    // The geometry-shader baseline's stage sees the uniforms and push
    // constants too (the renderer's frame layout includes it likewise).
    const bool gs = ctx.features().geometryShader;
    pushStages_ = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | (gs ? VkShaderStageFlags(VK_SHADER_STAGE_GEOMETRY_BIT) : 0u);
    layout_ = vk::createSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, pushStages_, nullptr},
              {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    pool_ = vk::createPool(ctx, kSlots,
                           {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSlots}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSlots}});
    for (Slot& s : slots_) {
        s.uniforms = vk::Buffer(ctx, sizeof(gpu::EdgeUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                vk::MemoryUse::Upload, "edge uniforms");
        s.set = vk::allocateSet(ctx, pool_.get(), layout_.get());
        vk::writeUniformBuffer(ctx, s.set, 0, s.uniforms.get(), sizeof(gpu::EdgeUniforms));
    }

    VkPushConstantRange push{pushStages_, 0, sizeof(PushConstants)};
    pipelineLayout_ = vk::createPipelineLayout(ctx, {frameLayout, layout_.get()}, {push});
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

    if (gs) {
        // Same commands as the pulled path: 6 vertices per edge make one
        // 6-vertex primitive (see edge_gs.vert), one GS invocation per edge.
        d.vertexShader = "edge_gs.vert";
        d.geometryShader = "edge.geom";
        d.bindings.clear();
        d.attributes.clear();
        d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY;
        visibleGeometry_ = vk::createGraphicsPipeline(ctx, d);
        d.depthCompare = VK_COMPARE_OP_LESS;
        hiddenGeometry_ = vk::createGraphicsPipeline(ctx, d);
    }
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
    gpu::EdgeUniforms u = edgeUniforms(style);
    std::memcpy(s.uniforms.mapped(), &u, sizeof u);
    s.uniforms.flush();
    if (s.atlasVersion != atlasVersion_) {
        vk::writeSampledImage(ctx_, s.set, 1, atlas_->sampler(), atlas_->view());
        s.atlasVersion = atlasVersion_;
    }
}

void EdgePass::record(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frameSet, const EdgeBuffer& edges,
                      uint32_t directEdges, bool drawHidden, EdgeSource source, const CullOutput* cull) const {
    recordWith(cmd, slot, frameSet, edges, drawHidden, source, cull ? cull->objectLod : 0, [&] {
        if (cull)
            vkCmdDrawIndirectCount(cmd, cull->edgeCommands, 0, cull->counters, CULL_COUNTER_EDGE_DRAWS * 4,
                                   cull->maxDraws, sizeof(VkDrawIndirectCommand));
        else
            vkCmdDraw(cmd, std::min(directEdges, edges.count()) * 6, 1, 0, 0);
    });
}

void EdgePass::recordPerObject(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frameSet, const EdgeBuffer& edges,
                               bool drawHidden, EdgeSource source, const CpuDrawList& draws) const {
    if (draws.edges.empty()) return;
    recordWith(cmd, slot, frameSet, edges, drawHidden, source, draws.objectLod, [&] {
        for (const VkDrawIndirectCommand& c : draws.edges)
            vkCmdDraw(cmd, c.vertexCount, c.instanceCount, c.firstVertex, c.firstInstance);
    });
}

template <class Draw>
void EdgePass::recordWith(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frameSet, const EdgeBuffer& edges,
                          bool drawHidden, EdgeSource source, VkDeviceAddress lod, const Draw& draw) const {
    if (edges.count() == 0) return;
    const bool expanded = source == EdgeSource::Expanded;
    if (expanded && !edges.expandedVertices())
        throw Error("edge pass: the pre-expanded edge buffer was not built for this scene");
    if (source == EdgeSource::Geometry && !geometrySupported())
        throw Error("edge pass: the geometry-shader edge baseline needs the geometryShader feature, which " +
                    ctx_.deviceName() + " does not support");
    if (expanded) {
        VkBuffer vb = edges.expandedVertices();
        VkDeviceSize off = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &off);
    }
    const Slot& s = slots_[slot % kSlots];
    VkDescriptorSet sets[2] = {frameSet, s.set};
    PushConstants pc{uint32_t(edges.address()), uint32_t(edges.address() >> 32), uint32_t(lod), uint32_t(lod >> 32),
                     0, 0, lod ? 1u : 0u};
    auto pipeline = [&](bool hidden) {
        switch (source) {
            case EdgeSource::Expanded: return hidden ? hiddenExpanded_.get() : visibleExpanded_.get();
            case EdgeSource::Geometry: return hidden ? hiddenGeometry_.get() : visibleGeometry_.get();
            case EdgeSource::Pulled: break;
        }
        return hidden ? hidden_.get() : visible_.get();
    };
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    if (drawHidden) {
        pc.hiddenPass = 1;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline(true));
        vkCmdPushConstants(cmd, pipelineLayout_.get(), pushStages_, 0, sizeof pc, &pc);
        draw();
        pc.hiddenPass = 0;
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline(false));
    vkCmdPushConstants(cmd, pipelineLayout_.get(), pushStages_, 0, sizeof pc, &pc);
    draw();
}

}  // namespace vedute::render
