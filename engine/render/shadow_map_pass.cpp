#include "render/shadow_map_pass.hpp"

#include "render/cull_pass.hpp"
#include "render/cull_pipelines.hpp"
#include "render/cull_reference.hpp"
#include "render/geometry_lod.hpp"
#include "render/height_scale.hpp"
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

// shadow_map.vert's push constants: the object records (height scaling)
// and which cascade's view it draws.
struct PushConstants {
    uint32_t objectAddressLo, objectAddressHi;
    uint32_t objectCount;
    uint32_t cascade;
};

// shadow_receivers.comp's push constants.
struct ReceiverPush {
    uint32_t objectAddressLo, objectAddressHi;
    uint32_t lodAddressLo, lodAddressHi;  // the main view's per-object LOD words
    uint32_t objectCount;
    uint32_t resolution;
};

constexpr VkDeviceSize kReceiverGridBytes = VkDeviceSize(SHADOW_RECEIVER_WORDS) * 4;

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

vk::ImageView layerView(vk::Context& ctx, VkImage image, VkImageViewType type, uint32_t first, uint32_t count) {
    VkImageViewCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    ci.image = image;
    ci.viewType = type;
    ci.format = ShadowMapPass::kFormat;
    ci.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, first, count};
    VkImageView v;
    vk::check(vkCreateImageView(ctx.device(), &ci, nullptr, &v), "vkCreateImageView");
    return vk::ImageView(ctx.device(), v);
}

std::shared_ptr<ShadowMapPass::Map> makeMap(vk::Context& ctx, uint32_t resolution, uint32_t layers,
                                            VkImageUsageFlags usage, const char* what) {
    auto m = std::make_shared<ShadowMapPass::Map>();
    m->image = vk::Image(ctx, {resolution, resolution, ShadowMapPass::kFormat, usage, VK_SAMPLE_COUNT_1_BIT, 1, layers},
                         what);
    m->array = layerView(ctx, m->image.get(), VK_IMAGE_VIEW_TYPE_2D_ARRAY, 0, layers);
    for (uint32_t l = 0; l < layers; ++l) m->layers.push_back(layerView(ctx, m->image.get(), VK_IMAGE_VIEW_TYPE_2D, l, 1));
    m->resolution = resolution;
    return m;
}

std::shared_ptr<ShadowMapPass::Map> emptyMap(vk::Context& ctx) {
    auto m = makeMap(ctx, 1, 1, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, "empty shadow map");
    const VkImage img = m->image.get();
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        vk::imageBarrier(cmd, img, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkClearDepthStencilValue far{0.0f, 0};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &range);
        vk::imageBarrier(cmd, img, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    return m;
}

}  // namespace

ShadowMapPass::ShadowMapPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout)
    : ctx_(ctx), sampler_(comparisonSampler(ctx)), emptyMap_(emptyMap(ctx)) {
    layout_ = vk::createPipelineLayout(ctx, {frameLayout}, {{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(PushConstants)}});
    vk::GraphicsPipelineDesc d;
    d.layout = layout_.get();
    d.vertexShader = "shadow_map.vert";
    d.bindings = {{0, sizeof(FaceVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FaceVertex, pos)},
                    {1, 0, VK_FORMAT_R32_UINT, offsetof(FaceVertex, material)}};
    d.colorFormat = VK_FORMAT_UNDEFINED;  // depth only
    d.depthFormat = kFormat;
    // Both sides: open models and ground-level faces cast too; the
    // comparison bias and the normal offset keep faces from shadowing themselves.
    d.cullMode = VK_CULL_MODE_NONE;
    twoSided_ = vk::createGraphicsPipeline(ctx, d);
    // Closed shells: the faces turned toward the light hide the others, and
    // the map holds the nearest depth, so it is the same without them (at
    // half the rasterized triangles).
    d.cullMode = VK_CULL_MODE_BACK_BIT;
    lightFacing_ = vk::createGraphicsPipeline(ctx, d);

    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    receiverSetLayout_ = vk::createSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr}});
    receiverPool_ = vk::createPool(ctx, kFramesInFlight, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kFramesInFlight}});
    receiverLayout_ = vk::createPipelineLayout(ctx, {frameLayout, receiverSetLayout_.get()}, {{cs, 0, sizeof(ReceiverPush)}});
    markReceivers_ = vk::createComputePipeline(ctx, receiverLayout_.get(), "shadow_receivers.comp");
    for (uint32_t k = 0; k < kFramesInFlight; ++k) {
        receiverGrids_[k] = vk::Buffer(ctx, SHADOW_CASCADES_MAX * kReceiverGridBytes,
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       vk::MemoryUse::DeviceLocal, "shadow receiver grids");
        receiverSets_[k] = vk::allocateSet(ctx, receiverPool_.get(), receiverSetLayout_.get());
        vk::writeStorageBuffer(ctx, receiverSets_[k], 0, receiverGrids_[k].get());
    }
}

