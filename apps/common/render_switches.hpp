// The culling and edge switches (--no-cull, --fast-cull, --cpu-cull,
// --no-occlusion, --no-hierarchy, --edge-source, --edge-method): the engine's
// way by default, a benchmark baseline each otherwise. configure() is the
// only place the apps set the renderer's modes, and makeSceneBuffers() the
// only place they build scene buffers, so a change of the renderer's
// configuration API touches this file pair alone.
#pragma once

#include "common/cli.hpp"

#include "city/mesh.hpp"
#include "render/edge_pass.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <memory>
#include <vector>

namespace vedute::cli {

struct RenderSwitches {
    render::CullMode cull = render::CullMode::GpuDriven;
    bool deterministic = true;  // ordered command compaction (off: --fast-cull)
    bool occlusion = true;      // two-phase Hi-Z occlusion culling
    bool hierarchical = true;   // clusters (a patch's buildings) tested first
    render::EdgeSource edgeSource = render::EdgeSource::Pulled;
    render::EdgeMethod edgeMethod = render::EdgeMethod::Strokes;
};
void addRenderSwitches(Parser& p);
// Throws vedute::Error for an unknown edge source or method, or --no-cull
// with --cpu-cull.
RenderSwitches readRenderSwitches(const Parser& p);

// Names as the reports write them: "gpu", "direct", "cpu"; the edge source
// and method as spelled on the command line.
const char* cullModeName(render::CullMode m);
const char* edgeSourceName(render::EdgeSource s);
const char* edgeMethodName(render::EdgeMethod m);

// Sets every mode of the renderer from the switches.
void configure(render::Renderer& r, const RenderSwitches& s);

// The scene on the GPU, with what each of the configurations it will be
// drawn with needs (the pre-expanded edge buffer for EdgeSource::Expanded).
std::unique_ptr<render::SceneBuffers> makeSceneBuffers(vk::Context& ctx, const city::CityMesh& mesh,
                                                       const std::vector<RenderSwitches>& drawnWith);

}  // namespace vedute::cli
