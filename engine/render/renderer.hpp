// Records and submits frames: per-frame uniforms and command buffers (a ring
// of frames in flight, each with its fence), GPU timestamps per pass, and
// deferred deletion. Passes are owned here and never reach into each other.
#pragma once

#include "render/cpu_cull.hpp"
#include "render/cull_pass.hpp"
#include "render/edge_pass.hpp"
#include "render/screen_edge_pass.hpp"
#include "render/style.hpp"
#include "render/tone_pass.hpp"
#include "vk/buffer.hpp"
#include "vk/deletion_queue.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/pipeline_stats.hpp"

#include <array>
#include <chrono>
#include <optional>
#include <memory>
#include <string>
#include <vector>

namespace vedute::render {

struct Camera;
class SceneBuffers;
class OffscreenTarget;
class DepthPyramid;

// Culling (issue 6a baselines): GPU-driven (compute cull + indirect draws,
// the default); Direct (everything, one draw per pass); CpuPerObject (the
// host culls every object each frame with the GPU's rules, LOD included, and
// records one draw per visible object: see cpu_cull.hpp).
enum class CullMode { GpuDriven, Direct, CpuPerObject };
// Edges as object-space strokes (the default) or detected in screen space
// from the depth buffer (issue 6c baseline: see screen_edge_pass.hpp).
enum class EdgeMethod { Strokes, ScreenSpace };

struct FrameStats {
    uint64_t frame = 0;                 // the frame's number (1, 2, ...)
    double gpuMs = 0.0;                 // sum of the passes' GPU times (read-back included)
    std::vector<vk::PassTime> passes;   // per pass, from timestamps
    double cpuRecordMs = 0.0;           // recording + submit on the host
    double wallMs = 0.0;                // start of recording to completion (pipelined: to when seen complete), host clock
    uint64_t trianglesSubmitted = 0;
    uint64_t edgesSubmitted = 0;
    bool gpuDriven = false;  // drawn from the cull pass's indirect commands
    CullCounts cull;         // what the cull pass kept (when gpuDriven or cpuCulled)
    bool cpuCulled = false;  // CullMode::CpuPerObject: cull counted on the host, faceDraws/edgeDraws = draw calls
    // Pipeline-statistics counts per pass (cull, tone, edges); empty when the
    // device has no pipeline-statistics queries.
    std::vector<vk::PassPipelineCounts> pipeline;
};

class Renderer {
public:
    static constexpr uint32_t kFramesInFlight = 2;

    Renderer(vk::Context& ctx, const TargetFormats& formats);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders one frame into the target, waits for it, and leaves the pixels
    // in the target's read-back buffer.
    FrameStats renderOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                               const Style& style);
    // Pipelined frames (a viewer): records and submits one frame without
    // waiting for the GPU (only, when both slots are busy, for the older
    // frame), and returns the statistics of the newest frame completed since
    // the last call, read without a stall: a frame (or two) late; nullopt
    // when none completed. The pixels are in the target once finish() returns.
    std::optional<FrameStats> submitOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                                              const Style& style);
    // Waits for every submitted frame; the newest one's statistics not yet returned.
    std::optional<FrameStats> finish();

    // Benchmark baselines (see BENCHMARKS.md); the default is the engine's way.
    void setEdgeSource(EdgeSource s) { edgeSource_ = s; }
    // GPU-driven frames (compute culling + indirect draws), on by default;
    // off draws everything with one direct draw per pass.
    void setCulling(bool on) { culling_ = on; cpuCulling_ = false; }
    void setCullMode(CullMode m) { culling_ = m == CullMode::GpuDriven; cpuCulling_ = m == CullMode::CpuPerObject; }
    // Strokes (default) or screen-space edge detection (pass "screen_edges").
    void setEdgeMethod(EdgeMethod m) { edgeMethod_ = m; }
    // Deterministic (ordered) compaction, on by default: bit-identical
    // frames. Off: atomics, faster, draw order varies.
    void setDeterministicCulling(bool on) { deterministic_ = on; }
    // Two-phase Hi-Z occlusion culling, on by default (also a style flag,
    // edges.lod.occlusion_culling); only in GPU-driven frames.
    void setOcclusionCulling(bool on) { occlusion_ = on; }
    // Hierarchical culling (clusters of a patch's buildings first), on by default.
    void setHierarchicalCulling(bool on) { hierarchical_ = on; }


    vk::DeletionQueue& deletionQueue() { return deletions_; }
    uint64_t frameNumber() const { return frameNumber_; }
    // The cull pass of the scene last drawn GPU-driven (null before), and the
    // frame slot of the last frame, for statistics read after it (benchmark).
    const CullPass* cullPass() const { return cullPass_.get(); }
    uint32_t lastSlot() const { return uint32_t((frameNumber_ + kFramesInFlight - 1) % kFramesInFlight); }

private:
    struct Frame {
        vk::Buffer uniforms;
        VkDescriptorSet set = VK_NULL_HANDLE;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        vk::Fence fence;
        vk::GpuTimer timer;
        vk::PipelineStats pipeline;
        uint64_t number = 0;  // frame number last submitted in this slot
        // Its statistics until read back (after the fence): what the host knew at submit.
        FrameStats pending;
        bool pendingValid = false;
        const CullPass* cull = nullptr;  // the cull pass it used (kept alive by deferred deletion)
        std::chrono::steady_clock::time_point started;  // when its recording began
    };
    Frame& beginFrame();  // waits for the slot's previous use, collects deletions
    // Records and submits one frame; its statistics wait in the frame's `pending`.
    Frame& recordFrame(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam, const Style& style);
    FrameStats collect(Frame& f);  // after its fence: GPU times, pipeline counts, cull counts
    void waitFence(VkFence fence) const;

    vk::Context& ctx_;
    TargetFormats formats_;
    vk::DescriptorSetLayout frameLayout_;
    vk::DescriptorPool pool_;
    vk::CommandPool cmdPool_;
    std::array<Frame, kFramesInFlight> frames_;
    std::unique_ptr<TonePass> tonePass_;
    std::unique_ptr<EdgePass> edgePass_;
    std::string strokeKey_;  // which stroke textures the edge pass holds
    EdgeSource edgeSource_ = EdgeSource::Pulled;
    bool culling_ = true;
    bool deterministic_ = true;
    bool cpuCulling_ = false;
    EdgeMethod edgeMethod_ = EdgeMethod::Strokes;
    std::unique_ptr<CpuCuller> cpuCuller_;        // CullMode::CpuPerObject, for the scene last drawn
    std::unique_ptr<ScreenEdgePass> screenEdges_;  // EdgeMethod::ScreenSpace, made on first use
    std::unique_ptr<CullPass> cullPass_;  // for the scene last drawn
    bool occlusion_ = true;
    bool hierarchical_ = true;
    std::unique_ptr<DepthPyramid> pyramid_;  // for the target last drawn with occlusion
    uint64_t pyramidTarget_ = 0;

    vk::DeletionQueue deletions_;
    uint64_t frameNumber_ = 0;
    uint64_t completedFrame_ = 0;
    std::optional<FrameStats> latest_;  // completed, not yet returned (pipelined frames)
};

}  // namespace vedute::render
