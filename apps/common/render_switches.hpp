// The culling and edge switches (--no-cull, --fast-cull, --cpu-cull,
// --no-occlusion, --no-hierarchy, --no-clusters, --no-merge, --edge-source, --edge-method, --strokes): the engine's
// way by default, a benchmark baseline each otherwise. configure() is the
// only place the apps set the renderer's modes, and makeSceneBuffers() the
// only place they build scene buffers, so a change of the renderer's
// configuration API touches this file pair alone.
#pragma once

#include "common/cli.hpp"

#include "city/mesh.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <memory>
#include <string>
#include <vector>

namespace vedute::cli {

// The engine's way, or a benchmark baseline (engine/baselines/) for culling,
// where the stroke quads come from, or how edges are found.
enum class CullMode { GpuDriven, Direct, CpuPerObject };
enum class EdgeSource { Pulled, Expanded, Geometry };
enum class EdgeMethod { Strokes, ScreenSpace };

struct RenderSwitches {
    CullMode cull = CullMode::GpuDriven;
    bool deterministic = true;  // ordered command compaction (off: --fast-cull)
    bool occlusion = true;      // two-phase Hi-Z occlusion culling
    bool hierarchical = true;   // clusters (a patch's buildings) tested first
    bool clusters = true;       // parts of large objects culled by their own bounds (off: --no-clusters)
    EdgeSource edgeSource = EdgeSource::Pulled;
    EdgeMethod edgeMethod = EdgeMethod::Strokes;
    render::StrokePath strokePath = render::StrokePath::Quads;  // --strokes quads|compute
    bool generalFaceShader = false;  // the general-faces baseline (render::FrameSettings)
    bool mergeDraws = true;     // contiguous face draws merged into one (off: --no-merge)
    float maxScreenSpaceError = render::kDefaultMaxScreenSpaceError;  // --max-sse (tilesets by level)
};
void addRenderSwitches(Parser& p);
// Throws vedute::Error for an unknown edge source or method, or --no-cull
// with --cpu-cull.
RenderSwitches readRenderSwitches(const Parser& p);

// Throws vedute::Error when the strokes are to be drawn in compute
// (--strokes compute) into a multisampled target (--msaa above 1).
void checkStrokePath(render::StrokePath p, uint32_t msaa);

// Names as the reports write them: "gpu", "direct", "cpu"; the edge source
// and method as spelled on the command line.
const char* cullModeName(CullMode m);
const char* edgeSourceName(EdgeSource s);
const char* edgeMethodName(EdgeMethod m);
const char* strokePathName(render::StrokePath p);  // "quads", "compute"

// The engine baselines (engine/baselines/baseline.hpp) the switches name,
// besides the occlusion and hierarchy settings.
std::vector<std::string> baselinesOf(const RenderSwitches& s);
// Sets a new renderer's modes from the switches: FrameSettings, and those
// baselines installed.
void configure(render::Renderer& r, const RenderSwitches& s);

// The scene on the GPU, with what each of the configurations it will be
// drawn with needs (the pre-expanded edge buffer for EdgeSource::Expanded);
// coarseForms: geometry LOD's cheaper forms, for styles that use them
// (render::usesCoarseForms).
std::unique_ptr<render::SceneBuffers> makeSceneBuffers(vk::Context& ctx, const city::CityMesh& mesh,
                                                       const std::vector<RenderSwitches>& drawnWith,
                                                       bool coarseForms = true);

}  // namespace vedute::cli
