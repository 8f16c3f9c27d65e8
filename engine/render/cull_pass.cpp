#include "render/cull_pass.hpp"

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

constexpr uint32_t kGroupSize = CULL_GROUP_SIZE;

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

CullPass::CullPass(vk::Context& ctx, const SceneBuffers& scene)
    : ctx_(ctx), sceneId_(scene.id()), objects_(scene.objects().count()) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    layout_ = vk::createSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, cs, nullptr},
                                        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                        {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                        {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                        {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                        {5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                        {6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr}});
    pool_ = vk::createPool(ctx, kSlots,
                           {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSlots}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 6 * kSlots}});
    pipelineLayout_ = vk::createPipelineLayout(ctx, {layout_.get()});
    classify_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "cull.comp");
    scan_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "cull_scan.comp");
    scatter_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "cull_scatter.comp");
    const uint32_t groups = (objects_ + kGroupSize - 1) / kGroupSize;
    // At most 65,535 workgroups per dimension (lavapipe): spread over y.
    groupsX_ = std::min<uint32_t>(groups, 65535);
    groupsY_ = groupsX_ ? (groups + groupsX_ - 1) / groupsX_ : 0;

    const VkDeviceSize n = std::max<uint32_t>(objects_, 1);
    const VkBufferUsageFlags indirect =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    for (Slot& s : slots_) {
        s.uniforms = vk::Buffer(ctx, sizeof(gpu::CullUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                vk::MemoryUse::Upload, "cull uniforms");
        s.faceCommands = vk::Buffer(ctx, n * 20, indirect, vk::MemoryUse::DeviceLocal, "face draw commands");
        s.edgeCommands = vk::Buffer(ctx, n * 16, indirect, vk::MemoryUse::DeviceLocal, "edge draw commands");
        // Counters are read on the host a frame later (stats): host-visible.
        s.counters = vk::Buffer(ctx, CULL_COUNTERS * 4, indirect | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                vk::MemoryUse::Readback, "cull counters");
        s.objectLod = vk::Buffer(ctx, n * 4,
                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                 vk::MemoryUse::DeviceLocal, "object LOD");
        s.groups = vk::Buffer(ctx, std::max<VkDeviceSize>(groupsX_ * groupsY_, 1) * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                              vk::MemoryUse::DeviceLocal, "cull group sums");
        s.set = vk::allocateSet(ctx, pool_.get(), layout_.get());
        vk::writeUniformBuffer(ctx, s.set, 0, s.uniforms.get(), sizeof(gpu::CullUniforms));
        vk::writeStorageBuffer(ctx, s.set, 1, scene.objects().get());
        vk::writeStorageBuffer(ctx, s.set, 2, s.faceCommands.get());
        vk::writeStorageBuffer(ctx, s.set, 3, s.edgeCommands.get());
        vk::writeStorageBuffer(ctx, s.set, 4, s.counters.get());
        vk::writeStorageBuffer(ctx, s.set, 5, s.objectLod.get());
        vk::writeStorageBuffer(ctx, s.set, 6, s.groups.get());
    }
}

void CullPass::record(VkCommandBuffer cmd, uint32_t slot, const gpu::CullUniforms& uniforms) {
    Slot& s = slots_[slot % kSlots];
    gpu::CullUniforms u = uniforms;
    u.counts.z = groupsX_ * groupsY_;
    std::memcpy(s.uniforms.mapped(), &u, sizeof u);
    s.uniforms.flush();
    vkCmdFillBuffer(cmd, s.counters.get(), 0, VK_WHOLE_SIZE, 0);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    if (groupsX_ == 0) return;
    const VkAccessFlags2 rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    const VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 1, &s.set, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, classify_.get());
    vkCmdDispatch(cmd, groupsX_, groupsY_, 1);
    if (u.counts.y & CULL_FLAG_DETERMINISTIC) {
        vk::memoryBarrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute, rw);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, scan_.get());
        vkCmdDispatch(cmd, 1, 1, 1);
        vk::memoryBarrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute, rw);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, scatter_.get());
        vkCmdDispatch(cmd, groupsX_, groupsY_, 1);
    }
    // Indirect draws and vertex shaders read the results; the host reads the
    // counters after the frame's fence (stats).
    vk::memoryBarrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                       VK_PIPELINE_STAGE_2_HOST_BIT,
                   VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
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

CullOutput CullPass::output(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    return {s.faceCommands.get(), s.edgeCommands.get(), s.counters.get(), s.objectLod.address(), objects_};
}

CullCounts CullPass::counts(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    s.counters.invalidate();
    const auto* c = static_cast<const uint32_t*>(s.counters.mapped());
    return {c[CULL_COUNTER_FACE_DRAWS], c[CULL_COUNTER_EDGE_DRAWS], c[CULL_COUNTER_FULL],
            c[CULL_COUNTER_MIDDLE],     c[CULL_COUNTER_EDGES],      c[CULL_COUNTER_FRUSTUM_CULLED],
            c[CULL_COUNTER_PRISMS],     c[CULL_COUNTER_GENERALIZED]};
}

std::vector<uint32_t> CullPass::objectLod(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    return readWords(ctx_, s.objectLod.get(), s.objectLod.size());
}

std::vector<uint32_t> CullPass::drawnObjects(uint32_t slot) const {
    const Slot& s = slots_[slot % kSlots];
    uint32_t n = counts(slot).faceDraws;
    std::vector<uint32_t> words = readWords(ctx_, s.faceCommands.get(), s.faceCommands.size());
    std::vector<uint32_t> ids;
    for (uint32_t k = 0; k < n; ++k) ids.push_back(words[k * 5 + 4]);
    std::sort(ids.begin(), ids.end());
    return ids;
}

}  // namespace vedute::render
