#include "render/cull_pass.hpp"

#include "render/cull_pipelines.hpp"
#include "render/scene_buffers.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/image.hpp"
#include "vk/pipeline.hpp"

#include <algorithm>
#include <cstring>

namespace vedute::render {

namespace {

constexpr uint32_t kEmptyPyramidLevels = 2;  // see the empty pyramid in the constructor

std::vector<uint32_t> readWords(vk::Context& ctx, VkBuffer src, VkDeviceSize bytes) {
    vk::Buffer rb(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "cull read-back");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, src, rb.get(), 1, &region);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                       VK_ACCESS_2_HOST_READ_BIT);
    });
    rb.invalidate();
    const auto* p = static_cast<const uint32_t*>(rb.mapped());
    return std::vector<uint32_t>(p, p + bytes / 4);
}

}  // namespace

CullPass::CullPass(vk::Context& ctx, const SceneBuffers& scene, bool subgroupScatter,
                   std::shared_ptr<const CullPipelines> pipelines)
    : ctx_(ctx),
      sceneId_(scene.id()),
      objects_(scene.objects().count()),
      pipelines_(pipelines ? std::move(pipelines) : std::make_shared<const CullPipelines>(ctx, subgroupScatter)),
      layout_(pipelines_->layout),
      pipelineLayout_(pipelines_->pipelineLayout),
      classify_(pipelines_->classify),
      scan_(pipelines_->scan),
      scatter_(pipelines_->scatter),
      clusters_(pipelines_->clusters),
      clusterScan_(pipelines_->clusterScan),
      clusterScatter_(pipelines_->clusterScatter),
      mergeCount_(pipelines_->mergeCount),
      mergeScan_(pipelines_->mergeScan),
      merge_(pipelines_->merge),
      tiles_(pipelines_->tiles),
      tileCount_(scene.tileCount()) {
    pool_ = vk::createPool(ctx, kSlots,
                           {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSlots},
                            {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, CULL_STORAGE_BUFFERS * kSlots},
                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSlots}});
    // At most 65,535 workgroups per dimension (lavapipe): spread over y.
    auto spread = [](uint32_t groups, uint32_t& x, uint32_t& y) {
        x = std::min<uint32_t>(groups, 65535);
        y = x ? (groups + x - 1) / x : 0;
    };
    spread(CULL_GROUPS(objects_), groupsX_, groupsY_);
    clusterCount_ = scene.objects().clusterCount();
    const uint32_t clusterGroups = CULL_GROUPS(clusterCount_);
    spread(clusterGroups, clusterGroupsX_, clusterGroupsY_);

    const VkDeviceSize n = std::max<uint32_t>(objects_, 1);
    // Per object, then per cluster (cull_common.glsl clusterSeenBase).
    visibility_ = vk::Buffer(ctx, (n + clusterCount_) * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             vk::MemoryUse::DeviceLocal, "object visibility");
    noReceivers_ = vk::Buffer(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::DeviceLocal, "no receivers");
    // A pyramid at the far plane (reversed Z: 0): nothing occludes. Two
    // levels and a sampler like DepthPyramid's: llvmpipe compiles a shader
    // variant per sampler/view "static state" (one level or several, max LOD
    // zero or not), so a 1x1 stand-in made the first frame's cull shaders a
    // variant of their own, compiled again (~1.4 s cold) once the real pyramid came.
    emptyPyramid_ = vk::Image(ctx,
                              {2, 2, VK_FORMAT_R32_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                               VK_SAMPLE_COUNT_1_BIT, kEmptyPyramidLevels},
                              "empty depth pyramid");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, visibility_.get(), 0, VK_WHOLE_SIZE, 0);
        vk::imageBarrier(cmd, emptyPyramid_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkClearColorValue far{};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, kEmptyPyramidLevels, 0, 1};
        vkCmdClearColorImage(cmd, emptyPyramid_.get(), VK_IMAGE_LAYOUT_GENERAL, &far, 1, &range);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sci.maxLod = float(kEmptyPyramidLevels);  // as DepthPyramid's sampler: max LOD above zero, below 14
    VkSampler smp;
    vk::check(vkCreateSampler(ctx.device(), &sci, nullptr, &smp), "vkCreateSampler");
    emptySampler_ = vk::Sampler(ctx.device(), smp);
    const VkBufferUsageFlags indirect =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    for (Slot& s : slots_) {
        s.uniforms = vk::Buffer(ctx, sizeof(gpu::CullUniforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryUse::Upload, "cull uniforms");
        // Two lists: early (or single) phase, then late phase, n commands
        // each; then the same two merged (CULL_MERGED_FACE_FIRST).
        s.faceCommands = vk::Buffer(ctx, CULL_FACE_LISTS_MERGED * n * FACE_COMMAND_WORDS * 4, indirect,
                                    vk::MemoryUse::DeviceLocal, "face draw commands");
        // One list, then the same merged (CULL_MERGED_EDGE_FIRST).
        s.edgeCommands = vk::Buffer(ctx, CULL_EDGE_LISTS_MERGED * n * EDGE_COMMAND_WORDS * 4, indirect, vk::MemoryUse::DeviceLocal,
                                    "edge draw commands");
        // Counters are read on the host after the frame (stats): host-visible.
        s.counters = vk::Buffer(ctx, CULL_COUNTERS * 4, indirect | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                vk::MemoryUse::DeviceLocal, "cull counters");
        s.countersHost = vk::Buffer(ctx, CULL_COUNTERS * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                    vk::MemoryUse::Readback, "cull counters read-back");
        s.objectLod = vk::Buffer(ctx, n * 4,
                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 vk::MemoryUse::DeviceLocal, "object LOD");
        s.groups = vk::Buffer(ctx, std::max<VkDeviceSize>(groupsX_ * groupsY_, 1) * CULL_GROUP_WORDS * 4,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              vk::MemoryUse::DeviceLocal, "cull group sums");
        s.clusterWork = vk::Buffer(ctx, CLUSTER_WORK_WORDS(VkDeviceSize(clusterCount_), n) * 4,
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                   vk::MemoryUse::DeviceLocal, "cluster work");
        s.drawRanges = vk::Buffer(ctx, n * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::DeviceLocal,
                                  "draw ranges");
        s.tileSelection = vk::Buffer(ctx, VkDeviceSize(std::max<uint32_t>(tileCount_, 1)) * 4,
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                     vk::MemoryUse::DeviceLocal, "tile selection");
        s.set = vk::allocateSet(ctx, pool_.get(), layout_.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_UNIFORMS, s.uniforms.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_OBJECTS, scene.objects().get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_FACE_COMMANDS, s.faceCommands.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_EDGE_COMMANDS, s.edgeCommands.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_COUNTERS, s.counters.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_OBJECT_LOD, s.objectLod.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_GROUPS, s.groups.get());
        vk::writeSampledImage(ctx, s.set, CULL_BINDING_PYRAMID, emptySampler_.get(), emptyPyramid_.view(),
                              VK_IMAGE_LAYOUT_GENERAL);
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_VISIBILITY, visibility_.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_CLUSTERS, scene.objects().clusters());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_CLUSTER_WORK, s.clusterWork.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_RECEIVERS, noReceivers_.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_DRAW_RANGES, s.drawRanges.get());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_TILES, scene.tiles());
        vk::writeStorageBuffer(ctx, s.set, CULL_BINDING_TILE_SELECTION, s.tileSelection.get());
    }
}

