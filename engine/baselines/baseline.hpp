// The benchmark baselines behind one interface: each is another way to do
// one step of the frame (vedute-bench --compare runs them side by side with
// the engine's way on the same scene and cameras). Installing one changes
// the renderer's settings or swaps one of its passes by name; the engine's
// own passes know nothing of them.
#pragma once

#include <string>
#include <vector>

namespace vedute::render { class Renderer; }

namespace vedute::baselines {

struct Baseline {
    const char* name;     // as --compare spells it
    const char* summary;  // one line for --help and reports
    bool expandedEdges;   // the scene needs SceneBuffers' pre-expanded edge buffer
    void (*install)(render::Renderer&);
};

// direct, cpu-cull, no-occlusion, no-hierarchy, expanded, geometry, screen-edges,
// compute-strokes, quad-strokes, unmerged.
const std::vector<Baseline>& all();
// The baseline of that name; throws a one-line error naming the known ones.
const Baseline& find(const std::string& name);
// find(name).install(renderer).
void install(const std::string& name, render::Renderer& renderer);

}  // namespace vedute::baselines
