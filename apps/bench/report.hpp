// vedute-bench's records and reports: what one timed frame and one city
// size (a "run") measured, summary statistics (median, p95, p99, min, max),
// power-law fits of how costs grow with the size, and the JSON and CSV
// writers. Every JSON field is documented in report.cpp and README.md.
#pragma once

#include "render/renderer.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::bench {

using nlohmann::json;

struct FrameRecord {
    render::FrameStats stats;
    uint64_t trianglesSubmitted = 0, edgesSubmitted = 0;  // handed to the frame (before culling)
    uint64_t objectsDrawn = 0, edgesDrawn = 0;
    uint64_t faceDraws = 0;  // the objects' face draw calls (merged runs, one per object, or 1 when direct)
    uint64_t edgeDraws = 0;  // likewise for the edges
    std::optional<uint64_t> edgesFull, edgesMiddle;  // drawn edges by LOD tier (unknown when culled on the host)
    std::optional<uint64_t> trianglesDrawn;   // tone pass primitives (pipeline statistics)
    uint64_t quadsDrawn = 0;                   // stroke quads rasterized (hidden pass counted again)
    uint64_t shadedPixels = 0;                 // fragment invocations, or width x height without statistics
    std::optional<double> floorMs;             // with --calibrate
    std::optional<double> deviceFloorMs;       // with --calibrate: at the device probes' rates
};

// A baseline's frames of the same scene and cameras (--compare).
struct BaselineRecord {
    std::string name;
    std::vector<FrameRecord> frames;
};

struct RunRecord {
    uint64_t size = 0;      // buildings, or the model's objects
    std::string source;     // "generated" or "model"
    std::string model;      // the model's file name ("" when generated)
    double generateS = 0, meshS = 0, uploadS = 0;
    double pipelineWarmUpS = 0;  // render/pipeline_warmup.hpp, before the engine's frames (0: off)
    uint64_t sceneBytes = 0, triangles = 0, edges = 0;
    uint64_t objects = 0;   // what a frame can draw: buildings and groups of trees (prisms not), or the model's objects
    uint64_t parts = 0;     // clusters of the objects cut into them (render/object_clusters.hpp)
    uint64_t gpuMemoryBytes = 0, gpuMemoryPeakBytes = 0;
    double peakHostMiB = 0;
    std::vector<FrameRecord> frames;
    std::vector<BaselineRecord> baselines;
};

struct Summary {
    double median = 0, p95 = 0, p99 = 0, min = 0, max = 0;
};
// Nearest-rank percentiles of v (all zero when v is empty).
Summary summarize(std::vector<double> v);
json toJson(const Summary& s);

// y = coefficient * n^exponent, least squares on log y against log n over
// the points with n > 0 and y > 0; nullopt with fewer than two distinct n.
struct PowerFit {
    double exponent = 0, coefficient = 0;
    size_t points = 0;
};
std::optional<PowerFit> fitPowerLaw(const std::vector<double>& n, const std::vector<double>& y);

// The parts of the report (see report.cpp for the schema).
json frameJson(const FrameRecord& f);
json runJson(const RunRecord& r);
// null with fewer than two sizes.
json scalingJson(const std::vector<RunRecord>& runs);

// One row per timed frame; a column per pass named in any frame.
void writeCsv(const std::string& path, const std::vector<RunRecord>& runs);
// Writes text to path (temporary file, renamed); vedute::Error kExitOutput.
void writeText(const std::string& path, const std::string& text);

}  // namespace vedute::bench