void CullPass::setPyramid(uint32_t slot, VkImageView view, VkSampler sampler) {
    // Written every time, not only on change: a new view may reuse a
    // destroyed one's handle, and the set is idle (its slot's frame completed).
    if (view == VK_NULL_HANDLE) {
        view = emptyPyramid_.view();
        sampler = emptySampler_.get();
    }
    vk::writeSampledImage(ctx_, slots_[slot % kSlots].set, CULL_BINDING_PYRAMID, sampler, view, VK_IMAGE_LAYOUT_GENERAL);
}

void CullPass::setReceivers(uint32_t slot, VkBuffer buffer, VkDeviceSize offset) {
    vk::writeStorageBuffer(ctx_, slots_[slot % kSlots].set, CULL_BINDING_RECEIVERS, buffer, offset,
                           VkDeviceSize(SHADOW_RECEIVER_WORDS) * 4);
}

// Fills (vkCmdFillBuffer) are synchronized as transfers (TRANSFER covers
// both the CLEAR and COPY stages validation may file them under).
namespace {
constexpr VkAccessFlags2 kRw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
// Between the dispatches of one phase. The later ones may be indirect: their
// arguments live in the counters the earlier ones add to.
void computeToCompute(VkCommandBuffer cmd) {
    vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                      kRw | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}
}  // namespace

