#include "models/gltf_objects.hpp"

#include "models/gltf_export.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace vedute::models::gltf {

namespace {

// The unit normal of the triangle as stored (float positions relative to
// the origin), so faces, feature edges and shading agree; false when it is
// degenerate. Not inlined: GCC 12 at -O3 (SLP vectorizer) otherwise computed
// it from the unrounded double positions, off by degrees on slivers.
[[gnu::noinline]] bool faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, glm::vec3& out) {
    glm::dvec3 e1 = glm::dvec3(b) - glm::dvec3(a), e2 = glm::dvec3(c) - glm::dvec3(a), e3 = glm::dvec3(c) - glm::dvec3(b);
    glm::dvec3 n = glm::cross(e1, e2);
    double len = glm::length(n);
    double maxEdge2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
    if (!(len > 1e-10 * maxEdge2)) return false;
    out = glm::vec3(n / len);
    return true;
}

// The surfaces city::meshGround lays (a building's bottom, SurfaceClass::Ground, is not one).
bool isGroundSurface(city::SurfaceClass c) {
    using S = city::SurfaceClass;
    return c == S::Street || c == S::Block || c == S::Park || c == S::Square;
}

}  // namespace

glm::dvec3 modelOrigin(const Ctx& c, Meshes& meshes, const std::vector<Instance>& inst) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const auto& in : inst) {
        const MeshData& md = meshes.get(in.mesh);
        for (const auto& pd : md.prims)
            for (uint32_t v : pd.tris) {
                glm::dvec3 w = toOutput(in, (*pd.pos)[v]);
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
    }
    if (!std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z))
        c.fail("node transforms make the positions infinite", "nodes");
    double reach = std::max(glm::length(lo), glm::length(hi));
    if (reach > kMaxCoordinate)
        c.fail("positions reach " + std::to_string(reach) + ", beyond " + std::to_string(kMaxCoordinate) +
                   " (absurd POSITION values or node transforms)",
               "nodes");
    return glm::dvec3((lo.x + hi.x) * 0.5, (lo.y + hi.y) * 0.5, lo.z);
}

ObjectWriter::ObjectWriter(const LoadOptions& opts, PropertyTables& tables, FeatureProperties& properties,
                           LoadedModel& out, glm::dvec3 origin)
    : tables_(tables), properties_(properties), out_(out), origin_(origin) {
    feo_.creaseAngleDeg = opts.creaseAngleDeg;
    useFileEdges_ = !opts.guessEdges;
}

void ObjectWriter::reserve(uint64_t triangles) {
    out_.mesh.vertices.reserve(size_t(triangles * 3));
    out_.mesh.indices.reserve(size_t(triangles * 3));
}

void ObjectWriter::addInstance(const Instance& in, const MeshData& md) {
    city::CityMesh& mesh = out_.mesh;
    triangleRefs(md, refs_);
    std::optional<InstanceFileEdges> fileEdges;
    if (useFileEdges_) {
        reportUnusableFileEdges(md);
        if (std::any_of(md.prims.begin(), md.prims.end(), [](const PrimData& p) { return p.fileEdges.present(); }))
            fileEdges.emplace(md, in.flip);
    }
    size_t g = 0;
    while (g < refs_.size()) {
        size_t gEnd = g;
        while (gEnd < refs_.size() && refs_[gEnd].feature == refs_[g].feature) ++gEnd;
        uint32_t feature = refs_[g].feature;
        std::string name = in.name;
        if (md.hasFeatures && feature != kNoFeature) name = tables_.featureName(in.name, md.prims[refs_[g].prim], feature);
        objPos_.clear();
        objIdx_.clear();
        objTris_.clear();
        const uint32_t object = uint32_t(mesh.buildings.size());
        city::BuildingRange range;
        range.firstIndex = uint32_t(mesh.indices.size());
        objAllTrees_ = objAllGround_ = true;
        for (size_t k = g; k < gEnd; ++k) {
            if (addTriangle(in, md.prims[refs_[k].prim], refs_[k].tri, object)) objTris_.push_back(refs_[k]);
            else ++degenerate_;
        }
        g = gEnd;
        if (objIdx_.empty()) continue;
        finishObject(range, object, std::move(name), fileEdges ? &*fileEdges : nullptr);
        const int table = feature == kNoFeature ? -1 : md.prims[refs_[g - 1].prim].propertyTable;
        properties_.append(in, md.hasFeatures ? feature : kNoFeature, table, out_.attributes);
    }
    if (const uint64_t unmatched = fileEdges ? fileEdges->unmatchedSegments() : 0; unmatched > 0) {
        unmatchedSegments_ += unmatched;
        setWarning(out_.warnings, unmatchedWarning_,
                   std::to_string(unmatchedSegments_) + " outline segments match no drawn triangle edge (dropped)");
    }
}

