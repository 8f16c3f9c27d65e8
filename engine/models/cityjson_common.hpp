// What the CityJSON reader's files (cityjson_*.cpp) share: the error
// context, one object's triangles before recentring, where vertices come
// from, and the counts behind warnings. Internal to engine/models.
#pragma once

#include "city/mesh.hpp"

#include <nlohmann/json.hpp>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace vedute::models::cityjson {

using Json = nlohmann::ordered_json;

// Errors name the file: "<file>: <what> (<where>)", one line.
struct Ctx {
    std::string path;
    [[noreturn]] void fail(const std::string& what, const std::string& where = {}) const;
};

// A JSON value for a message: primitives as written (cut short), else the type.
std::string brief(const Json& j);

// One object's triangles before recentring (double positions).
struct ObjectMesh {
    std::string name;
    bool refineEdges = false;  // classify creases by surface classes
    std::vector<glm::dvec3> pos;
    std::vector<glm::vec3> normal;
    std::vector<city::SurfaceClass> cls;
    std::vector<uint32_t> indices;
};

// Appends one polygon's triangles (index triples into pts; `reversed`:
// each turned round) with one normal and class, each point added once.
// `remap` is scratch.
void appendPolygon(ObjectMesh& om, std::span<const glm::dvec3> pts, std::span<const uint32_t> triangles,
                   glm::vec3 normal, city::SurfaceClass cls, bool reversed, std::vector<int64_t>& remap);

// Vertices of one document, or template vertices through an instance's matrix.
struct VertexSource {
    const std::vector<glm::dvec3>* verts = nullptr;
    bool instanced = false;
    glm::dmat3 m{1.0};
    glm::dvec3 offset{0.0};
    const char* what = "vertex";  // for messages
};

// What was read, skipped and drawn, for the output budget and the warnings.
struct Counts {
    size_t maxTriangles = 0;  // output budget
    size_t triangles = 0;
    size_t objectCount = 0, withGeometry = 0, emptyObjects = 0;
    size_t degenerate = 0, partial = 0;
    std::map<std::string, size_t> skippedTypes;  // geometry type -> count
    std::set<double> lods;       // every LoD of a surface geometry in the file
    size_t otherLodObjects = 0;  // objects drawn at another LoD than --lod asked for
    size_t badAttributes = 0;    // malformed "attributes", "parents" or "children" skipped
    // "N geometries not drawn (no surfaces): <types>".
    std::string skippedSummary() const;
};

}  // namespace vedute::models::cityjson