void CullPass::record(VkCommandBuffer cmd, uint32_t slot, const gpu::CullUniforms& uniforms, uint32_t phase) {
    Slot& s = slots_[slot % kSlots];
    gpu::CullUniforms u = uniforms;
    u.workgroups = groupsX_ * groupsY_;
    u.tileCount = tileCount_;
    const bool hierarchical = hierarchical_ && clusterCount_ > 0;
    if (hierarchical) {
        u.flags |= CULL_FLAG_HIERARCHICAL;
        u.clusterCount = clusterCount_;
    }
    beginPhase(cmd, s, u, phase);
    if (phase != CULL_PHASE_LATE) s.merged = mergeDraws_ && groupsX_ > 0;  // both phases of a frame alike
    if (groupsX_ == 0) return;
    if (phase != CULL_PHASE_EARLY) hasHistory_ = true;  // these dispatches write visibility
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 1, &s.set, 0, nullptr);
    vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof phase, &phase);
    // Tiles first (a tileset's): the object dispatches read which are selected; the late phase keeps the early one's.
    if (tileCount_ > 0 && phase != CULL_PHASE_LATE) recordTiles(cmd);
    // The late phase lists its clusters anew: the early one listed only
    // those seen last frame (the others wait in clusterWork's early region).
    if (hierarchical) recordClusters(cmd, s, phase);
    const bool deterministic = (u.flags & CULL_FLAG_DETERMINISTIC) != 0;
    recordObjects(cmd, s, hierarchical, deterministic);
    if (s.merged) recordMerge(cmd, deterministic);
    if (phase != CULL_PHASE_EARLY) copyCounts(cmd, s);
}

void CullPass::beginPhase(VkCommandBuffer cmd, Slot& s, const gpu::CullUniforms& u, uint32_t phase) const {
    if (phase != CULL_PHASE_LATE) {
        std::memcpy(s.uniforms.mapped(), &u, sizeof u);
        s.uniforms.flush();
        vkCmdFillBuffer(cmd, s.counters.get(), 0, VK_WHOLE_SIZE, 0);
        // Objects of culled clusters are not visited: their LOD words read "culled".
        if (u.flags & CULL_FLAG_HIERARCHICAL) vkCmdFillBuffer(cmd, s.objectLod.get(), 0, VK_WHOLE_SIZE, TIER_CULLED);
        // Also orders last frame's visibility writes (an earlier submission) before this frame reads them.
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT | kCompute,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute, kRw);
    } else {
        // The early phase's results (object LOD words, counters) before the
        // late dispatches and fills: they reuse its group sums and dispatch
        // arguments, which the early dispatches and indirect reads must be done with.
        vk::memoryBarrier(cmd, kCompute | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                          kCompute | VK_PIPELINE_STAGE_2_TRANSFER_BIT, kRw | VK_ACCESS_2_TRANSFER_WRITE_BIT);
    }
}

