// What vedute-capture reports of its frames: the --stats JSON (fields as in
// README) and the summary lines on stdout.
#pragma once

#include "common/scene_source.hpp"

#include "render/renderer.hpp"
#include "vk/context.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace vedute::capture {

// The capture as run: what was asked for and what it measured.
struct CaptureRecord {
    std::string out, exportPath, modelPath;
    uint32_t width = 0, height = 0;
    int samples = 1;
    uint64_t seed = 0;
    std::string edgeSource, style, camera, cameraShown;  // cameraShown: "explicit" with --eye
    double uploadS = 0;
    std::vector<render::FrameStats> frames;  // timed frames, in order
    render::FrameStats median;               // by wall time
};

// The frame with the median wall time.
render::FrameStats medianFrame(const std::vector<render::FrameStats>& frames);

nlohmann::json statsJson(const CaptureRecord& r, const cli::LoadedScene& scene, const vk::Context& ctx);
void writeStats(const std::string& path, const nlohmann::json& stats);
void printSummary(const CaptureRecord& r, const cli::LoadedScene& scene, const vk::Context& ctx);

}  // namespace vedute::capture
