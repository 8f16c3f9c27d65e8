// A frame is an ordered list of passes over one FrameContext (see
// pass_list.hpp). Each pass says what it reads and writes of the frame's
// shared resources, so the barriers between passes come from one place, and
// records itself; the list wraps every pass in the same timestamps and
// pipeline-statistics queries. A new pass is a file with a FramePass and
// one line where Renderer lists the frame's passes.
#pragma once

#include "render/draw_list.hpp"
#include "render/image_window.hpp"
#include "render/frame_stats.hpp"
#include "render/tile_selection.hpp"
#include "vk/deletion_queue.hpp"

#include "shared_types.h"

#include <functional>
#include <memory>
#include <vector>

namespace vedute::vk { class Context; }

namespace vedute::render {

struct Camera;
struct Style;
class SceneBuffers;
class OffscreenTarget;
class DepthPyramid;
class CullPass;

// Frames recorded while earlier ones may still run: per-frame state comes in this many slots.
inline constexpr uint32_t kFramesInFlight = 2;

// How strokes are drawn: quads through the rasterizer (the edge pass), or
// binned into screen tiles and rasterized in compute (ComputeStrokePass;
// needs a single-sample target, else the frame falls back to quads).
enum class StrokePath : uint8_t { Quads, Compute };

// How the engine draws; benchmark baselines change these or replace passes.
struct FrameSettings {
    bool culling = true;        // GPU-driven frames (compute culling, indirect draws); off: everything, directly
    bool deterministic = true;  // ordered compaction: bit-identical frames; off: atomics, draw order varies
    bool occlusion = true;      // two-phase Hi-Z occlusion culling (also the style flag edges.lod.occlusion_culling)
    bool hierarchical = true;   // clusters (a patch's buildings) tested before their objects
    StrokePath strokes = StrokePath::Quads;
    // The face pass's one general shader, every optional feature's code in
    // it and chosen by the uniforms (off: a variant per style holding only
    // what the style uses; the same images, faster on lavapipe).
    bool generalFaceShader = false;
    bool mergeDraws = true;     // consecutive contiguous face draws merged into one (off: one draw per record)
    // With occlusion: a frame whose camera, scene and culling equal the last
    // one's reuses its visibility (one phase, no pyramid); off: two phases always.
    bool stillReuse = true;
    // Tilesets loaded by level (CityMesh::tiles): a tile refines while its
    // screen-space error exceeds this many pixels (3D Tiles'
    // maximumScreenSpaceError; render/tile_selection.hpp).
    float maxScreenSpaceError = kDefaultMaxScreenSpaceError;
};

// What passes share within one frame.
enum class FrameResource : uint8_t {
    Draws,  // the cull output: indirect commands, counts, per-object LOD words
    Color,  // the target's colour attachment
    Depth,  // the target's depth attachment
    Pyramid,  // the depth pyramid of the early faces (occlusion)
    Count
};
struct ResourceUse {
    FrameResource resource;
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;  // a write when it holds any write bit
};

struct FrameContext {
    vk::Context& ctx;
    VkCommandBuffer cmd;
    uint32_t slot;    // frame in flight (its previous use has completed)
    uint64_t number;  // this frame's number
    const SceneBuffers& scene;
    const Camera& cam;
    const Style& style;
    OffscreenTarget& target;
    VkDescriptorSet frameSet;  // FrameUniforms and the shadow map (FRAME_BINDING_*)
    vk::DeletionQueue& deletions;
    const FrameSettings& settings;
    FrameStats& stats;  // what the host knows at submit
    // The target as a window of the image (a poster's tile; whole by
    // default): what is chosen by the image size (pixel scale, aspect,
    // shadow cascades) takes the window's image, not the target.
    ImageWindow window{};

    // This frame's uniforms, written to the GPU after every pass's prepare(),
    // which may amend them (the shadow map's light view).
    gpu::FrameUniforms* uniforms = nullptr;

    // Decided before recording (Renderer, then each pass's prepare()).
    bool strokes = false;    // the edge pass draws strokes this frame
    bool gpuDriven = false;  // the cull pass writes indirect commands
    bool occlusion = false;  // wanted (Renderer), then: two phases this frame (the cull pass)
    const DepthPyramid* pyramid = nullptr;  // built by the "hiz" pass when occlusion is on
    std::shared_ptr<CullPass> gpuCull;      // the scene's compute culling (GPU-driven frames)
    bool computeStrokes = false;  // the strokes are drawn by the compute stroke path, not as quads

    // Written while recording, read by later passes.
    gpu::CullUniforms cull{};
    DrawList faces;      // the single (or early) phase
    DrawList lateFaces;  // the late phase (occlusion)
    DrawList edges;
    // Run after the frame's fence, before its statistics are returned; a
    // closure holds what it reads (owned, not kept alive by ordering).
    std::vector<std::function<void(FrameStats&)>> onComplete;

    // Resources replaced in prepare(), before this frame records: the frames
    // before it may still use them.
    template <class Owner>
    void retireUnused(Owner object) {
        deletions.retire(number - 1, std::move(object));
    }

    // For passes that render into the target (rendersToTarget()): the first
    // one clears, the last one resolves multisampling (set by the pass list).
    void beginRendering();
    void endRendering();
    bool cleared = false;
    bool lastRendering = false;
};

class FramePass {
public:
    virtual ~FramePass() = default;
    virtual const char* name() const = 0;
    // Before any pass records, in list order: per-scene or per-target state,
    // and the frame decisions later passes read.
    virtual void prepare(FrameContext&) {}
    virtual bool active(const FrameContext&) const { return true; }
    // Renders into the target (between FrameContext::beginRendering and
    // endRendering); the pass list adds the colour and depth attachment uses.
    virtual bool rendersToTarget() const { return false; }
    virtual bool drawsStrokes() const { return false; }  // the frame's edges as stroke quads
    virtual bool timed(const FrameContext&) const { return true; }  // records GPU work: a timestamp pair
    virtual bool pipelineStatistics() const { return true; }  // and in a pipeline-statistics query
    virtual std::vector<ResourceUse> uses(const FrameContext&) const = 0;
    virtual void record(FrameContext&) = 0;
};

}  // namespace vedute::render