std::vector<ResourceUse> ShadowMapPass::uses(const FrameContext& f) const {
    if (!f.gpuDriven) return {};
    return {{FrameResource::Draws, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT}};
}

bool ShadowMapPass::active(const FrameContext& f) const {
    return f.style.shadowMap.enabled && f.scene.indexCount() > 0;
}

void ShadowMapPass::prepare(FrameContext& f) {
    const ShadowMapStyle& s = f.style.shadowMap;
    const bool on = active(f);
    std::vector<float> ends;
    // The whole image's view (a poster's tiles share one shadow map).
    const float aspect = f.window.aspect();
    const glm::vec3 L = lightDirection(f.style.light, f.cam);
    if (on) {
        // As many cascades as the view needs (the style's count at most).
        const int count = cascadesNeeded(f.cam, aspect, f.window.imageHeight, L, f.scene.boundsMin(),
                                         f.scene.boundsMax(), s.distance, s.resolution,
                                         std::clamp(s.cascades, 1, SHADOW_CASCADES_MAX));
        ends = cascadeEnds(f.cam, f.scene.boundsMin(), f.scene.boundsMax(), s.distance, count);
        ensureMap(f, s.resolution, uint32_t(ends.size()));
    }
    // The frame's slot is free (its previous frame completed): its set may change.
    vk::writeSampledImage(ctx_, f.frameSet, FRAME_BINDING_SHADOW_MAP, sampler_.get(),
                          on ? map_->array.get() : emptyMap_->array.get());
    lights_.clear();
    if (!on) return;
    gpu::FrameUniforms& u = *f.uniforms;
    u.shadowCascades = uint32_t(ends.size());
    for (size_t i = 0; i < ends.size(); ++i) {
        const float sliceNear = i == 0 ? 0.0f : ends[i - 1];
        const LightView& lv =
            lights_.emplace_back(fitLightView(f.cam, aspect, L, f.scene.boundsMin(), f.scene.boundsMax(), sliceNear, ends[i]));
        u.lightViewProj[i] = lv.viewProj;
        u.cascadeFar[int(i)] = ends[i];
        u.cascadeBias[int(i)] = s.bias / lv.depthRange;
        // A texel and a half along the normal: a lit face's own depth never wins.
        u.cascadeOffset[int(i)] = 1.5f * lv.camera.orthoHeight * std::max(lv.aspect, 1.0f) / float(s.resolution);
    }
    if (f.gpuDriven) ensureCulls(f, ends.size());
}

void ShadowMapPass::ensureMap(FrameContext& f, uint32_t resolution, uint32_t cascades) {
    // Layers stay once made: a view that needs fewer cascades for a while
    // uses the first ones, and the image is not made again each time.
    if (map_ && map_->resolution == resolution && map_->layers.size() >= cascades) return;
    f.retireUnused(std::move(map_));
    map_ = makeMap(f.ctx, resolution, cascades,
                   VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, "shadow map");
}

void ShadowMapPass::ensureCulls(FrameContext& f, size_t cascades) {
    if (!culls_.empty() && culls_[0]->sceneId() != f.scene.id()) {
        for (auto& c : culls_) f.retireUnused(std::move(c));
        culls_.clear();
    }
    while (culls_.size() < cascades) {
        const VkDeviceSize offset = culls_.size() * kReceiverGridBytes;
        if (!cullPipelines_) cullPipelines_ = std::make_shared<const CullPipelines>(f.ctx, true);
        culls_.push_back(std::make_shared<CullPass>(f.ctx, f.scene, true, cullPipelines_));
        for (uint32_t k = 0; k < kFramesInFlight; ++k) culls_.back()->setReceivers(k, receiverGrids_[k].get(), offset);
    }
}