void CullPass::recordClusters(VkCommandBuffer cmd, const Slot& s, uint32_t phase) const {
    // Clusters first: frustum and generalization once a frame, and with
    // occlusion culling once more before the late phase (hidden clusters
    // dropped). The per-group sums are added up with atomics: zero them.
    const VkDeviceSize clusters = clusterCount_, clusterGroups = CULL_GROUPS(clusters);
    vkCmdFillBuffer(cmd, s.clusterWork.get(), 4 * CLUSTER_WORK_SUMS(clusters), 4 * clusterGroups, 0);
    if (phase == CULL_PHASE_EARLY)  // which clusters have an object drawn early
        vkCmdFillBuffer(cmd, s.clusterWork.get(),
                        4 * CLUSTER_WORK_EARLY(clusters, VkDeviceSize(std::max<uint32_t>(objects_, 1))),
                        4 * clusters, 0);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kCompute, kRw);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, clusters_.get());
    vkCmdDispatch(cmd, clusterGroupsX_, clusterGroupsY_, 1);
    computeToCompute(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, clusterScan_.get());
    vkCmdDispatch(cmd, 1, 1, 1);
    computeToCompute(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, clusterScatter_.get());
    vkCmdDispatch(cmd, clusterGroupsX_, clusterGroupsY_, 1);
    vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kCompute | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                      kRw | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

void CullPass::recordObjects(VkCommandBuffer cmd, const Slot& s, bool hierarchical, bool deterministic) const {
    // One thread per object, or per object of the visible clusters (hierarchical).
    auto dispatchObjects = [&] {
        if (hierarchical) vkCmdDispatchIndirect(cmd, s.counters.get(), CULL_COUNTER_DISPATCH * 4);
        else vkCmdDispatch(cmd, groupsX_, groupsY_, 1);
    };
    if (deterministic) {
        // The classify step adds up its workgroups' commands here.
        vkCmdFillBuffer(cmd, s.groups.get(), 0, VK_WHOLE_SIZE, 0);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kCompute, kRw);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, classify_.get());
    dispatchObjects();
    if (!deterministic) return;
    computeToCompute(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, scan_.get());
    vkCmdDispatch(cmd, 1, 1, 1);
    computeToCompute(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, scatter_.get());
    dispatchObjects();
}

void CullPass::recordMerge(VkCommandBuffer cmd, bool deterministic) const {
    // One thread per object workgroup (cull_merge.glsl); those past this
    // phase's workgroups (hierarchical: fewer listed objects) return at once.
    const uint32_t threads = CULL_GROUPS(groupsX_ * groupsY_);
    computeToCompute(cmd);
    if (deterministic) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mergeCount_.get());
        vkCmdDispatch(cmd, threads, 1, 1);
        computeToCompute(cmd);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mergeScan_.get());
        vkCmdDispatch(cmd, 1, 1, 1);
        computeToCompute(cmd);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, merge_.get());
    vkCmdDispatch(cmd, threads, 1, 1);
}

void CullPass::recordTiles(VkCommandBuffer cmd) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tiles_.get());
    vkCmdDispatch(cmd, CULL_GROUPS(tileCount_), 1, 1);  // at most 65,535 groups (SceneBuffers holds no more tiles)
    computeToCompute(cmd);
}

void CullPass::copyCounts(VkCommandBuffer cmd, const Slot& s) const {
    // Final counts: to host-visible memory (the counters themselves stay
    // device-local: every object thread adds to them).
    vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferCopy region{0, 0, CULL_COUNTERS * 4};
    vkCmdCopyBuffer(cmd, s.counters.get(), s.countersHost.get(), 1, &region);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
}

void CullPass::copyObjectLod(VkCommandBuffer cmd, uint32_t slot, VkBuffer dst) const {
    const Slot& s = slots_[slot % kSlots];
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferCopy region{0, 0, VkDeviceSize(std::max<uint32_t>(objects_, 1)) * 4};
    vkCmdCopyBuffer(cmd, s.objectLod.get(), dst, 1, &region);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                   VK_ACCESS_2_HOST_READ_BIT);
}

IndirectDraws CullPass::faceDraws(uint32_t slot, uint32_t phase) const {
    const Slot& s = slots_[slot % kSlots];
    const bool late = phase == CULL_PHASE_LATE;
    const VkDeviceSize lateOffset =
        VkDeviceSize(CULL_LATE_FACE_FIRST(std::max<uint32_t>(objects_, 1))) * FACE_COMMAND_WORDS * 4;
    return {s.faceCommands.get(), late ? lateOffset : 0, s.counters.get(),
            4 * VkDeviceSize(late ? CULL_COUNTER_FACE_DRAWS_LATE : CULL_COUNTER_FACE_DRAWS), objects_};
}

