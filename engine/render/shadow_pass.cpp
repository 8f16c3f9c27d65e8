#include "render/shadow_pass.hpp"

#include "render/camera.hpp"
#include "render/height_scale.hpp"
#include "render/cull_pass.hpp"
#include "render/edge_buffer.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_buffers.hpp"
#include "render/shadow_uniforms.hpp"
#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace vedute::render {

namespace {

constexpr VkFormat kMaskFormat = VK_FORMAT_R8_UNORM;
// A caster's quad (shadow_caster.glsl): 6 indices of 4 vertices. The host's
// caster draws count EDGE_QUAD_VERTICES an edge, which are the indices here.
constexpr uint32_t kQuadCorners = 4, kQuadIndices = 6;
static_assert(kQuadIndices == EDGE_QUAD_VERTICES);
// The index buffer's quads (shadow_draws.comp: SHADOW_DRAW_QUADS): longer
// draws are split, each moved along by its vertexOffset (1.5 MiB of
// indices, whatever the scene's size).
constexpr uint32_t kDrawQuads = 65536;
// The command buffer (shadow_draws.comp): caster count, draw count, two
// words of padding, then the draws.
constexpr VkDeviceSize kDrawHeaderBytes = 16, kDrawCountOffset = 4;
constexpr uint32_t kDrawStride = sizeof(VkDrawIndexedIndirectCommand);

// Draws a frame needs at most: every edge a caster.
uint32_t maxDraws(const FrameContext& f) { return (std::max(f.scene.edges().count(), 1u) + kDrawQuads - 1) / kDrawQuads; }

// Quads [first, first + quads) of a draw path, kDrawQuads a draw.
void drawQuads(VkCommandBuffer cmd, uint32_t first, uint32_t quads, uint32_t instances, uint32_t firstInstance) {
    for (uint32_t done = 0; done < quads; done += kDrawQuads)
        vkCmdDrawIndexed(cmd, std::min(kDrawQuads, quads - done) * kQuadIndices, instances, 0,
                         int32_t((first + done) * kQuadCorners), firstInstance);
}

static_assert(ShadowPass::kCommandThreads % CULL_GROUP_SIZE == 0);

struct MaskPush {  // shadow.vert
    uint32_t edgeAddressLo, edgeAddressHi;
};
struct CommandPush {  // shadow_commands.comp
    uint32_t lists, listSize;
    uint32_t edgeAddressLo, edgeAddressHi;
};
struct CandidatePush {  // shadow_candidates.comp
    uint32_t objectCount, pad;
    uint32_t edgeAddressLo, edgeAddressHi;
};

// Workgroups for n items (lavapipe: at most 65,535 in a dimension).
VkExtent2D groupsFor(uint32_t n) {
    const uint32_t groups = CULL_GROUPS(n);
    const uint32_t x = std::min<uint32_t>(std::max(groups, 1u), 65535);
    return {x, (groups + x - 1) / x};
}

// Command slots per list: the cull pass's (CULL_LATE_FACE_FIRST of its object count).
uint32_t listSize(const FrameContext& f) { return CULL_LATE_FACE_FIRST(std::max(f.scene.objects().count(), 1u)); }
uint32_t listCount(const FrameContext& f) { return f.occlusion ? 2u : 1u; }

vk::Sampler nearestSampler(vk::Context& ctx) {
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler s;
    vk::check(vkCreateSampler(ctx.device(), &sci, nullptr, &s), "vkCreateSampler");
    return vk::Sampler(ctx.device(), s);
}

}  // namespace

