#include "render/shadow_map_pass.hpp"

#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_buffers.hpp"
#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include <algorithm>
#include <cstddef>

namespace vedute::render {

namespace {

constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

vk::Sampler comparisonSampler(vk::Context& ctx) {
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_LINEAR;  // 2x2 comparisons averaged: softer map edges
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    sci.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;  // depth 0 beyond the map: lit
    sci.compareEnable = VK_TRUE;
    sci.compareOp = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reversed Z: lit when at least as near the light
    VkSampler s;
    vk::check(vkCreateSampler(ctx.device(), &sci, nullptr, &s), "vkCreateSampler");
    return vk::Sampler(ctx.device(), s);
}

vk::Image emptyMap(vk::Context& ctx) {
    vk::Image img(ctx, {1, 1, ShadowMapPass::kFormat, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                  "empty shadow map");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        vk::imageBarrier(cmd, img.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkClearDepthStencilValue far{0.0f, 0};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, img.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &range);
        vk::imageBarrier(cmd, img.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    return img;
}

}  // namespace

ShadowMapPass::ShadowMapPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout)
    : ctx_(ctx), sampler_(comparisonSampler(ctx)), emptyMap_(emptyMap(ctx)) {
    layout_ = vk::createPipelineLayout(ctx, {frameLayout});
    vk::GraphicsPipelineDesc d;
    d.layout = layout_.get();
    d.vertexShader = "shadow_map.vert";
    d.bindings = {{0, sizeof(FaceVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FaceVertex, pos)}};
    // Both sides: open models and ground-level faces cast too; the
    // comparison bias and the normal offset keep faces from shadowing themselves.
    d.cullMode = VK_CULL_MODE_NONE;
    d.colorFormat = VK_FORMAT_UNDEFINED;  // depth only
    d.depthFormat = kFormat;
    pipeline_ = vk::createGraphicsPipeline(ctx, d);
}

bool ShadowMapPass::active(const FrameContext& f) const {
    return f.style.shadowMap.enabled && f.scene.indexCount() > 0;
}

void ShadowMapPass::prepare(FrameContext& f) {
    const ShadowMapStyle& s = f.style.shadowMap;
    const bool on = active(f);
    if (on) ensureMap(f, s.resolution);
    // The frame's slot is free (its previous frame completed): its set may change.
    const VkImageView view = on ? map_->view() : emptyMap_.view();
    vk::writeSampledImage(ctx_, f.frameSet, FRAME_BINDING_SHADOW_MAP, sampler_.get(), view);
    if (!on) return;
    const float aspect = float(f.target.width()) / float(f.target.height());
    light_ = fitLightView(f.cam, aspect, lightDirection(f.style.light, f.cam), f.scene.boundsMin(), f.scene.boundsMax(),
                          s.distance);
    gpu::FrameUniforms& u = *f.uniforms;
    u.lightViewProj = light_.viewProj;
    u.shadowMapOn = 1u;
    u.shadowMapBias = s.bias / light_.depthRange;
    // One and a half texels along the normal: a lit face's own depth never wins.
    u.shadowMapOffset = 1.5f * light_.camera.orthoHeight * std::max(light_.aspect, 1.0f) / float(s.resolution);
    if (f.gpuDriven && (!cull_ || cull_->sceneId() != f.scene.id())) {
        f.retireUnused(std::move(cull_));
        cull_ = std::make_shared<CullPass>(f.ctx, f.scene);
    }
}

void ShadowMapPass::ensureMap(FrameContext& f, uint32_t resolution) {
    if (map_ && map_->desc().width == resolution) return;
    f.retireUnused(std::move(map_));
    map_ = std::make_shared<vk::Image>(
        f.ctx, vk::ImageDesc{resolution, resolution, kFormat,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
        "shadow map");
}

void ShadowMapPass::record(FrameContext& f) {
    DrawList faces;
    if (f.gpuDriven) {
        // The light's view, culled like the main one: its frustum, no edge
        // LOD, one phase; generalized by the distance from the main eye so
        // both views draw the same stand-ins.
        gpu::CullUniforms u = cullUniforms(light_.camera, map_->desc().width, map_->desc().height, f.style.edges.lod,
                                           f.scene.objects().count(), true, f.settings.deterministic);
        u.flags &= ~CULL_FLAG_EDGE_LOD;
        u.eye = f.cam.eye;
        cull_->setHierarchical(f.settings.hierarchical);
        cull_->setPyramid(f.slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
        cull_->record(f.cmd, f.slot, u, CULL_PHASE_SINGLE);
        vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
        faces.indirectFaces = cull_->faceDraws(f.slot, CULL_PHASE_SINGLE);
    } else {
        VkDrawIndexedIndirectCommand& all = direct_[f.slot % kFramesInFlight];
        all = {f.scene.directIndexCount(), 1, 0, 0, 0};
        faces.faces = {&all, 1};
    }
    drawFaces(f, faces);
}

void ShadowMapPass::drawFaces(FrameContext& f, const DrawList& faces) const {
    const VkImage map = map_->get();
    // After the previous frame's tone pass read it (the renderer's frame-start barrier chains).
    vk::imageBarrier(f.cmd, map, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                     kDepthStages, kDepthAccess);
    const uint32_t res = map_->desc().width;
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = map_->view();
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    da.clearValue.depthStencil = {0.0f, 0};  // reversed Z: far
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {res, res}};
    ri.layerCount = 1;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(f.cmd, &ri);
    VkViewport vp{0.0f, 0.0f, float(res), float(res), 0.0f, 1.0f};
    VkRect2D sc{{0, 0}, {res, res}};
    vkCmdSetViewport(f.cmd, 0, 1, &vp);
    vkCmdSetScissor(f.cmd, 0, 1, &sc);
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &f.frameSet, 0, nullptr);
    const VkBuffer vb = f.scene.vertexBuffer();
    const VkDeviceSize off = 0;
    vkCmdBindVertexBuffers(f.cmd, 0, 1, &vb, &off);
    vkCmdBindIndexBuffer(f.cmd, f.scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    faces.recordFaces(f.cmd);
    vkCmdEndRendering(f.cmd);
    vk::imageBarrier(f.cmd, map, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kDepthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

}  // namespace vedute::render
