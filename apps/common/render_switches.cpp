#include "common/render_switches.hpp"

#include "common/app_options.hpp"

#include "baselines/baseline.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <string>

namespace vedute::cli {

void addRenderSwitches(Parser& p) {
    p.flag("no-cull", "draw every object directly (no GPU culling, no edge LOD); a baseline");
    p.flag("fast-cull", "compact draw commands with atomics: faster, but draw order (and so blended\n"
                        "                            strokes) may differ run to run; default: ordered, bit-identical frames");
    p.flag("cpu-cull", "baseline: cull on the host, one draw call per visible object");
    p.flag("no-occlusion", "no two-phase Hi-Z occlusion culling (also: style edges.lod.occlusion_culling)");
    p.flag("no-hierarchy", "test every object, not patches (clusters) first");
    p.flag("no-clusters", "cull an object cut into clusters (a model's large meshes) as a whole, by its\n"
                          "                            own bounds: the same image, for comparison");
    p.flag("no-merge", "one face and one stroke draw per drawn object or part, not runs of contiguous\n"
                       "                            ones merged into one draw: the same image, for comparison");
    p.option("edge-source", "pulled|expanded|geometry", "pulled",
             "baseline: stroke quads pulled from the edge buffer, from a pre-expanded vertex\n"
             "                            buffer, or expanded by a geometry shader");
    p.option("edge-method", "strokes|screen", "strokes",
             "edges as object-space strokes, or detected in screen space by a post-process (a baseline)");
    p.option("strokes", "quads|compute", "quads",
             "strokes drawn as quads by the rasterizer, or binned into screen tiles and\n"
             "                            rasterized in compute (an experiment; needs --msaa 1)");
}

namespace {
EdgeSource readEdgeSource(const Parser& p) {
    const std::string s = p.str("edge-source");
    if (s == "pulled") return EdgeSource::Pulled;
    if (s == "expanded") return EdgeSource::Expanded;
    if (s == "geometry") return EdgeSource::Geometry;
    throw Error("--edge-source: must be pulled, expanded or geometry (got " + s + ")");
}

EdgeMethod readEdgeMethod(const Parser& p) {
    const std::string s = p.str("edge-method");
    if (s == "strokes") return EdgeMethod::Strokes;
    if (s == "screen") return EdgeMethod::ScreenSpace;
    throw Error("--edge-method: must be strokes or screen (got " + s + ")");
}
render::StrokePath readStrokePath(const Parser& p) {
    const std::string s = p.str("strokes");
    if (s == "quads") return render::StrokePath::Quads;
    if (s == "compute") return render::StrokePath::Compute;
    throw Error("--strokes: must be quads or compute (got " + s + ")");
}
}  // namespace

RenderSwitches readRenderSwitches(const Parser& p) {
    RenderSwitches s;
    s.strokePath = readStrokePath(p);
    s.edgeSource = readEdgeSource(p);
    s.edgeMethod = readEdgeMethod(p);
    if (p.isSet("no-cull") && p.isSet("cpu-cull")) throw Error("--no-cull: cannot be combined with --cpu-cull");
    s.cull = p.isSet("no-cull")    ? CullMode::Direct
             : p.isSet("cpu-cull") ? CullMode::CpuPerObject
                                   : CullMode::GpuDriven;
    s.deterministic = !p.isSet("fast-cull");
    s.occlusion = !p.isSet("no-occlusion");
    s.hierarchical = !p.isSet("no-hierarchy");
    s.clusters = !p.isSet("no-clusters");
    s.mergeDraws = !p.isSet("no-merge");
    s.maxScreenSpaceError = maxScreenSpaceError(p);
    return s;
}

const char* cullModeName(CullMode m) {
    switch (m) {
        case CullMode::GpuDriven: return "gpu";
        case CullMode::Direct: return "direct";
        case CullMode::CpuPerObject: return "cpu";
    }
    return "?";
}

const char* edgeSourceName(EdgeSource s) {
    switch (s) {
        case EdgeSource::Pulled: return "pulled";
        case EdgeSource::Expanded: return "expanded";
        case EdgeSource::Geometry: return "geometry";
    }
    return "?";
}

const char* edgeMethodName(EdgeMethod m) {
    switch (m) {
        case EdgeMethod::Strokes: return "strokes";
        case EdgeMethod::ScreenSpace: return "screen";
    }
    return "?";
}

void checkStrokePath(render::StrokePath p, uint32_t msaa) {
    if (p == render::StrokePath::Compute && msaa > 1)
        throw Error("--strokes compute: needs --msaa 1 (the compute stroke path blends into the single-sample "
                    "colour; got --msaa " + std::to_string(msaa) + ")");
}

const char* strokePathName(render::StrokePath p) {
    return p == render::StrokePath::Compute ? "compute" : "quads";
}

std::vector<std::string> baselinesOf(const RenderSwitches& s) {
    std::vector<std::string> names;
    if (s.cull == CullMode::Direct) names.push_back("direct");
    if (s.cull == CullMode::CpuPerObject) names.push_back("cpu-cull");
    // Screen-space edges take the place of the strokes, wherever those come from.
    if (s.edgeMethod == EdgeMethod::ScreenSpace) names.push_back("screen-edges");
    else if (s.edgeSource == EdgeSource::Expanded) names.push_back("expanded");
    else if (s.edgeSource == EdgeSource::Geometry) names.push_back("geometry");
    return names;
}

void configure(render::Renderer& r, const RenderSwitches& s) {
    render::FrameSettings& f = r.settings();
    f.deterministic = s.deterministic;
    f.occlusion = s.occlusion;
    f.hierarchical = s.hierarchical;
    f.strokes = s.strokePath;
    f.generalFaceShader = s.generalFaceShader;
    f.mergeDraws = s.mergeDraws;
    f.maxScreenSpaceError = s.maxScreenSpaceError;
    for (const std::string& name : baselinesOf(s)) baselines::install(name, r);
}

std::unique_ptr<render::SceneBuffers> makeSceneBuffers(vk::Context& ctx, const city::CityMesh& mesh,
                                                       const std::vector<RenderSwitches>& drawnWith,
                                                       bool coarseForms) {
    bool expanded = false;
    for (const RenderSwitches& s : drawnWith)
        for (const std::string& name : baselinesOf(s)) expanded = expanded || baselines::find(name).expandedEdges;
    // The parts' bounds are scene data: one choice for every configuration.
    const bool clusters = drawnWith.empty() || drawnWith.front().clusters;
    for (const RenderSwitches& s : drawnWith)
        if (s.clusters != clusters) throw Error("--no-clusters: cannot be compared with clusters in one run");
    render::SceneOptions options;
    options.expandedEdges = expanded;
    options.partBounds = clusters ? render::PartBounds::Own : render::PartBounds::Object;
    options.coarseForms = coarseForms;
    return std::make_unique<render::SceneBuffers>(ctx, mesh, options);
}

}  // namespace vedute::cli