ShadowPass::ShadowPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats)
    : ctx_(ctx), formats_(formats) {
    const VkShaderStageFlags vs = VK_SHADER_STAGE_VERTEX_BIT, fs = VK_SHADER_STAGE_FRAGMENT_BIT,
                             cs = VK_SHADER_STAGE_COMPUTE_BIT;
    // Graphics: uniforms, objects, the mask (composite), the caster lists.
    layout_ = vk::createSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vs | fs, nullptr},
                                        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vs, nullptr},
                                        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fs, nullptr},
                                        {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vs, nullptr}});
    // Command step: face commands, counters, objects, draw commands, uniforms,
    // caster lists, candidates, their counts.
    std::vector<VkDescriptorSetLayoutBinding> commandBindings;
    for (uint32_t b = 0; b < 8; ++b) commandBindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr});
    commandLayout_ = vk::createSetLayout(ctx, commandBindings);
    // Candidates (once per scene): objects, candidates, their counts.
    commandBindings.resize(3);
    candidateLayout_ = vk::createSetLayout(ctx, commandBindings);
    pool_ = vk::createPool(ctx, 2 * kSlots + 1,
                           {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 11 * kSlots + 3},
                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSlots}});
    pipelineLayout_ = vk::createPipelineLayout(ctx, {frameLayout, layout_.get()}, {{vs, 0, sizeof(MaskPush)}});
    commandPipelineLayout_ = vk::createPipelineLayout(ctx, {commandLayout_.get()}, {{cs, 0, sizeof(CommandPush)}});
    candidatePipelineLayout_ =
        vk::createPipelineLayout(ctx, {candidateLayout_.get()}, {{cs, 0, sizeof(CandidatePush)}});

    vk::GraphicsPipelineDesc d;
    d.layout = pipelineLayout_.get();
    d.vertexShader = "shadow.vert";
    d.fragmentShader = "shadow.frag";
    d.cullMode = VK_CULL_MODE_NONE;  // quads of either winding
    d.depthWrite = false;            // tested against the faces, never written
    d.blendMax = true;               // overlapping shadows count once
    d.colorFormat = kMaskFormat;
    d.depthFormat = formats.depth;
    d.samples = formats.samples;
    mask_ = vk::createGraphicsPipeline(ctx, d);  // hard and hatched
    d.fragmentShader = "shadow_soft.frag";        // the soft penumbra reads more of each quad
    maskSoft_ = vk::createGraphicsPipeline(ctx, d);
    d.vertexShader = "shadow_composite.vert";
    d.fragmentShader = formats.samples != VK_SAMPLE_COUNT_1_BIT ? "shadow_composite_ms.frag" : "shadow_composite.frag";
    d.depthTest = false;
    d.blendMax = false;
    d.blend = true;
    d.colorFormat = formats.color;
    composite_ = vk::createGraphicsPipeline(ctx, d);
    commandStep_ = vk::createComputePipeline(ctx, commandPipelineLayout_.get(), "shadow_commands.comp");
    drawStep_ = vk::createComputePipeline(ctx, commandPipelineLayout_.get(), "shadow_draws.comp");
    candidateStep_ = vk::createComputePipeline(ctx, candidatePipelineLayout_.get(), "shadow_candidates.comp");
    candidateSet_ = vk::allocateSet(ctx, pool_.get(), candidateLayout_.get());
    sampler_ = nearestSampler(ctx);
    createQuadIndices();

    for (Slot& s : slots_) {
        s.uniforms = vk::Buffer(ctx, sizeof(gpu::ShadowUniforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryUse::Upload, "shadow uniforms");
        s.set = vk::allocateSet(ctx, pool_.get(), layout_.get());
        s.commandSet = vk::allocateSet(ctx, pool_.get(), commandLayout_.get());
        vk::writeStorageBuffer(ctx, s.set, 0, s.uniforms.get());
        vk::writeStorageBuffer(ctx, s.commandSet, 4, s.uniforms.get());
    }
}

ShadowPass::~ShadowPass() = default;

bool ShadowPass::active(const FrameContext& f) const {
    const ShadowStyle& s = f.style.shadows;
    return s.type != ShadowType::None && s.opacity > 0.0f && f.scene.edges().count() > 0 &&
           f.scene.objects().count() > 0;
}

void ShadowPass::prepare(FrameContext& f) {
    if (!active(f)) return;
    if (!maskImage_ || targetId_ != f.target.id()) {
        // Frames up to the last submitted one may still use the old mask.
        f.retireUnused(std::move(maskImage_));
        vk::ImageDesc d{f.target.width(), f.target.height(), kMaskFormat,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, formats_.samples};
        maskImage_ = std::make_unique<vk::Image>(ctx_, d, "shadow mask");
        targetId_ = f.target.id();
        ++maskVersion_;
    }
    prepareCandidates(f);
    prepareSlot(f, slots_[f.slot % kSlots]);
}

void ShadowPass::createQuadIndices() {
    std::vector<uint32_t> indices(size_t(kDrawQuads) * kQuadIndices);
    const uint32_t corners[kQuadIndices] = {0, 1, 2, 0, 2, 3};
    for (uint32_t q = 0; q < kDrawQuads; ++q)
        for (uint32_t k = 0; k < kQuadIndices; ++k) indices[size_t(q) * kQuadIndices + k] = q * kQuadCorners + corners[k];
    const VkDeviceSize bytes = indices.size() * sizeof(uint32_t);
    quadIndices_ = vk::Buffer(ctx_, bytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              vk::MemoryUse::DeviceLocal, "shadow quad indices");
    vk::uploadBuffer(ctx_, quadIndices_, indices.data(), bytes);
}

