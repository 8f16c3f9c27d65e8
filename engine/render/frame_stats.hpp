// What a frame reports: per-pass GPU times and pipeline counts, host times,
// and what culling kept.
#pragma once

#include "vk/gpu_timer.hpp"
#include "vk/pipeline_stats.hpp"

#include <cstdint>
#include <vector>

namespace vedute::render {

struct CullCounts {
    uint32_t faceDraws = 0;  // objects whose faces were drawn (both phases with occlusion)
    uint32_t edgeDraws = 0, fullTier = 0, middleTier = 0, edgesDrawn = 0, frustumCulled = 0;
    uint32_t prismsDrawn = 0;      // generalized patches
    uint32_t generalizedAway = 0;  // objects left out by generalization
    uint32_t lateFaceDraws = 0;    // of faceDraws, drawn in the late (occlusion) phase
    uint32_t occluded = 0;         // hidden by the depth pyramid (all objects of hidden clusters, see shared_types.h)
    uint32_t clustersVisible = 0;  // hierarchical culling: clusters whose objects were tested
    uint32_t edgesFull = 0;        // of edgesDrawn, those drawn with full strokes (the rest: middle only)
    uint32_t clustersOccluded = 0; // clusters dropped whole by the occlusion test (their objects: in occluded)
    // Face draw calls the tone pass made from the cull pass's lists (both
    // phases): runs of faceDraws merged (CullPass::setMerge), else faceDraws.
    uint32_t mergedFaceDraws = 0;
    uint32_t mergedLateFaceDraws = 0;  // of mergedFaceDraws, the late phase's
    uint32_t mergedEdgeDraws = 0;      // edge draw calls from the cull pass: runs of edgeDraws merged, else edgeDraws
    uint32_t tilesSelected = 0;        // a tileset's tiles selected by screen-space error (GpuTile)
    uint32_t tiles = 0;                // of the scene's tiles (0: not a tileset loaded by level)
};

// The compute stroke path's binning (ComputeStrokePass), read after the frame.
struct StrokeBinCounts {
    uint32_t submitted = 0;    // strokes in the frame's edge draw commands
    uint32_t drawn = 0;        // of those, binned (the rest: culled by the quad's own tests)
    uint32_t tileEntries = 0;  // (stroke, tile) pairs
    uint32_t tileMax = 0;      // the most strokes in one tile
    uint32_t strokeCapacity = 0, listCapacity = 0;  // of the buffers this frame
    // Strokes or entries past the buffers' capacity were dropped this frame;
    // the buffers grow for the next one.
    bool overflow = false;
    std::vector<vk::PassTime> steps;  // GPU time of each step (commands, count, tiles, scatter, sort, raster)
};

struct FrameStats {
    uint64_t frame = 0;                 // the frame's number (1, 2, ...)
    double gpuMs = 0.0;                 // sum of the passes' GPU times (read-back included)
    std::vector<vk::PassTime> passes;   // per pass, from timestamps
    double cpuRecordMs = 0.0;           // recording + submit on the host
    double wallMs = 0.0;                // start of recording to completion (pipelined: to when seen complete), host clock
    uint64_t trianglesSubmitted = 0;
    uint64_t edgesSubmitted = 0;
    bool gpuDriven = false;  // drawn from the cull pass's indirect commands
    bool occlusion = false;  // two-phase occlusion culling ran (not in a frame without history)
    CullCounts cull;         // what the cull pass kept (when gpuDriven or cpuCulled)
    bool cpuCulled = false;  // host culling baseline: cull counted on the host, faceDraws/edgeDraws = draw calls
    // Pipeline-statistics counts per pass (cull, tone, edges); empty when the
    // device has no pipeline-statistics queries.
    std::vector<vk::PassPipelineCounts> pipeline;
    bool computeStrokes = false;  // the strokes were drawn by the compute stroke path
    StrokeBinCounts strokeBins;   // its binning, when computeStrokes
    // Camera, scene and culling unchanged since a frame whose visibility the
    // late phase refined: one phase drew last frame's visible objects, no
    // pyramid, no late phase (CULL_PHASE_STILL).
    bool stillFrame = false;
};

}  // namespace vedute::render