void ShadowMapPass::record(FrameContext& f) {
    const VkImage map = map_->image.get();
    // After the previous frame's tone pass read it (the renderer's frame-start barrier chains).
    vk::imageBarrier(f.cmd, map, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                     kDepthStages, kDepthAccess);  // every layer
    drawCascades(f, false);
    vk::imageBarrier(f.cmd, map, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kDepthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

void ShadowMapPass::recordLate(FrameContext& f) {
    const VkImage map = map_->image.get();
    // The early tone pass has read the map; its layers are kept and added to.
    vk::imageBarrier(f.cmd, map, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                     kDepthStages, kDepthAccess);
    // The early half's draws and culls are done with the commands and grids the late half rewrites.
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0,
                      VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0);
    drawCascades(f, true);
    vk::imageBarrier(f.cmd, map, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kDepthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

void ShadowMapPass::drawCascades(FrameContext& f, bool keep) {
    if (f.gpuDriven) markReceivers(f);
    for (uint32_t c = 0; c < lights_.size(); ++c) drawCascade(f, c, cullCascade(f, c, keep), keep);
}

void ShadowMapPass::markReceivers(FrameContext& f) {
    const VkBuffer grids = receiverGrids_[f.slot % kFramesInFlight].get();
    vkCmdFillBuffer(f.cmd, grids, 0, VK_WHOLE_SIZE, 0);
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    const uint32_t objects = f.scene.objects().count();
    const VkDeviceAddress o = f.scene.objects().address(), lod = f.gpuCull->objectLodAddress(f.slot);
    const ReceiverPush pc{uint32_t(o), uint32_t(o >> 32), uint32_t(lod), uint32_t(lod >> 32), objects, map_->resolution};
    const VkDescriptorSet sets[2] = {f.frameSet, receiverSets_[f.slot % kFramesInFlight]};
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, markReceivers_.get());
    vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, receiverLayout_.get(), 0, 2, sets, 0, nullptr);
    vkCmdPushConstants(f.cmd, receiverLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
    const uint32_t groups = (objects + SHADOW_RECEIVER_GROUP - 1) / SHADOW_RECEIVER_GROUP;
    const uint32_t x = std::min<uint32_t>(groups, 65535), y = x ? (groups + x - 1) / x : 0;
    if (x > 0) vkCmdDispatch(f.cmd, x, y, 1);
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

DrawList ShadowMapPass::cullCascade(FrameContext& f, uint32_t cascade, bool late) {
    DrawList faces;
    if (!f.gpuDriven) {
        VkDrawIndexedIndirectCommand& every = direct_[f.slot % kFramesInFlight];
        every = {f.scene.directIndexCount(), 1, 0, 0, 0};
        faces.faces = {&every, 1};
        return faces;
    }
    // The cascade's view, culled like the main one: its frustum, no edge
    // LOD, one phase; generalized by the distance from the main eye so both
    // views draw the same stand-ins.
    const uint32_t res = map_->resolution;
    gpu::CullUniforms u = cullUniforms(lights_[cascade].camera, res, res, f.style.edges.lod, f.scene.objects().count(),
                                       true, f.settings.deterministic);
    u.eye = f.cam.eye;
    // Trees the main view leaves out as too small (the same test, from its
    // eye and pixel scale) cast no shadow either: at 100k buildings in the
    // orbit they were 1 M of the map's 2.5 M triangles, for shadows under a
    // pixel. (The edge tiers it also picks are never drawn.)
    u.pixelsPerMetre = f.cull.pixelsPerMetre;
    u.flags = (u.flags & ~CULL_FLAG_ORTHO) | (f.cull.flags & CULL_FLAG_ORTHO);
    // A tileset's tiles as the main view selects them (its eye, pixel scale and threshold).
    u.maxScreenSpaceError = f.cull.maxScreenSpaceError;
    // Bounds as drawn: shadow_map.vert scales heights like the tone pass.
    setHeightScale(u, f.style.heightScale);
    // Coarse casters and prisms where the main view draws them (its eye and pixel scale).
    setGeometryLod(u, f.style.geometryLod);
    // Only casters whose shadow may fall on a face the main view draws
    // (markReceivers): at street level a few hundred objects, not all in the light's box.
    u.flags |= CULL_FLAG_RECEIVERS;
    // The map is square but the light's view is not (LightView::aspect):
    // its frustum, not a square one, says what the map shows.
    const std::array<glm::vec4, 6> planes = frustumPlanes(lights_[cascade].viewProj);
    for (int i = 0; i < 6; ++i) u.planes[i] = planes[i];
    u.viewProj = lights_[cascade].viewProj;
    CullPass& cull = *culls_[cascade];
    cull.setHierarchical(f.settings.hierarchical);
    // Its set was bound by the first half already: written once a frame.
    if (!late) cull.setPyramid(f.slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
    cull.record(f.cmd, f.slot, u, CULL_PHASE_SINGLE);
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    faces.indirectFaces = cull.faceDraws(f.slot, CULL_PHASE_SINGLE);
    return faces;
}

void ShadowMapPass::drawCascade(FrameContext& f, uint32_t cascade, const DrawList& faces, bool keep) const {
    const uint32_t res = map_->resolution;
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = map_->layers[cascade].get();
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = keep ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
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
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      f.scene.closedShells() ? lightFacing_.get() : twoSided_.get());
    vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &f.frameSet, 0, nullptr);
    const VkDeviceAddress objects = f.scene.objects().address();
    const PushConstants pc{uint32_t(objects), uint32_t(objects >> 32), f.scene.objects().count(), cascade};
    vkCmdPushConstants(f.cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof pc, &pc);
    const VkBuffer vb = f.scene.vertexBuffer();
    const VkDeviceSize off = 0;
    vkCmdBindVertexBuffers(f.cmd, 0, 1, &vb, &off);
    vkCmdBindIndexBuffer(f.cmd, f.scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    faces.recordFaces(f.cmd);
    vkCmdEndRendering(f.cmd);
}

}  // namespace vedute::render