void ShadowPass::prepareCandidates(FrameContext& f) {
    // Once per scene (and per change of a streamed scene's tiles), before any
    // frame that reads them (so no frame waits on another); frames in flight
    // keep the ones they were recorded with.
    if (candidates_ && candidateScene_ == f.scene.id() && candidateTiles_ == f.scene.tileVersion()) return;
    f.retireUnused(std::move(candidates_));
    f.retireUnused(std::move(candidateCounts_));
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    const uint32_t objects = std::max(f.scene.objects().count(), 1u);
    candidates_ = std::make_unique<vk::Buffer>(ctx_, VkDeviceSize(std::max(f.scene.edges().count(), 1u)) * 4, storage,
                                               vk::MemoryUse::DeviceLocal, "shadow candidates");
    candidateCounts_ = std::make_unique<vk::Buffer>(ctx_, VkDeviceSize(objects) * 4, storage,
                                                    vk::MemoryUse::DeviceLocal, "shadow candidate counts");
    vk::writeStorageBuffer(ctx_, candidateSet_, 0, f.scene.objects().get());
    vk::writeStorageBuffer(ctx_, candidateSet_, 1, candidates_->get());
    vk::writeStorageBuffer(ctx_, candidateSet_, 2, candidateCounts_->get());
    const VkDeviceAddress edges = f.scene.edges().address();
    const CandidatePush pc{f.scene.objects().count(), 0, uint32_t(edges), uint32_t(edges >> 32)};
    const VkExtent2D groups = groupsFor(objects);
    ctx_.submitAndWait([&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, candidateStep_.get());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, candidatePipelineLayout_.get(), 0, 1,
                                &candidateSet_, 0, nullptr);
        vkCmdPushConstants(cmd, candidatePipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
        vkCmdDispatch(cmd, groups.width, groups.height, 1);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    });
    candidateScene_ = f.scene.id();
    candidateTiles_ = f.scene.tileVersion();
    ++candidateVersion_;
}

void ShadowPass::prepareSlot(FrameContext& f, Slot& s) {
    // The slot's previous frame has completed: its buffers and sets are free.
    if (s.sceneId != f.scene.id()) {
        f.retireUnused(std::move(s.commands));
        f.retireUnused(std::move(s.casters));
        const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        s.commands = std::make_unique<vk::Buffer>(
            ctx_, kDrawHeaderBytes + VkDeviceSize(maxDraws(f)) * kDrawStride,
            storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
            vk::MemoryUse::DeviceLocal, "shadow draw commands");
        s.casters = std::make_unique<vk::Buffer>(ctx_, VkDeviceSize(std::max(f.scene.edges().count(), 1u)) * 4, storage,
                                                 vk::MemoryUse::DeviceLocal, "shadow caster list");
        const VkBuffer objects = f.scene.objects().get();
        vk::writeStorageBuffer(ctx_, s.set, 1, objects);
        vk::writeStorageBuffer(ctx_, s.set, 3, s.casters->get());
        vk::writeStorageBuffer(ctx_, s.commandSet, 2, objects);
        vk::writeStorageBuffer(ctx_, s.commandSet, 3, s.commands->get());
        vk::writeStorageBuffer(ctx_, s.commandSet, 5, s.casters->get());
        s.sceneId = f.scene.id();
    }
    if (s.candidateVersion != candidateVersion_) {
        vk::writeStorageBuffer(ctx_, s.commandSet, 6, candidates_->get());
        vk::writeStorageBuffer(ctx_, s.commandSet, 7, candidateCounts_->get());
        s.candidateVersion = candidateVersion_;
    }
    if (s.maskVersion != maskVersion_) {
        vk::writeSampledImage(ctx_, s.set, 2, sampler_.get(), maskImage_->view());
        s.maskVersion = maskVersion_;
    }
    if (!f.gpuDriven) return;
    // The scene's cull pass (replaced with the scene): its face lists and counts.
    const IndirectDraws faces = f.gpuCull->faceDraws(f.slot, CULL_PHASE_SINGLE);
    vk::writeStorageBuffer(ctx_, s.commandSet, 0, faces.commands);
    vk::writeStorageBuffer(ctx_, s.commandSet, 1, faces.count);
}

std::vector<ResourceUse> ShadowPass::uses(const FrameContext& f) const {
    // The cull output: its face lists and counts, read by the command step
    // (the mask's draw takes its arguments from the pass's own buffer).
    if (!f.gpuDriven) return {};
    return {{FrameResource::Draws, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT}};
}

