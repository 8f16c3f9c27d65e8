// Records and submits frames: per-frame uniforms and command buffers (a ring
// of frames in flight, each with its fence), and deferred deletion. What a
// frame draws is its list of passes (see the constructor: cull, shadow_map,
// tone, hiz, cull_late, tone_late, shadows, edges, edges_compute, readback), recorded in order over one
// FrameContext by PassList; benchmark baselines swap passes by name.
#pragma once

#include "render/frame_pass.hpp"
#include "render/pass_list.hpp"
#include "render/target_formats.hpp"
#include "vk/buffer.hpp"
#include "vk/deletion_queue.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/pipeline_stats.hpp"

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string_view>

namespace vedute::render {

class Renderer {
public:
    static constexpr uint32_t kFramesInFlight = render::kFramesInFlight;

    Renderer(vk::Context& ctx, const TargetFormats& formats);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders one frame into the target, waits for it, and leaves the pixels
    // in the target's read-back buffer.
    FrameStats renderOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                               const Style& style);
    // The same for a window of a larger image (a poster's tile, the
    // target's size): the pixels the whole image, rendered with `cam`, has
    // there. Throws vedute::Error when the window's size is not the target's.
    FrameStats renderOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                               const Style& style, const ImageWindow& window);
    // Pipelined frames (a viewer): records and submits one frame without
    // waiting for the GPU (only, when both slots are busy, for the older
    // frame), and returns the statistics of the newest frame completed since
    // the last call, read without a stall: a frame (or two) late; nullopt
    // when none completed. The pixels are in the target once finish() returns.
    std::optional<FrameStats> submitOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                                              const Style& style);
    // Waits for every submitted frame; the newest one's statistics not yet returned.
    std::optional<FrameStats> finish();

    // How the engine draws (GPU culling, occlusion, ...); read at each frame.
    FrameSettings& settings() { return settings_; }
    const FrameSettings& settings() const { return settings_; }
    // Swaps the frame's pass of this name for another (a benchmark baseline,
    // see engine/baselines/); the old one is destroyed once the frames that
    // used it completed.
    void replacePass(std::string_view name, std::unique_ptr<FramePass> pass);
    // Adds a pass to the frame just before the pass of this name (an
    // overlay such as the viewer's UI: after the edges, before the
    // read-back, so what it draws is read back and presented too). Takes
    // effect from the next frame.
    void addPass(std::unique_ptr<FramePass> pass, std::string_view before = "readback");

    vk::Context& context() const { return ctx_; }
    const TargetFormats& formats() const { return formats_; }
    VkDescriptorSetLayout frameLayout() const { return frameLayout_.get(); }
    vk::DeletionQueue& deletionQueue() { return deletions_; }
    uint64_t frameNumber() const { return frameNumber_; }
    // The compute culling of the last GPU-driven frame (null before), and
    // the frame slot of the last frame, for statistics read after it (tests, benchmark).
    const CullPass* cullPass() const { return lastCull_.get(); }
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
        // Its statistics until read back (after the fence): what the host knew
        // at submit, and what to read from the GPU then.
        FrameStats pending;
        bool pendingValid = false;
        std::vector<std::function<void(FrameStats&)>> onComplete;
        std::chrono::steady_clock::time_point started;  // when its recording began
    };
    Frame& beginFrame();  // waits for the slot's previous use, collects deletions
    // Records and submits one frame; its statistics wait in the frame's `pending`.
    Frame& recordFrame(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam, const Style& style,
                       const ImageWindow& window);
    void submit(Frame& f);
    FrameStats collect(Frame& f);  // after its fence: GPU times, pipeline counts, the passes' read-backs
    void keepNewest(FrameStats s);
    void waitFence(VkFence fence) const;

    vk::Context& ctx_;
    TargetFormats formats_;
    vk::DescriptorSetLayout frameLayout_;
    vk::DescriptorPool pool_;
    vk::CommandPool cmdPool_;
    std::array<Frame, kFramesInFlight> frames_;
    FrameSettings settings_;
    PassList passes_;
    std::shared_ptr<CullPass> lastCull_;

    vk::DeletionQueue deletions_;
    uint64_t frameNumber_ = 0;
    uint64_t completedFrame_ = 0;
    std::optional<FrameStats> latest_;  // completed, not yet returned (pipelined frames)
};

}  // namespace vedute::render
