#include "common/render_options.hpp"

#include "core/error.hpp"

namespace vedute::cli {

void addModelLoadOptions(Parser& p) {
    p.option("lod", "N", "", "CityJSON level of detail to use (default: the highest present)");
    p.option("up", "y|z", "", "the model's up axis (default: glTF Y, CityJSON/OSM Z)");
}

models::LoadOptions modelLoadOptions(const Parser& p) {
    models::LoadOptions o;
    if (p.given("lod")) o.lod = int(p.integer("lod", 0, 4));
    if (p.given("up")) {
        const std::string up = p.str("up");
        if (up != "y" && up != "z") throw Error("--up: must be y or z (got " + up + ")");
        o.zUp = up == "z";
    }
    return o;
}

void addEdgeBaselineOptions(Parser& p) {
    p.option("edge-source", "pulled|expanded|geometry", "pulled",
             "baseline: stroke quads pulled from the edge buffer, from a pre-expanded vertex\n"
             "                            buffer, or expanded by a geometry shader");
    p.option("edge-method", "strokes|screen", "strokes",
             "edges as object-space strokes, or a screen-space edge-detection post-process (a baseline)");
}

render::EdgeSource edgeSource(const Parser& p) {
    const std::string s = p.str("edge-source");
    if (s == "pulled") return render::EdgeSource::Pulled;
    if (s == "expanded") return render::EdgeSource::Expanded;
    if (s == "geometry") return render::EdgeSource::Geometry;
    throw Error("--edge-source: must be pulled, expanded or geometry (got " + s + ")");
}

render::EdgeMethod edgeMethod(const Parser& p) {
    const std::string s = p.str("edge-method");
    if (s == "strokes") return render::EdgeMethod::Strokes;
    if (s == "screen") return render::EdgeMethod::ScreenSpace;
    throw Error("--edge-method: must be strokes or screen (got " + s + ")");
}

}  // namespace vedute::cli