void ShadowPass::record(FrameContext& f) {
    const Slot& s = slots_[f.slot % kSlots];
    // Here, not in prepare(): a host cull pass lists its casters while recording.
    const uint32_t source = f.gpuDriven                  ? SHADOW_SOURCE_CASTERS
                            : !f.faces.casters.empty() ? SHADOW_SOURCE_OBJECT_EDGES
                                                       : SHADOW_SOURCE_EDGES;
    gpu::ShadowUniforms u = shadowUniforms(f.style.shadows, lightDirection(f.style.light, f.cam), f.cam, source);
    setHeightScale(u, f.style.heightScale);
    u.closedShells = f.scene.closedShells() ? 1u : 0u;
    std::memcpy(s.uniforms.mapped(), &u, sizeof u);
    s.uniforms.flush();
    if (f.gpuDriven) recordCommands(f, s);
    recordMask(f, s);
    recordComposite(f, s);
}

void ShadowPass::recordCommands(FrameContext& f, const Slot& s) const {
    // No casters yet (and no draws); the command step appends them.
    const uint32_t empty[4] = {0, 0, 0, 0};
    vkCmdUpdateBuffer(f.cmd, s.commands->get(), 0, sizeof empty, &empty);
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    const VkDeviceAddress edges = f.scene.edges().address();
    const CommandPush pc{listCount(f), listSize(f), uint32_t(edges), uint32_t(edges >> 32)};
    // A bounded grid striding over the counted commands (shadow_commands.comp).
    const VkExtent2D groups = groupsFor(std::min(pc.lists * pc.listSize, kCommandThreads));
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, commandStep_.get());
    vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, commandPipelineLayout_.get(), 0, 1, &s.commandSet,
                            0, nullptr);
    vkCmdPushConstants(f.cmd, commandPipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
    vkCmdDispatch(f.cmd, groups.width, groups.height, 1);
    // The casters' count to their draws (shadow_draws.comp).
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, drawStep_.get());
    vkCmdDispatch(f.cmd, 1, 1, 1);
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

void ShadowPass::recordMask(FrameContext& f, const Slot& s) const {
    VkCommandBuffer cmd = f.cmd;
    const VkImage mask = maskImage_->get();
    const VkAccessFlags2 colorRw = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    // After whatever an earlier frame did with it (chains with the renderer's frame-start barrier).
    vk::imageBarrier(cmd, mask, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, colorRw);
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = maskImage_->view();
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = f.target.depth().view();
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    da.storeOp = VK_ATTACHMENT_STORE_OP_NONE;  // read only
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {f.target.width(), f.target.height()}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &ca;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(cmd, &ri);
    const VkViewport vp{0.0f, 0.0f, float(f.target.width()), float(f.target.height()), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &ri.renderArea);
    const bool soft = f.style.shadows.type == ShadowType::Soft;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, soft ? maskSoft_.get() : mask_.get());
    const VkDescriptorSet sets[2] = {f.frameSet, s.set};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    const VkDeviceAddress edges = f.scene.edges().address();
    const MaskPush pc{uint32_t(edges), uint32_t(edges >> 32)};
    vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof pc, &pc);
    vkCmdBindIndexBuffer(cmd, quadIndices_.get(), 0, VK_INDEX_TYPE_UINT32);
    if (f.gpuDriven) {
        // Every caster of the frame, kDrawQuads a draw. With a count: Mesa
        // 22.3's lavapipe drew nothing from a plain indirect draw whose
        // arguments a compute dispatch of the same command buffer had written.
        vkCmdDrawIndexedIndirectCount(cmd, s.commands->get(), kDrawHeaderBytes, s.commands->get(), kDrawCountOffset,
                                      maxDraws(f), kDrawStride);
    } else if (!f.faces.casters.empty()) {
        // Culled on the host (a baseline): EDGE_QUAD_VERTICES an edge.
        for (const VkDrawIndirectCommand& c : f.faces.casters)
            drawQuads(cmd, c.firstVertex / EDGE_QUAD_VERTICES, c.vertexCount / EDGE_QUAD_VERTICES, c.instanceCount,
                      c.firstInstance);
    } else {
        // Everything is drawn: every object's edges (the prisms' come last and are not).
        drawQuads(cmd, 0, std::min(f.scene.directEdgeCount(), f.scene.edges().count()), 1, 0);
    }
    vkCmdEndRendering(cmd);
    // The mask to the composite; the depth test's reads before the composite's rendering.
    vk::imageBarrier(cmd, mask, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    vk::memoryBarrier(cmd, tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, tests,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
}

void ShadowPass::recordComposite(FrameContext& f, const Slot& s) const {
    f.beginRendering();
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, composite_.get());
    const VkDescriptorSet sets[2] = {f.frameSet, s.set};
    vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    vkCmdDraw(f.cmd, 3, 1, 0, 0);
    f.endRendering();
}

}  // namespace vedute::render
