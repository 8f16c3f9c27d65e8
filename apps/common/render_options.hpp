// Command-line options that vedute-capture and vedute-bench share: how to
// load a model, and the rendering baselines, declared and read one way.
#pragma once

#include "common/cli.hpp"

#include "io/model.hpp"
#include "render/renderer.hpp"

namespace vedute::cli {

// --lod N, --up y|z.
void addModelLoadOptions(Parser& p);
io::LoadOptions modelLoadOptions(const Parser& p);

// How a run draws: the engine's way, or a benchmark baseline (see
// engine/baselines/) for culling or edges.
enum class CullMode { GpuDriven, Direct, CpuPerObject };
enum class EdgeSource { Pulled, Expanded, Geometry };
enum class EdgeMethod { Strokes, ScreenSpace };
struct RenderSwitches {
    CullMode cull = CullMode::GpuDriven;
    EdgeSource edgeSource = EdgeSource::Pulled;
    EdgeMethod edgeMethod = EdgeMethod::Strokes;
    bool deterministic = true, occlusion = true, hierarchical = true;
};
// Sets a new renderer up for the switches (the one place the apps do).
void configure(render::Renderer& r, const RenderSwitches& s);

// --edge-source pulled|expanded|geometry, --edge-method strokes|screen.
void addEdgeBaselineOptions(Parser& p);
EdgeSource edgeSource(const Parser& p);
EdgeMethod edgeMethod(const Parser& p);

}  // namespace vedute::cli
