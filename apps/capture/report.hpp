// What vedute-capture reports of its frames: the --stats JSON (fields as in
// README) and the summary lines on stdout.
#pragma once

#include "common/scene_source.hpp"

#include "render/renderer.hpp"
#include "vk/context.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace vedute::capture {

// A poster (tiled image): its grid, what this run rendered, and what it cost.
struct PosterRecord {
    uint32_t tile = 0, columns = 0, rows = 0;
    uint64_t tiles = 0, rendered = 0, skipped = 0;  // skipped: another shard's, or already complete
    std::string shard;        // "i/n" when sharded, else ""
    std::string tilesDir;     // a sharded poster's tile folder
    double renderS = 0;       // rendering and writing the tiles
    double peakHostMiB = 0;   // the process's high-water mark (VmHWM)
    double peakGpuMiB = 0;    // device memory allocated at most
    double bandMiB = 0;       // a scanline file's band of tiles (0 for tiled TIFF or EXR)
    // The host memory the tiles need, the bound that does not grow with the
    // poster's height: one tile's read-back (8 bytes a pixel), its floats
    // (16) and file samples (at most 16), plus the band.
    double tileBuffersMiB = 0;
};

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
    std::optional<PosterRecord> poster;      // a tiled image
};

// The frame with the median wall time.
render::FrameStats medianFrame(const std::vector<render::FrameStats>& frames);

nlohmann::json statsJson(const CaptureRecord& r, const cli::LoadedScene& scene, const vk::Context& ctx);
void writeStats(const std::string& path, const nlohmann::json& stats);
void printSummary(const CaptureRecord& r, const cli::LoadedScene& scene, const vk::Context& ctx);

}  // namespace vedute::capture