void ObjectWriter::reportUnusableFileEdges(const MeshData& md) {
    for (const PrimData& p : md.prims) {
        if (p.fileEdges.problem.empty() || !unusableReported_.insert(&p).second) continue;
        if (++unusable_ == 1) firstUnusable_ = p.fileEdges.problem;
        setWarning(out_.warnings, unusableWarning_,
                   std::to_string(unusable_) + " primitives' edge extensions unusable, their edges guessed from " +
                       "crease angles (first: " + firstUnusable_ + ")");
    }
}

bool ObjectWriter::addTriangle(const Instance& in, const PrimData& pd, uint32_t tri, uint32_t object) {
    city::CityMesh& mesh = out_.mesh;
    const uint32_t* t = &pd.tris[size_t(tri) * 3];
    glm::dvec3 a = toOutput(in, (*pd.pos)[t[0]]) - origin_;
    glm::dvec3 b = toOutput(in, (*pd.pos)[t[1]]) - origin_;
    glm::dvec3 cc = toOutput(in, (*pd.pos)[t[2]]) - origin_;
    if (in.flip) std::swap(b, cc);
    glm::vec3 fa(a), fb(b), fc(cc), fn;
    if (!faceNormal(fa, fb, fc, fn)) return false;
    // The class the file says (Vedute's own _VEDUTE_SURFACE), else guessed from the normal.
    const uint8_t stored = pd.surfaces.empty() ? 0 : pd.surfaces[tri];
    city::SurfaceClass sc = pd.surfaces.empty() ? guessSurface(fn) : city::SurfaceClass(stored & ~kSurfaceLandmarkBit);
    const bool landmark = (stored & kSurfaceLandmarkBit) != 0;
    objAllTrees_ = objAllTrees_ && !pd.surfaces.empty() && sc == city::SurfaceClass::Tree;
    objAllGround_ = objAllGround_ && !pd.surfaces.empty() && isGroundSurface(sc);
    uint32_t base = uint32_t(mesh.vertices.size());
    uint32_t local = uint32_t(objPos_.size());
    for (const glm::vec3& p : {fa, fb, fc}) {
        mesh.vertices.push_back({p, fn, sc, landmark, object, pd.hint});
        objPos_.push_back(p);
        if (!haveBounds_) {
            mesh.boundsMin = mesh.boundsMax = p;
            haveBounds_ = true;
        }
        mesh.boundsMin = glm::min(mesh.boundsMin, p);
        mesh.boundsMax = glm::max(mesh.boundsMax, p);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
    objIdx_.insert(objIdx_.end(), {local, local + 1, local + 2});
    return true;
}

void ObjectWriter::finishObject(city::BuildingRange range, uint32_t object, std::string name,
                                InstanceFileEdges* fileEdges) {
    city::CityMesh& mesh = out_.mesh;
    range.indexCount = uint32_t(mesh.indices.size()) - range.firstIndex;
    range.firstEdge = uint32_t(mesh.edges.size());
    // Edges are found around the object's own centre: the weld grid's
    // cells are a fraction of the object's size, so far from the
    // model's origin their indices would overflow.
    glm::vec3 olo = objPos_[0], ohi = objPos_[0];
    for (const glm::vec3& p : objPos_) {
        olo = glm::min(olo, p);
        ohi = glm::max(ohi, p);
    }
    const glm::vec3 centre = (olo + ohi) * 0.5f;
    for (glm::vec3& p : objPos_) p -= centre;
    appendEdges(object, name, fileEdges);
    for (size_t e = range.firstEdge; e < mesh.edges.size(); ++e) {
        mesh.edges[e].p0 += centre;
        mesh.edges[e].p1 += centre;
    }
    range.edgeCount = uint32_t(mesh.edges.size()) - range.firstEdge;
    range.trees = objAllTrees_;
    mesh.buildings.push_back(range);
    out_.objectNames.push_back(std::move(name));
}

void ObjectWriter::appendEdges(uint32_t object, const std::string& name, InstanceFileEdges* fileEdges) {
    if (!fileEdges || !fileEdges->any(objTris_)) {
        // The ground as Vedute writes it: no strokes to guess (the file's own are kept).
        if (!(objAllGround_ && name == "ground")) city::appendFeatureEdges(objPos_, objIdx_, object, feo_, out_.mesh.edges);
        return;
    }
    const city::NamedEdges named = fileEdges->named(objTris_);
    std::vector<uint8_t> matched;
    city::appendNamedEdges(objPos_, objIdx_, named, object, feo_, out_.mesh.edges, &matched);
    fileEdges->markMatched(matched);
}

}  // namespace vedute::models::gltf
