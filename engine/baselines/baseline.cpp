#include "baselines/baseline.hpp"

#include "baselines/cpu_cull.hpp"
#include "baselines/edge_sources.hpp"
#include "baselines/screen_edge_pass.hpp"
#include "core/error.hpp"
#include "render/renderer.hpp"

namespace vedute::baselines {

namespace {

template <class Pass>
void swapEdges(render::Renderer& r) {
    r.replacePass("edges", std::make_unique<Pass>(r.context(), r.frameLayout(), r.formats()));
}

}  // namespace

const std::vector<Baseline>& all() {
    static const std::vector<Baseline> kAll = {
        {"direct", "no culling: every object drawn with one direct draw per pass", false,
         [](render::Renderer& r) { r.settings().culling = false; }},
        {"cpu-cull", "culling on the host, one draw call per visible object", false,
         [](render::Renderer& r) { r.replacePass("cull", std::make_unique<HostCullPass>()); }},
        {"no-occlusion", "no two-phase Hi-Z occlusion culling", false,
         [](render::Renderer& r) { r.settings().occlusion = false; }},
        {"no-hierarchy", "every object tested, not clusters first", false,
         [](render::Renderer& r) { r.settings().hierarchical = false; }},
        {"expanded", "stroke quads from a pre-expanded vertex buffer", true, swapEdges<ExpandedEdgePass>},
        {"geometry", "stroke quads expanded by a geometry shader", false, swapEdges<GeometryEdgePass>},
        {"screen-edges", "edges detected in screen space from the depth buffer", false,
         [](render::Renderer& r) {
             r.replacePass("edges", std::make_unique<ScreenEdgePass>(r.context(), r.formats()));
         }},
        {"compute-strokes", "strokes binned into screen tiles and rasterized in compute (needs --msaa 1)", false,
         [](render::Renderer& r) { r.settings().strokes = render::StrokePath::Compute; }},
        {"quad-strokes", "strokes drawn as quads by the rasterizer", false,
         [](render::Renderer& r) { r.settings().strokes = render::StrokePath::Quads; }},
        {"general-faces", "the face pass's general shader (every feature's code, chosen by uniforms)", false,
         [](render::Renderer& r) { r.settings().generalFaceShader = true; }},
        {"unmerged", "one face draw per drawn object or part (no merged runs of contiguous draws)", false,
         [](render::Renderer& r) { r.settings().mergeDraws = false; }},
    };
    return kAll;
}

const Baseline& find(const std::string& name) {
    std::string known;
    for (const Baseline& b : all()) {
        if (name == b.name) return b;
        known += (known.empty() ? "" : ", ") + std::string(b.name);
    }
    throw Error("unknown baseline '" + name + "' (known: " + known + ")");
}

void install(const std::string& name, render::Renderer& renderer) { find(name).install(renderer); }

}  // namespace vedute::baselines
