#include "render/compute_stroke_pass.hpp"

#include "render/edge_push_constants.hpp"
#include "render/edge_buffer.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_buffers.hpp"
#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/image.hpp"
#include "vk/pipeline.hpp"

#include <algorithm>
#include <cstring>

namespace vedute::render {

namespace {

using PushConstants = EdgePushConstants;

enum Binding : uint32_t {
    kEdgeUniforms = 0, kStrokes = 1, kParams = 2, kHostCommands = 3, kIndirectCommands = 4, kIndirectCount = 5,
    kControl = 6, kCommandStarts = 7, kRecords = 8, kTiles = 9, kLists = 10, kDepth = 11, kColor = 12, kBindings
};

constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 kReadWrite = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
// Record and list capacities: first sizes, and the most they grow to
// (64 B a stroke, 4 B an entry: 256 MiB each at most).
constexpr uint32_t kFirstStrokes = 1u << 18, kMostStrokes = 1u << 22;
constexpr uint32_t kFirstEntries = 1u << 20, kMostEntries = 1u << 26;

std::string strokeKey(const EdgeStyle& e) {
    return e.startImage.empty() ? "procedural:" + e.procedural : e.startImage + "|" + e.middleImage + "|" + e.endImage;
}

// Room for `need` with a quarter to spare, within [first, most].
uint32_t grown(uint32_t have, uint32_t need, uint32_t first, uint32_t most) {
    if (have >= need && have >= first) return have;
    uint64_t want = std::max<uint64_t>({first, have, uint64_t(need) + need / 4});
    return uint32_t(std::min<uint64_t>(want, most));
}

void computeBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src, VkAccessFlags2 srcAccess) {
    vk::memoryBarrier(cmd, src, srcAccess, kCompute | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                      kReadWrite | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

}  // namespace

ComputeStrokePass::ComputeStrokePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout) : ctx_(ctx) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b < kBindings; ++b) {
        VkDescriptorType type = b == kStrokes || b == kDepth ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER
                                : b == kColor                ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE
                                                             : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings.push_back({b, type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    }
    layout_ = vk::createSetLayout(ctx, bindings);
    pool_ = vk::createPool(ctx, kSlots,
                           {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, (kBindings - 3) * kSlots},
                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * kSlots},
                            {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kSlots}});
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    for (Slot& s : slots_) {
        s.edgeUniforms = vk::Buffer(ctx, sizeof(gpu::EdgeUniforms), storage, vk::MemoryUse::Upload, "stroke uniforms");
        s.params = vk::Buffer(ctx, STROKE_PARAMS * 4, storage, vk::MemoryUse::Upload, "stroke constants");
        s.countersHost = vk::Buffer(ctx, STROKE_COUNTERS * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                    vk::MemoryUse::Readback, "stroke counters read-back");
        s.set = vk::allocateSet(ctx, pool_.get(), layout_.get());
        s.steps = std::make_shared<vk::GpuTimer>(ctx, 8);
    }
    control_ = vk::Buffer(ctx, STROKE_COUNTERS * 4,
                          storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                              VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          vk::MemoryUse::DeviceLocal, "stroke counters");
    empty_ = vk::Buffer(ctx, 16, storage, vk::MemoryUse::DeviceLocal, "no indirect strokes");

    VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(PushConstants)};
    pipelineLayout_ = vk::createPipelineLayout(ctx, {frameLayout, layout_.get()}, {push});
    commands_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "stroke_commands.comp");
    count_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "stroke_bin_count.comp");
    tiles_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "stroke_tiles.comp");
    scatter_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "stroke_bin_scatter.comp");
    sort_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "stroke_sort.comp");
    raster_ = vk::createComputePipeline(ctx, pipelineLayout_.get(), "stroke_raster.comp");

    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler smp;
    vk::check(vkCreateSampler(ctx.device(), &sci, nullptr, &smp), "vkCreateSampler");
    depthSampler_ = vk::Sampler(ctx.device(), smp);
}

void ComputeStrokePass::setStrokes(const EdgeStyle& style, FrameContext& f) {
    std::string key = strokeKey(style);
    if (atlas_ && key == strokeKey_) return;
    auto next = std::make_unique<StrokeAtlas>(ctx_, strokeSetFor(style));
    f.retireUnused(std::move(atlas_));  // earlier frames may still sample it
    atlas_ = std::move(next);
    strokeKey_ = std::move(key);
}