IndirectDraws CullPass::drawnFaces(uint32_t slot, uint32_t phase) const {
    const Slot& s = slots_[slot % kSlots];
    if (!s.merged) return faceDraws(slot, phase);
    const bool late = phase == CULL_PHASE_LATE;
    const uint32_t n = std::max<uint32_t>(objects_, 1);
    const VkDeviceSize first = late ? CULL_MERGED_LATE_FACE_FIRST(n) : CULL_MERGED_FACE_FIRST(n);
    return {s.faceCommands.get(), first * FACE_COMMAND_WORDS * 4, s.counters.get(),
            4 * VkDeviceSize(late ? CULL_COUNTER_MERGED_FACE_DRAWS_LATE : CULL_COUNTER_MERGED_FACE_DRAWS), objects_};
}

IndirectDraws CullPass::edgeDraws(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    return {s.edgeCommands.get(), 0, s.counters.get(), 4 * VkDeviceSize(CULL_COUNTER_EDGE_DRAWS), objects_};
}

IndirectDraws CullPass::drawnEdges(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    if (!s.merged) return edgeDraws(slot);
    const VkDeviceSize first = CULL_MERGED_EDGE_FIRST(std::max<uint32_t>(objects_, 1));
    return {s.edgeCommands.get(), first * EDGE_COMMAND_WORDS * 4, s.counters.get(),
            4 * VkDeviceSize(CULL_COUNTER_MERGED_EDGE_DRAWS), objects_};
}

VkDeviceAddress CullPass::objectLodAddress(uint32_t slot) const { return slots_[slot % kSlots].objectLod.address(); }

CullCounts CullPass::counts(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    s.countersHost.invalidate();
    const auto* c = static_cast<const uint32_t*>(s.countersHost.mapped());
    CullCounts k;
    k.faceDraws = c[CULL_COUNTER_FACE_DRAWS] + c[CULL_COUNTER_FACE_DRAWS_LATE];
    k.edgeDraws = c[CULL_COUNTER_EDGE_DRAWS];
    k.fullTier = c[CULL_COUNTER_FULL];
    k.middleTier = c[CULL_COUNTER_MIDDLE];
    k.edgesDrawn = c[CULL_COUNTER_EDGES];
    k.frustumCulled = c[CULL_COUNTER_FRUSTUM_CULLED];
    k.prismsDrawn = c[CULL_COUNTER_PRISMS];
    k.generalizedAway = c[CULL_COUNTER_GENERALIZED];
    k.lateFaceDraws = c[CULL_COUNTER_FACE_DRAWS_LATE];
    k.occluded = c[CULL_COUNTER_OCCLUDED];
    k.clustersVisible = c[CULL_COUNTER_CLUSTERS];
    k.edgesFull = c[CULL_COUNTER_EDGES_FULL];
    k.clustersOccluded = c[CULL_COUNTER_CLUSTERS_OCCLUDED];
    k.mergedFaceDraws = s.merged ? c[CULL_COUNTER_MERGED_FACE_DRAWS] + c[CULL_COUNTER_MERGED_FACE_DRAWS_LATE] : k.faceDraws;
    k.mergedLateFaceDraws = s.merged ? c[CULL_COUNTER_MERGED_FACE_DRAWS_LATE] : k.lateFaceDraws;
    k.mergedEdgeDraws = s.merged ? c[CULL_COUNTER_MERGED_EDGE_DRAWS] : k.edgeDraws;
    k.tilesSelected = c[CULL_COUNTER_TILES_SELECTED];
    k.tiles = tileCount_;
    return k;
}

std::vector<uint32_t> CullPass::tileSelection(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    std::vector<uint32_t> words = readWords(ctx_, s.tileSelection.get(), s.tileSelection.size());
    words.resize(tileCount_);
    return words;
}

std::vector<uint32_t> CullPass::objectLod(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    return readWords(ctx_, s.objectLod.get(), s.objectLod.size());
}

