// Records and submits frames: per-frame uniforms and command buffers (a ring
// of frames in flight, each with its fence), GPU timestamps per pass, and
// deferred deletion. Passes are owned here and never reach into each other.
#pragma once

#include "render/cull_pass.hpp"
#include "render/edge_pass.hpp"
#include "render/style.hpp"
#include "render/tone_pass.hpp"
#include "vk/buffer.hpp"
#include "vk/deletion_queue.hpp"
#include "vk/gpu_timer.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace vedute::render {

struct Camera;
class SceneBuffers;
class OffscreenTarget;

struct FrameStats {
    double gpuMs = 0.0;                 // sum of the passes' GPU times (read-back included)
    std::vector<vk::PassTime> passes;   // per pass, from timestamps
    double cpuRecordMs = 0.0;           // recording + submit on the host
    double wallMs = 0.0;                // submit to completion, host clock
    uint64_t trianglesSubmitted = 0;
    uint64_t edgesSubmitted = 0;
    bool gpuDriven = false;  // drawn from the cull pass's indirect commands
    CullCounts cull;         // what the cull pass kept (when gpuDriven)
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

    // Benchmark baselines (see BENCHMARKS.md); the default is the engine's way.
    void setEdgeSource(EdgeSource s) { edgeSource_ = s; }
    // GPU-driven frames (compute culling + indirect draws), on by default;
    // off draws everything with one direct draw per pass.
    void setCulling(bool on) { culling_ = on; }
    // Deterministic (ordered) compaction, on by default: bit-identical
    // frames. Off: atomics, faster, draw order varies.
    void setDeterministicCulling(bool on) { deterministic_ = on; }


    vk::DeletionQueue& deletionQueue() { return deletions_; }
    uint64_t frameNumber() const { return frameNumber_; }

private:
    struct Frame {
        vk::Buffer uniforms;
        VkDescriptorSet set = VK_NULL_HANDLE;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        vk::Fence fence;
        vk::GpuTimer timer;
        uint64_t number = 0;  // frame number last submitted in this slot
    };
    Frame& beginFrame();  // waits for the slot's previous use, collects deletions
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
    std::unique_ptr<CullPass> cullPass_;  // for the scene last drawn

    vk::DeletionQueue deletions_;
    uint64_t frameNumber_ = 0;
    uint64_t completedFrame_ = 0;
};

}  // namespace vedute::render