void ComputeStrokePass::sizeBuffers(FrameContext& f) {
    auto replace = [&](vk::Buffer& b, VkDeviceSize bytes, const char* what) {
        f.retireUnused(std::make_unique<vk::Buffer>(std::move(b)));
        b = vk::Buffer(ctx_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       vk::MemoryUse::DeviceLocal, what);
    };
    const uint32_t tx = (f.target.width() + STROKE_TILE - 1) / STROKE_TILE;
    const uint32_t ty = (f.target.height() + STROKE_TILE - 1) / STROKE_TILE;
    if (tx != tilesX_ || ty != tilesY_ || !tileWords_) {
        tilesX_ = tx, tilesY_ = ty;
        replace(tileWords_, VkDeviceSize(3) * tx * ty * 4, "stroke tiles");
    }
    const uint32_t strokes = grown(strokeCapacity_, needs_->strokes, kFirstStrokes, kMostStrokes);
    if (strokes != strokeCapacity_) {
        strokeCapacity_ = strokes;
        replace(records_, VkDeviceSize(strokes) * STROKE_RECORD_VEC4 * 16, "stroke records");
    }
    const uint32_t entries = grown(listCapacity_, needs_->entries, kFirstEntries, kMostEntries);
    if (entries != listCapacity_) {
        listCapacity_ = entries;
        replace(lists_, VkDeviceSize(entries) * 4, "stroke tile lists");
    }
}

void ComputeStrokePass::prepare(FrameContext& f) {
    if (!f.computeStrokes) return;
    setStrokes(f.style.edges, f);
    sizeBuffers(f);
    Slot& s = slots_[f.slot % kSlots];
    gpu::EdgeUniforms u = edgeUniforms(f.style.edges);
    std::memcpy(s.edgeUniforms.mapped(), &u, sizeof u);
    s.edgeUniforms.flush();
}

std::vector<ResourceUse> ComputeStrokePass::uses(const FrameContext&) const {
    return {{FrameResource::Draws, kCompute, VK_ACCESS_2_SHADER_STORAGE_READ_BIT},
            {FrameResource::Color, kCompute, kReadWrite},
            {FrameResource::Depth, kCompute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT}};
}

// The host's commands into the slot's buffer, and the frame's constants.
void ComputeStrokePass::writeParams(FrameContext& f) {
    Slot& s = slots_[f.slot % kSlots];
    const DrawList& d = f.edges;
    const uint32_t host = uint32_t(d.edges.size());
    const uint32_t indirect = d.indirectEdges ? d.indirectEdges.maxDraws : 0u;
    if (!s.hostCommands || s.hostCommands.size() < std::max(host, 1u) * sizeof(VkDrawIndirectCommand))
        s.hostCommands = vk::Buffer(ctx_, std::max(host, 64u) * sizeof(VkDrawIndirectCommand),
                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload, "host stroke commands");
    if (host > 0) std::memcpy(s.hostCommands.mapped(), d.edges.data(), host * sizeof(VkDrawIndirectCommand));
    s.hostCommands.flush();
    if (host + indirect + 1 > commandCapacity_) {
        commandCapacity_ = host + indirect + 1;
        f.retireUnused(std::make_unique<vk::Buffer>(std::move(commandStarts_)));
        commandStarts_ = vk::Buffer(ctx_, VkDeviceSize(commandCapacity_) * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                    vk::MemoryUse::DeviceLocal, "stroke command starts");
    }
    uint32_t p[STROKE_PARAMS] = {};
    p[STROKE_PARAM_HOST_COMMANDS] = host;
    p[STROKE_PARAM_INDIRECT_MAX] = indirect;
    p[STROKE_PARAM_INDIRECT_FIRST] = uint32_t(d.indirectEdges.offset / sizeof(VkDrawIndirectCommand));
    p[STROKE_PARAM_INDIRECT_COUNT_WORD] = uint32_t(d.indirectEdges.countOffset / 4);
    p[STROKE_PARAM_TILES_X] = tilesX_;
    p[STROKE_PARAM_TILES_Y] = tilesY_;
    p[STROKE_PARAM_STROKE_CAPACITY] = strokeCapacity_;
    p[STROKE_PARAM_LIST_CAPACITY] = listCapacity_;
    p[STROKE_PARAM_HIDDEN] = f.style.edges.hiddenEnabled ? 1u : 0u;
    p[STROKE_PARAM_WIDTH] = f.target.width();
    p[STROKE_PARAM_HEIGHT] = f.target.height();
    std::memcpy(s.params.mapped(), p, sizeof p);
    s.params.flush();
}

