// The compute stroke path (issue 14): the same strokes as the edge pass
// (strokeQuad() of edge_expand.glsl: widths, colours, jitter, overshoot,
// tilt, depth bias, LOD tiers and fade; the same stroke textures through
// stroke_ink.glsl), from the same edge draw commands, rasterized in compute
// instead of as quads: the commands prefix-summed to stroke numbers in draw
// order, the strokes binned into 16 x 16 pixel tiles (count, prefix sum,
// scatter), each tile's list sorted back into draw order, and a workgroup
// per tile that blends its strokes over its pixels, depth-tested against
// the faces' depth, as the quad path's blend state does (stroke_common.glsl).
//
// Chosen by FrameSettings::strokes; needs a single-sample target with a
// storage-capable colour (the renderer falls back to quads otherwise).
// Bounded memory: the stroke records and tile lists have a capacity; what
// does not fit is dropped that frame (FrameStats::strokeBins.overflow) and
// the buffers grow for the next frame.
#pragma once

#include "render/frame_pass.hpp"
#include "render/stroke_atlas.hpp"
#include "vk/buffer.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/handle.hpp"

#include <array>
#include <memory>
#include <string>

namespace vedute::render {

class ComputeStrokePass : public FramePass {
public:
    static constexpr uint32_t kSlots = kFramesInFlight;

    ComputeStrokePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout);

    const char* name() const override { return "edges_compute"; }
    // Stroke textures, buffers sized for the target and for what the last
    // completed frames needed, the slot's constants.
    void prepare(FrameContext& f) override;
    bool active(const FrameContext& f) const override { return f.computeStrokes; }
    bool drawsStrokes() const override { return true; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;

private:
    struct Slot {
        vk::Buffer edgeUniforms, params, hostCommands, countersHost;
        VkDescriptorSet set = VK_NULL_HANDLE;
        std::shared_ptr<vk::GpuTimer> steps;  // the dispatches' GPU times (StrokeBinCounts::steps)
    };
    // What the frames completed so far needed (written after their fences).
    struct Needs {
        uint32_t strokes = 0, entries = 0;
    };
    void setStrokes(const EdgeStyle& style, FrameContext& f);
    void sizeBuffers(FrameContext& f);
    void writeParams(FrameContext& f);
    void writeDescriptors(FrameContext& f);
    void dispatches(FrameContext& f, vk::GpuTimer& steps);

    vk::Context& ctx_;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline commands_, count_, tiles_, scatter_, sort_, raster_;
    vk::Sampler depthSampler_;
    std::unique_ptr<StrokeAtlas> atlas_;
    std::string strokeKey_;
    std::array<Slot, kSlots> slots_;
    // Shared by the slots: frames run one after the other on the GPU (the
    // renderer's frame-start barrier).
    vk::Buffer control_, commandStarts_, records_, tileWords_, lists_, empty_;
    uint32_t strokeCapacity_ = 0, listCapacity_ = 0, commandCapacity_ = 0;
    uint32_t tilesX_ = 0, tilesY_ = 0;
    std::shared_ptr<Needs> needs_ = std::make_shared<Needs>();
};

}  // namespace vedute::render
