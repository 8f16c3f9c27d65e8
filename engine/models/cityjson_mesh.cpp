#include "models/cityjson_mesh.hpp"

#include "city/feature_edges.hpp"
#include "models/cityjson_edges.hpp"

#include <glm/common.hpp>

#include <cmath>
#include <limits>

namespace vedute::models::cityjson {

namespace {

// The local origin; fails with the counts' story when nothing is drawable.
glm::dvec3 originOf(const Ctx& c, const std::vector<ObjectMesh>& meshes, const Counts& counts) {
    size_t triangles = 0;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const ObjectMesh& om : meshes) {
        triangles += om.indices.size() / 3;
        for (const glm::dvec3& p : om.pos) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    if (triangles == 0) {
        std::string why = std::to_string(counts.objectCount) + " CityObjects";
        if (counts.objectCount > 0) why += ", " + std::to_string(counts.withGeometry) + " with geometry";
        if (counts.degenerate > 0) why += ", " + std::to_string(counts.degenerate) + " degenerate polygons";
        if (!counts.skippedTypes.empty()) why += ", " + counts.skippedSummary();
        c.fail("no surfaces to draw", why);
    }
    return glm::dvec3(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), lo.z);
}

// One object appended to `model`; `local` is scratch.
void appendObject(const ObjectMesh& om, const city::FeatureEdgeOptions& fe, LoadedModel& model,
                  std::vector<glm::vec3>& local) {
    city::CityMesh& mesh = model.mesh;
    const auto object = static_cast<uint32_t>(mesh.buildings.size());
    city::BuildingRange range;
    range.firstIndex = static_cast<uint32_t>(mesh.indices.size());
    range.firstEdge = static_cast<uint32_t>(mesh.edges.size());
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    local.resize(om.pos.size());
    for (size_t i = 0; i < om.pos.size(); ++i) {
        local[i] = glm::vec3(om.pos[i] - model.origin);
        mesh.vertices.push_back({local[i], om.normal[i], om.cls[i], false, object});
    }
    for (uint32_t i : om.indices) mesh.indices.push_back(base + i);
    const size_t firstEdge = mesh.edges.size();
    city::appendFeatureEdges(local, om.indices, object, fe, mesh.edges);
    if (om.refineEdges) refineEdges(local, om.indices, om.cls, om.normal, mesh.edges, firstEdge);
    range.indexCount = static_cast<uint32_t>(mesh.indices.size()) - range.firstIndex;
    range.edgeCount = static_cast<uint32_t>(mesh.edges.size()) - range.firstEdge;
    mesh.buildings.push_back(range);
    model.objectNames.push_back(om.name);
}

void addWarnings(const Counts& counts, std::vector<std::string>& warnings) {
    if (!counts.skippedTypes.empty()) warnings.push_back(counts.skippedSummary());
    if (counts.degenerate > 0)
        warnings.push_back(std::to_string(counts.degenerate) + " degenerate polygons skipped (zero area)");
    if (counts.partial > 0)
        warnings.push_back(std::to_string(counts.partial) +
                           " polygons triangulated only in part (self-intersecting rings)");
    if (counts.emptyObjects > 0)
        warnings.push_back(std::to_string(counts.emptyObjects) + " CityObjects with geometry drew nothing");
    if (counts.badAttributes > 0)
        warnings.push_back(std::to_string(counts.badAttributes) +
                           " malformed CityObject attributes, parents or children lists not kept");
}

}  // namespace

namespace {

std::string lodList(const std::set<double>& lods) {
    std::string s;
    for (double l : lods) {
        std::string v = std::to_string(l);
        v.erase(v.find_last_not_of('0') + 1);
        if (v.back() == '.') v.pop_back();
        s += (s.empty() ? "" : ", ") + v;
    }
    return s;
}

// --lod N where objects lack it: they are drawn at their nearest LoD, and
// the warning says so (and which LoDs the file has).
void warnOfOtherLods(const Counts& counts, const LoadOptions& opts, std::vector<std::string>& warnings) {
    if (opts.lod < 0 || counts.otherLodObjects == 0) return;
    const std::string n = std::to_string(opts.lod);
    bool present = false;
    for (double l : counts.lods) present = present || std::floor(l) == opts.lod;
    warnings.push_back(present ? std::to_string(counts.otherLodObjects) + " CityObjects have no LoD " + n +
                                     " geometry and are drawn at another LoD (the file has LoD " +
                                     lodList(counts.lods) + ")"
                               : "the file has no LoD " + n + " geometry (it has LoD " + lodList(counts.lods) +
                                     "): every object is drawn at its nearest LoD");
}

}  // namespace

LoadedModel buildModel(const Ctx& c, const std::vector<ObjectMesh>& meshes, const Counts& counts,
                       const LoadOptions& opts) {
    LoadedModel model;
    warnOfOtherLods(counts, opts, model.warnings);
    model.format = "CityJSON";
    model.origin = originOf(c, meshes, counts);
    city::FeatureEdgeOptions fe;
    fe.creaseAngleDeg = opts.creaseAngleDeg;
    std::vector<glm::vec3> local;
    for (const ObjectMesh& om : meshes)
        if (!om.indices.empty()) appendObject(om, fe, model, local);
    city::CityMesh& mesh = model.mesh;
    mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].pos;
    for (const auto& v : mesh.vertices) {
        mesh.boundsMin = glm::min(mesh.boundsMin, v.pos);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.pos);
    }
    addWarnings(counts, model.warnings);
    return model;
}

}  // namespace vedute::models::cityjson
