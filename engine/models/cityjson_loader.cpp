// CityJSON 1.0 / 1.1 / 2.0 and CityJSONSeq (.jsonl) import.
//
// Behaviour (see also the README's model section):
// - The file is read as a sequence of JSON values: one value is a CityJSON
//   document; a CityJSON header followed by CityJSONFeature values (one per
//   line, or pretty-printed over several) is a CityJSONSeq. Each feature has
//   its own vertices; the header's transform applies to all of them.
// - Every CityObject with drawable geometry becomes one object (BuildingRange,
//   objectNames entry = its id). BuildingParts are objects of their own.
//   Its attributes (LoadedModel::attributes): type, parents, children and
//   every member of "attributes" (see cityjson_attributes.hpp).
// - LoD: by default the highest LoD of each object; with opts.lod = N the
//   highest LoD whose integer part is N ("2.2" over "2.1" for N = 2), else the
//   nearest lower LoD, else the lowest one above. All geometries of the chosen
//   LoD are drawn. Missing LoDs (GeometryInstance) take their template's.
//   An object whose chosen geometry is an LoD0 footprint is skipped when its
//   children carry LoD >= 1 geometry (3D BAG: Building footprint over the
//   BuildingPart solids), unless LoD 0 was asked for.
// - Geometry: MultiSurface, CompositeSurface, Solid (outer and inner shells),
//   MultiSolid, CompositeSolid and GeometryInstance (template vertices
//   through transformationMatrix, moved to the reference point; a mirroring
//   matrix reverses the rings so faces keep facing out). Points and lines are
//   skipped with a warning, unknown types too.
// - Surfaces: RoofSurface -> roof, WallSurface/Window/Door -> wall,
//   GroundSurface -> ground; anything else or no semantics: guessSurface() of
//   the polygon normal. Up-facing faces of non-building objects take the class
//   of the land they are (roads and railways: street, vegetation: park, land
//   use and terrain: block, water: square).
// - Each polygon (with holes) is triangulated in its plane and keeps the
//   winding of its outer ring; its vertices carry its Newell normal.
// - Coordinates are transformed in double; LoadedModel::origin is the centre
//   of the bounding box in x/y and its lowest z; positions are relative to it.
// - Feature edges per object from appendFeatureEdges; creases between classed
//   faces of buildings (or semantically classed faces of other objects) are
//   refined: wall/ground -> ground outline, wall/wall (steep) -> vertical
//   corner, wall/flat roof -> roof outline, wall/sloped roof -> eave
//   (horizontal) or rake, roof/roof -> ridge (horizontal) or hip.
// - No colour hints (MeshVertex::hint stays 0): CityJSON "appearance"
//   materials and textures are not read (out of scope for now).
// - Errors (vedute::Error, one line): malformed JSON, not CityJSON, an
//   unsupported version, a vertex index out of range, a non-finite or
//   malformed vertex, malformed boundaries, nothing to draw, JSON nested
//   deeper than json_checks::kMaxJsonDepth (checked before parsing).
//
// The reader's concerns have files of their own: cityjson_reader (document,
// header, CityObjects), cityjson_lod (which LoD is drawn), cityjson_geometry
// (geometries into triangles), cityjson_semantics (surface classes),
// cityjson_edges (crease refinement) and cityjson_mesh (the output mesh).
#include "models/model.hpp"

#include "core/error.hpp"
#include "core/json_checks.hpp"
#include "models/cityjson_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace vedute::models {

namespace {

using cityjson::Json;

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open file");
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw Error(path + ": cannot read file");
    return s.str();
}

// 1-based line and column of a byte offset.
std::string lineColumn(const std::string& text, size_t offset) {
    offset = std::min(offset, text.size());
    size_t line = 1, col = 1;
    for (size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// nlohmann's message without its "[json.exception...] parse error at ...: " prefix.
std::string jsonReason(const std::string& what) {
    std::string s = what;
    if (auto p = s.find("] "); p != std::string::npos) s = s.substr(p + 2);
    if (s.rfind("parse error", 0) == 0)
        if (auto p = s.find(": "); p != std::string::npos) s = s.substr(p + 2);
    return s;
}

}  // namespace

LoadedModel loadCityJson(const std::string& path, const LoadOptions& opts) {
    const std::string text = readFile(path);
    // nlohmann's parser recurses once per level: refuse deep nesting before
    // it runs. One scan of the whole file covers every CityJSONSeq line too,
    // as each value starts again from depth 0; the message names the line.
    json_checks::checkJsonDepth(text, path);
    reportProgress(opts, 0.1f);
    std::istringstream in(text);
    cityjson::Reader reader(path, opts, text.size());
    size_t values = 0;
    size_t scanned = 0, line = 1;  // newlines counted up to `scanned`
    while (true) {
        in >> std::ws;
        if (in.peek() == std::char_traits<char>::eof()) break;
        const auto start = static_cast<size_t>(in.tellg());
        line += static_cast<size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(scanned),
                                               text.begin() + static_cast<std::ptrdiff_t>(start), '\n'));
        scanned = start;
        Json doc;
        try {
            in >> doc;
        } catch (const nlohmann::json::parse_error& e) {
            throw Error(path + ": malformed JSON: " + jsonReason(e.what()) + " (" +
                        lineColumn(text, start + (e.byte > 0 ? e.byte - 1 : 0)) + ")");
        } catch (const nlohmann::json::exception& e) {
            throw Error(path + ": malformed JSON: " + jsonReason(e.what()) + " (value at line " +
                        std::to_string(line) + ")");
        }
        if (values == 0) {
            reader.header(doc, {});
            // A CityJSONSeq header has empty CityObjects; a document has them all.
            reader.objects(doc, {});
        } else {
            reader.feature(doc, "line " + std::to_string(line));
        }
        ++values;
        reportProgress(opts, 0.1f + 0.8f * float(in.tellg() < 0 ? text.size() : size_t(in.tellg())) / float(text.size()));
    }
    if (values == 0) throw Error(path + ": empty file");
    return reader.finish();
}

}  // namespace vedute::models
