// Command-line options that vedute-capture and vedute-bench share: how to
// load a model, and the rendering baselines, declared and read one way.
#pragma once

#include "common/cli.hpp"

#include "models/model.hpp"
#include "render/edge_pass.hpp"
#include "render/renderer.hpp"

namespace vedute::cli {

// --lod N, --up y|z.
void addModelLoadOptions(Parser& p);
models::LoadOptions modelLoadOptions(const Parser& p);

// --edge-source pulled|expanded|geometry, --edge-method strokes|screen.
void addEdgeBaselineOptions(Parser& p);
render::EdgeSource edgeSource(const Parser& p);
render::EdgeMethod edgeMethod(const Parser& p);

}  // namespace vedute::cli
