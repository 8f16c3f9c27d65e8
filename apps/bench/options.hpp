// vedute-bench's command line: the shared option groups (city source, image,
// style, culling and edge switches, device) plus the sweep's own (--sizes,
// the workload, frame counts, --compare, --calibrate, outputs), read and
// checked before any expensive work.
#pragma once

#include "workload.hpp"

#include "common/app_options.hpp"
#include "common/cli.hpp"
#include "common/render_switches.hpp"
#include "common/stream_options.hpp"

#include "render/camera_path.hpp"
#include "render/style.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::bench {

struct Options {
    cli::CityOptions city;        // the model (one run) or the seed of the sweep
    std::vector<uint64_t> sizes;  // buildings per run; empty with a model
    Workload workload = Workload::Orbit;
    std::string pathFile;                   // --camera-path
    std::optional<render::CameraPath> path;
    cli::ImageOptions image{1280, 720, 1};
    int warmup = 2, frames = 10;
    bool pipelineWarmUp = true;  // render/pipeline_warmup.hpp before each renderer's frames (off: --no-pipeline-warmup)
    bool calibrate = false;
    bool clusterCones = false;  // --cluster-cones: the cone survey (render/cluster_cones.hpp) instead of the sweep
    uint32_t calibrateBoxes = 10000;
    cli::RenderSwitches switches;        // the engine's run
    std::vector<std::string> baselines;  // --compare, in the order given
    cli::DeviceOptions device;
    render::Style style;
    std::string imageDir, jsonPath, csvPath, plotPath;
    bool tty = false;  // stderr is a terminal: a progress line rewritten in place
    cli::StreamOptions stream;  // --stream: the tileset streamed along the workload (stream_bench.hpp) instead of the sweep
    uint64_t soakFrames = 0;  // --soak N: one scene, N frames, memory checked (soak.hpp); 0: the sweep
    std::vector<render::Style> soakStyles;  // --soak-styles, loaded; empty: --style, then every other preset
};

cli::Parser makeParser();
// Throws vedute::Error (one line) for anything wrong; output paths are
// checked writable, the camera path and style loaded.
Options readOptions(const cli::Parser& p);

// --compare: each baseline is the engine's switches with one changed.
cli::RenderSwitches baselineSwitches(cli::RenderSwitches s, const std::string& name);
// The switches of every run of a scene: the engine's, then each baseline's.
std::vector<cli::RenderSwitches> everyRunsSwitches(const Options& o);

}  // namespace vedute::bench