std::vector<VkDrawIndexedIndirectCommand> CullPass::faceCommands(uint32_t slot, bool merged) const {
    const Slot& s = slots_[slot % kSlots];
    CullCounts c = counts(slot);
    merged = merged && s.merged;
    if (!merged) {
        c.mergedFaceDraws = c.faceDraws;
        c.mergedLateFaceDraws = c.lateFaceDraws;
    }
    const std::vector<uint32_t> words = readWords(ctx_, s.faceCommands.get(), s.faceCommands.size());
    const uint32_t n = std::max<uint32_t>(objects_, 1);
    const uint32_t early = merged ? CULL_MERGED_FACE_FIRST(n) : 0;
    const uint32_t late = merged ? CULL_MERGED_LATE_FACE_FIRST(n) : CULL_LATE_FACE_FIRST(n);
    std::vector<VkDrawIndexedIndirectCommand> out;
    auto take = [&](uint32_t first, uint32_t count) {
        for (uint32_t k = 0; k < count; ++k) {
            VkDrawIndexedIndirectCommand d;
            std::memcpy(&d, &words[(first + k) * FACE_COMMAND_WORDS], sizeof d);
            out.push_back(d);
        }
    };
    take(early, c.mergedFaceDraws - c.mergedLateFaceDraws);
    take(late, c.mergedLateFaceDraws);
    return out;
}

std::vector<VkDrawIndirectCommand> CullPass::edgeCommands(uint32_t slot, bool merged) const {
    const Slot& s = slots_[slot % kSlots];
    const CullCounts c = counts(slot);
    merged = merged && s.merged;
    const std::vector<uint32_t> words = readWords(ctx_, s.edgeCommands.get(), s.edgeCommands.size());
    const uint32_t first = merged ? CULL_MERGED_EDGE_FIRST(std::max<uint32_t>(objects_, 1)) : 0;
    std::vector<VkDrawIndirectCommand> out(merged ? c.mergedEdgeDraws : c.edgeDraws);
    for (size_t k = 0; k < out.size(); ++k)
        std::memcpy(&out[k], &words[(first + k) * EDGE_COMMAND_WORDS], sizeof out[k]);
    return out;
}

std::vector<uint32_t> CullPass::drawnObjects(uint32_t slot) const {
    std::vector<uint32_t> ids = faceCommandOrder(slot);
    std::sort(ids.begin(), ids.end());
    return ids;
}

std::vector<uint32_t> CullPass::faceCommandOrder(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    CullCounts c = counts(slot);
    std::vector<uint32_t> words = readWords(ctx_, s.faceCommands.get(), s.faceCommands.size());
    std::vector<uint32_t> ids;
    const uint32_t lateBase = CULL_LATE_FACE_FIRST(std::max<uint32_t>(objects_, 1));
    for (uint32_t k = 0; k < c.faceDraws - c.lateFaceDraws; ++k)
        ids.push_back(words[k * FACE_COMMAND_WORDS + FACE_COMMAND_OBJECT]);
    for (uint32_t k = 0; k < c.lateFaceDraws; ++k)
        ids.push_back(words[(lateBase + k) * FACE_COMMAND_WORDS + FACE_COMMAND_OBJECT]);
    return ids;
}

std::vector<CullPass::FaceDraw> CullPass::faceDraws(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    CullCounts c = counts(slot);
    std::vector<uint32_t> words = readWords(ctx_, s.faceCommands.get(), s.faceCommands.size());
    std::vector<FaceDraw> out;
    auto add = [&](uint32_t k) {
        const uint32_t* w = &words[size_t(k) * FACE_COMMAND_WORDS];
        out.push_back({w[FACE_COMMAND_OBJECT], w[2], w[0]});
    };
    const uint32_t lateBase = CULL_LATE_FACE_FIRST(std::max<uint32_t>(objects_, 1));
    for (uint32_t k = 0; k < c.faceDraws - c.lateFaceDraws; ++k) add(k);
    for (uint32_t k = 0; k < c.lateFaceDraws; ++k) add(lateBase + k);
    return out;
}

}  // namespace vedute::render