void ComputeStrokePass::writeDescriptors(FrameContext& f) {
    Slot& s = slots_[f.slot % kSlots];
    const IndirectDraws& in = f.edges.indirectEdges;
    vk::writeStorageBuffer(ctx_, s.set, kEdgeUniforms, s.edgeUniforms.get());
    vk::writeSampledImage(ctx_, s.set, kStrokes, atlas_->sampler(), atlas_->view());
    vk::writeStorageBuffer(ctx_, s.set, kParams, s.params.get());
    vk::writeStorageBuffer(ctx_, s.set, kHostCommands, s.hostCommands.get());
    vk::writeStorageBuffer(ctx_, s.set, kIndirectCommands, in ? in.commands : empty_.get());
    vk::writeStorageBuffer(ctx_, s.set, kIndirectCount, in ? in.count : empty_.get());
    vk::writeStorageBuffer(ctx_, s.set, kControl, control_.get());
    vk::writeStorageBuffer(ctx_, s.set, kCommandStarts, commandStarts_.get());
    vk::writeStorageBuffer(ctx_, s.set, kRecords, records_.get());
    vk::writeStorageBuffer(ctx_, s.set, kTiles, tileWords_.get());
    vk::writeStorageBuffer(ctx_, s.set, kLists, lists_.get());
    vk::writeSampledImage(ctx_, s.set, kDepth, depthSampler_.get(), f.target.depth().view());
    vk::writeStorageImage(ctx_, s.set, kColor, f.target.color().view());
}

void ComputeStrokePass::record(FrameContext& f) {
    if (!f.edges.hasEdges()) return;
    writeParams(f);
    writeDescriptors(f);
    Slot& s = slots_[f.slot % kSlots];
    s.steps->reset(f.cmd);
    const VkDeviceAddress lod = f.edges.objectLod;
    const VkDeviceAddress edges = f.scene.edges().address(), objects = f.scene.objects().address();
    PushConstants pc{uint32_t(edges), uint32_t(edges >> 32), uint32_t(lod), uint32_t(lod >> 32), 0, 0,
                     lod ? 1u : 0u, f.scene.objects().count(), uint32_t(objects), uint32_t(objects >> 32)};
    VkDescriptorSet sets[2] = {f.frameSet, s.set};
    vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    vkCmdPushConstants(f.cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
    dispatches(f, *s.steps);

    vkCmdCopyBuffer(f.cmd, control_.get(), s.countersHost.get(), 1,
                    std::array<VkBufferCopy, 1>{{{0, 0, STROKE_COUNTERS * 4}}}.data());
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    f.onComplete.push_back([needs = needs_, host = &s.countersHost, steps = s.steps, strokes = strokeCapacity_,
                            entries = listCapacity_](FrameStats& st) {
        host->invalidate();
        const auto* c = static_cast<const uint32_t*>(host->mapped());
        StrokeBinCounts& b = st.strokeBins;
        b = {c[STROKE_COUNTER_SUBMITTED], c[STROKE_COUNTER_DRAWN], c[STROKE_COUNTER_ENTRIES],
             c[STROKE_COUNTER_TILE_MAX], strokes, entries, false};
        b.overflow = b.submitted > strokes || b.tileEntries > entries;
        b.steps = steps->results();
        needs->strokes = std::max(needs->strokes, b.submitted);
        needs->entries = std::max(needs->entries, b.tileEntries);
    });
}

void ComputeStrokePass::dispatches(FrameContext& f, vk::GpuTimer& steps) {
    VkCommandBuffer cmd = f.cmd;
    const OffscreenTarget& t = f.target;
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const uint32_t tileWords = 3 * tilesX_ * tilesY_;
    vkCmdFillBuffer(cmd, control_.get(), 0, VK_WHOLE_SIZE, 0);
    vkCmdFillBuffer(cmd, tileWords_.get(), 0, VkDeviceSize(tileWords) * 4, 0);
    computeBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    // Each step after the last one's writes, in its own timestamp pair.
    auto step = [&](const char* name, VkPipeline pipeline, auto&& dispatch) {
        steps.begin(cmd, name);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        dispatch();
        steps.end(cmd);
        computeBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    };
    const auto perStroke = [&] { vkCmdDispatchIndirect(cmd, control_.get(), STROKE_COUNTER_DISPATCH * 4); };
    const auto once = [&] { vkCmdDispatch(cmd, 1, 1, 1); };
    step("commands", commands_.get(), once);
    step("count", count_.get(), perStroke);
    step("tiles", tiles_.get(), once);
    step("scatter", scatter_.get(), perStroke);
    step("sort", sort_.get(), [&] { vkCmdDispatch(cmd, (tilesX_ * tilesY_ + STROKE_GROUP - 1) / STROKE_GROUP, 1, 1); });

    // The faces' colour and depth, from attachments to what compute reads and writes.
    vk::imageBarrier(cmd, t.color().get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kCompute, kReadWrite);
    vk::imageBarrier(cmd, t.depth().get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kCompute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    steps.begin(cmd, "raster");
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, raster_.get());
    vkCmdDispatch(cmd, tilesX_, tilesY_, 1);
    steps.end(cmd);
    vk::imageBarrier(cmd, t.color().get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kCompute, kReadWrite,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    vk::imageBarrier(cmd, t.depth().get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kCompute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                     depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    // The counters to the host (the copy after this pass's last write of them).
    vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace vedute::render
