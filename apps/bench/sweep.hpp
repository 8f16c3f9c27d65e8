// vedute-bench's runs: one scene (a city size, or the model) generated or
// loaded and uploaded once, then drawn with the engine's switches and with
// each --compare baseline's, along the workload's cameras; the records the
// report is made of.
#pragma once

#include "calibrate.hpp"
#include "options.hpp"
#include "report.hpp"

#include "render/camera.hpp"
#include "render/scene_buffers.hpp"

#include <vulkan/vulkan.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vedute::vk { class Context; }

namespace vedute::bench {

class Sweep {
public:
    // Starts the clock of the progress line's ETA.
    Sweep(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples, std::optional<Calibration> calibration);

    size_t runCount() const;  // the sizes, or 1 for the model
    // Run r: the scene, the engine's frames and each baseline's; prints its
    // summary lines on stderr unless quiet.
    RunRecord run(size_t r);

private:
    // What one run draws: the scene on the GPU and what the frames need of it.
    struct Scene {
        std::unique_ptr<render::SceneBuffers> buffers;
        render::Framing framing;
        uint64_t directObjects = 0;  // objects drawn without culling (generalized prisms are not)
    };
    Scene upload(size_t r, RunRecord& run);
    // The timed frames of one configuration; engineRun (the engine's own
    // run, not a baseline) gets the GPU memory. image: where to write the
    // last timed frame ("" for none).
    void runFrames(const Scene& scene, const cli::RenderSwitches& switches, std::vector<FrameRecord>& frames,
                   const std::string& label, const std::string& image, RunRecord* engineRun);
    FrameRecord frameRecord(const render::FrameStats& s, const Scene& scene) const;
    void showProgress(const std::string& label, int k, bool timed);
    std::string imagePath(const RunRecord& run, const std::string& mode) const;

    vk::Context& ctx_;
    const Options& o_;
    VkSampleCountFlagBits samples_;
    std::optional<Calibration> calibration_;
    double start_;
    size_t framesDone_ = 0, framesTotal_ = 0;
};

}  // namespace vedute::bench
