// CityJSON 1.0 / 1.1 / 2.0 and CityJSONSeq (.jsonl) import.
//
// Behaviour (see also the README's model section):
// - The file is read as a sequence of JSON values: one value is a CityJSON
//   document; a CityJSON header followed by CityJSONFeature values (one per
//   line, or pretty-printed over several) is a CityJSONSeq. Each feature has
//   its own vertices; the header's transform applies to all of them.
// - Every CityObject with drawable geometry becomes one object (BuildingRange,
//   objectNames entry = its id). BuildingParts are objects of their own.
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
//   malformed vertex, malformed boundaries, nothing to draw.
#include "models/model.hpp"

#include "city/feature_edges.hpp"
#include "core/error.hpp"
#include "city/polygon_triangulate.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace vedute::models {
namespace {

using city::Triangulation;
using city::TriangulateStatus;
using city::triangulatePolygon;

using Json = nlohmann::ordered_json;
using city::EdgeClass;
using city::SurfaceClass;

// One object's triangles before recentring (double positions).
struct ObjectMesh {
    std::string name;
    bool refineEdges = false;  // classify creases by surface classes
    std::vector<glm::dvec3> pos;
    std::vector<glm::vec3> normal;
    std::vector<SurfaceClass> cls;
    std::vector<uint32_t> indices;
};

// Vertices of one document, or template vertices through an instance's matrix.
struct VertexSource {
    const std::vector<glm::dvec3>* verts = nullptr;
    bool instanced = false;
    glm::dmat3 m{1.0};
    glm::dvec3 offset{0.0};
    const char* what = "vertex";  // for messages
};

bool isBuildingType(const std::string& t) { return t.rfind("Building", 0) == 0; }

// The class of up-facing faces of a non-building object (nullopt: guess).
std::optional<SurfaceClass> landClass(const std::string& t) {
    if (t == "Road" || t == "Railway" || t == "TransportSquare" || t == "Waterway") return SurfaceClass::Street;
    if (t == "PlantCover" || t == "SolitaryVegetationObject") return SurfaceClass::Park;
    if (t == "LandUse" || t == "TINRelief") return SurfaceClass::Block;
    if (t == "WaterBody") return SurfaceClass::Square;
    return std::nullopt;
}

std::optional<SurfaceClass> semanticClass(const std::string& t) {
    if (t == "RoofSurface") return SurfaceClass::Roof;
    if (t == "WallSurface" || t == "Window" || t == "Door") return SurfaceClass::Wall;
    if (t == "GroundSurface") return SurfaceClass::Ground;
    return std::nullopt;
}

bool isSurfaceType(const std::string& t) {
    return t == "MultiSurface" || t == "CompositeSurface" || t == "Solid" || t == "MultiSolid" ||
           t == "CompositeSolid" || t == "GeometryInstance";
}

// LoD as a number; -1 when absent or unreadable.
double parseLod(const Json& g) {
    auto it = g.find("lod");
    if (it == g.end()) return -1.0;
    if (it->is_number()) return it->get<double>();
    if (it->is_string()) {
        const std::string& s = it->get_ref<const std::string&>();
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() && *end == '\0' && std::isfinite(v)) return v;
    }
    return -1.0;
}

// A JSON value for a message: primitives as written (cut short), else the type.
std::string brief(const Json& j) {
    if (!j.is_primitive()) return std::string("(") + j.type_name() + ")";
    std::string s = j.is_string() ? j.get<std::string>() : j.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

// An element of a (possibly null or short) semantics values array.
const Json* element(const Json* arr, size_t i) {
    if (!arr || !arr->is_array() || i >= arr->size()) return nullptr;
    const Json& e = (*arr)[i];
    return e.is_null() ? nullptr : &e;
}

// Crease refinement from the classes of the two faces (nullopt: keep crease).
std::optional<EdgeClass> refine(SurfaceClass a, glm::vec3 na, SurfaceClass b, glm::vec3 nb, glm::vec3 dir) {
    const float steep = std::abs(dir.z);
    auto is = [&](SurfaceClass x, SurfaceClass y) { return (a == x && b == y) || (a == y && b == x); };
    if (is(SurfaceClass::Wall, SurfaceClass::Ground)) return EdgeClass::GroundOutline;
    if (is(SurfaceClass::Wall, SurfaceClass::Wall)) {
        if (steep > 0.7f) return EdgeClass::VerticalCorner;
        return std::nullopt;
    }
    if (is(SurfaceClass::Wall, SurfaceClass::Roof)) {
        const glm::vec3 roofN = a == SurfaceClass::Roof ? na : nb;
        if (roofN.z > 0.985f) return EdgeClass::RoofOutline;  // within ~10 degrees of flat
        return steep < 0.1f ? EdgeClass::Eave : EdgeClass::Rake;
    }
    if (is(SurfaceClass::Roof, SurfaceClass::Roof)) return steep < 0.1f ? EdgeClass::Ridge : EdgeClass::Hip;
    return std::nullopt;
}

struct PosKey {
    uint32_t x, y, z;
    bool operator==(const PosKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PosKeyHash {
    size_t operator()(const PosKey& k) const {
        return size_t(k.x) * 73856093u ^ size_t(k.y) * 19349663u ^ size_t(k.z) * 83492791u;
    }
};
PosKey keyOf(glm::vec3 p) {
    return {std::bit_cast<uint32_t>(p.x + 0.0f), std::bit_cast<uint32_t>(p.y + 0.0f), std::bit_cast<uint32_t>(p.z + 0.0f)};
}

// Upgrades the crease edges edges[first..] of one object using the classes of
// the two triangles along each (found by exact position).
void refineEdges(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& idx,
                 const std::vector<SurfaceClass>& cls, const std::vector<glm::vec3>& normal,
                 std::vector<city::MeshEdge>& edges, size_t first) {
    std::unordered_map<PosKey, uint32_t, PosKeyHash> ids;
    ids.reserve(pos.size());
    std::vector<uint32_t> id(pos.size());
    for (size_t i = 0; i < pos.size(); ++i)
        id[i] = ids.try_emplace(keyOf(pos[i]), static_cast<uint32_t>(ids.size())).first->second;
    struct Adj {
        uint32_t t[2];
        int count = 0;
    };
    std::unordered_map<uint64_t, Adj> adj;
    adj.reserve(idx.size());
    auto edgeKey = [](uint32_t a, uint32_t b) { return a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a); };
    for (size_t t = 0; t + 2 < idx.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = id[idx[t + k]], b = id[idx[t + (k + 1) % 3]];
            if (a == b) continue;
            Adj& e = adj[edgeKey(a, b)];
            if (e.count < 2) e.t[e.count] = static_cast<uint32_t>(t);
            ++e.count;
        }
    for (size_t k = first; k < edges.size(); ++k) {
        city::MeshEdge& e = edges[k];
        if (e.cls != EdgeClass::Crease) continue;
        auto ia = ids.find(keyOf(e.p0)), ib = ids.find(keyOf(e.p1));
        if (ia == ids.end() || ib == ids.end()) continue;
        auto it = adj.find(edgeKey(ia->second, ib->second));
        if (it == adj.end() || it->second.count != 2) continue;
        const uint32_t v0 = idx[it->second.t[0]], v1 = idx[it->second.t[1]];
        const glm::vec3 d = e.p1 - e.p0;
        const float len = glm::length(d);
        if (!(len > 0.0f)) continue;
        if (auto c = refine(cls[v0], normal[v0], cls[v1], normal[v1], d / len)) {
            e.cls = *c;
            e.importance = city::edgeImportance(*c);
        }
    }
}

class Reader {
public:
    Reader(const std::string& path, const LoadOptions& opts, size_t fileBytes)
        : path_(path), opts_(opts),
          // Output budget: templates and instances can make a small file
          // expand without bound; real models stay far below 8 triangles a byte.
          maxTriangles_(std::max<size_t>(1'000'000, 8 * fileBytes)) {}

    [[noreturn]] void fail(const std::string& what, const std::string& where = {}) const {
        throw Error(path_ + ": " + what + (where.empty() ? std::string() : " (" + where + ")"));
    }

    // The CityJSON document itself or a CityJSONSeq header.
    void header(const Json& doc, const std::string& where) {
        if (!doc.is_object()) fail("not a CityJSON file: the top level is not an object", where);
        auto type = doc.find("type");
        if (type == doc.end() || !type->is_string())
            fail("not a CityJSON file: no \"type\": \"CityJSON\"", where);
        if (*type != "CityJSON") {
            if (*type == "CityJSONFeature") fail("a CityJSONFeature without the CityJSON header before it", where);
            fail("not a CityJSON file: type is \"" + brief(*type) + "\"", where);
        }
        auto version = doc.find("version");
        if (version == doc.end()) fail("no CityJSON version", where);
        const std::string v = version->is_string() ? version->get<std::string>() : brief(*version);
        const bool known = v == "1.0" || v == "1.1" || v == "2.0" || v.rfind("1.0.", 0) == 0 ||
                           v.rfind("1.1.", 0) == 0 || v.rfind("2.0.", 0) == 0;
        if (!known) fail("unsupported CityJSON version " + v + " (1.0, 1.1 and 2.0 are read)", where);
        if (auto t = doc.find("transform"); t != doc.end()) {
            auto vec3 = [&](const char* key, glm::dvec3 fallback) {
                auto it = t->find(key);
                if (it == t->end()) return fallback;
                if (!it->is_array() || it->size() != 3 || !(*it)[0].is_number() || !(*it)[1].is_number() ||
                    !(*it)[2].is_number())
                    fail(std::string("malformed transform: ") + key + " is not 3 numbers", where);
                glm::dvec3 r((*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>());
                if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z))
                    fail(std::string("transform ") + key + " is not finite", where);
                return r;
            };
            scale_ = vec3("scale", glm::dvec3(1.0));
            translate_ = vec3("translate", glm::dvec3(0.0));
        }
        if (auto t = doc.find("geometry-templates"); t != doc.end() && t->is_object()) {
            if (auto tp = t->find("templates"); tp != t->end() && tp->is_array()) templates_ = *tp;
            if (auto tv = t->find("vertices-templates"); tv != t->end())
                templateVertices_ = readVertices(*tv, false, "vertices-templates", where);
        }
    }

    void feature(const Json& doc, const std::string& where) {
        if (!doc.is_object()) fail("a CityJSONSeq line is not an object", where);
        auto type = doc.find("type");
        if (type == doc.end() || *type != "CityJSONFeature")
            fail("a CityJSONSeq line is not a CityJSONFeature", where);
        objects(doc, where);
    }

    // CityObjects with the document's vertices.
    void objects(const Json& doc, const std::string& where) {
        std::vector<glm::dvec3> verts;
        if (auto v = doc.find("vertices"); v != doc.end()) verts = readVertices(*v, true, "vertex", where);
        auto objs = doc.find("CityObjects");
        if (objs == doc.end()) {
            if (doc.value("type", "") == "CityJSONFeature") fail("a CityJSONFeature without CityObjects", where);
            return;  // a header that leaves it out; nothing drawn says so at the end
        }
        if (!objs->is_object()) fail("CityObjects is not an object", where);
        objectCount_ += objs->size();
        VertexSource src;
        src.verts = &verts;
        for (auto it = objs->begin(); it != objs->end(); ++it) object(it.key(), it.value(), *objs, src, where);
    }

    LoadedModel finish() {
        LoadedModel model;
        model.format = "CityJSON";
        size_t triangles = 0;
        glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
        for (const ObjectMesh& om : meshes_) {
            triangles += om.indices.size() / 3;
            for (const glm::dvec3& p : om.pos) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        }
        if (triangles == 0) {
            std::string why = std::to_string(objectCount_) + " CityObjects";
            if (objectCount_ > 0) why += ", " + std::to_string(withGeometry_) + " with geometry";
            if (degenerate_ > 0) why += ", " + std::to_string(degenerate_) + " degenerate polygons";
            if (!skippedTypes_.empty()) why += ", " + skippedSummary();
            fail("no surfaces to draw", why);
        }
        model.origin = glm::dvec3(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), lo.z);
        city::CityMesh& mesh = model.mesh;
        city::FeatureEdgeOptions fe;
        fe.creaseAngleDeg = opts_.creaseAngleDeg;
        std::vector<glm::vec3> local;
        for (const ObjectMesh& om : meshes_) {
            if (om.indices.empty()) continue;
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
        mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].pos;
        for (const auto& v : mesh.vertices) {
            mesh.boundsMin = glm::min(mesh.boundsMin, v.pos);
            mesh.boundsMax = glm::max(mesh.boundsMax, v.pos);
        }
        if (!skippedTypes_.empty()) model.warnings.push_back(skippedSummary());
        if (degenerate_ > 0)
            model.warnings.push_back(std::to_string(degenerate_) + " degenerate polygons skipped (zero area)");
        if (partial_ > 0)
            model.warnings.push_back(std::to_string(partial_) +
                                     " polygons triangulated only in part (self-intersecting rings)");
        if (emptyObjects_ > 0)
            model.warnings.push_back(std::to_string(emptyObjects_) + " CityObjects with geometry drew nothing");
        return model;
    }

private:
    std::string path_;
    LoadOptions opts_;
    size_t maxTriangles_;
    size_t triangles_ = 0;
    glm::dvec3 scale_{1.0}, translate_{0.0};
    Json templates_ = Json::array();
    std::vector<glm::dvec3> templateVertices_;
    std::vector<ObjectMesh> meshes_;
    size_t objectCount_ = 0, withGeometry_ = 0, emptyObjects_ = 0;
    size_t degenerate_ = 0, partial_ = 0;
    std::map<std::string, size_t> skippedTypes_;  // geometry type -> count
    // Scratch for one polygon.
    std::vector<glm::dvec3> pts_;
    std::vector<uint32_t> sizes_;
    std::vector<int64_t> remap_;

    std::string skippedSummary() const {
        size_t n = 0;
        std::string names;
        for (const auto& [t, c] : skippedTypes_) {
            n += c;
            names += (names.empty() ? "" : ", ") + t;
        }
        return std::to_string(n) + " geometries not drawn (no surfaces): " + names;
    }

    std::vector<glm::dvec3> readVertices(const Json& arr, bool transformed, const char* what,
                                         const std::string& where) const {
        if (!arr.is_array()) fail(std::string(what) + " list is not an array", where);
        std::vector<glm::dvec3> out;
        out.reserve(arr.size());
        for (size_t i = 0; i < arr.size(); ++i) {
            const Json& v = arr[i];
            if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
                fail(std::string(what) + " " + std::to_string(i) + " is not 3 numbers", where);
            glm::dvec3 p(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
            if (transformed) p = p * scale_ + translate_;
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                fail(std::string(what) + " " + std::to_string(i) + " is not finite", where);
            out.push_back(p);
        }
        return out;
    }

    glm::dvec3 vertex(const Json& idx, const VertexSource& src, const std::string& where) const {
        if (!idx.is_number_integer())
            fail(std::string(src.what) + " index " + brief(idx) +
                     " is not an integer",
                 where);
        const int64_t i = idx.is_number_unsigned() ? static_cast<int64_t>(std::min<uint64_t>(idx.get<uint64_t>(), INT64_MAX))
                                                   : idx.get<int64_t>();
        const size_t n = src.verts->size();
        if (i < 0 || static_cast<uint64_t>(i) >= n)
            fail(std::string(src.what) + " index " + std::to_string(i) + " out of range (" + std::to_string(n) +
                     " vertices)",
                 where);
        const glm::dvec3 p = (*src.verts)[static_cast<size_t>(i)];
        return src.instanced ? src.m * p + src.offset : p;
    }

    const Json& array(const Json& j, const char* what, const std::string& where) const {
        if (!j.is_array()) fail(std::string("malformed geometry: ") + what + " is not an array", where);
        return j;
    }

    // The class a semantics value (an index into surfaces) gives, if any.
    std::optional<SurfaceClass> semantic(const Json* value, const Json* surfaces) const {
        if (!value || !value->is_number_integer() || !surfaces || !surfaces->is_array()) return std::nullopt;
        const int64_t k = value->get<int64_t>();
        if (k < 0 || static_cast<size_t>(k) >= surfaces->size()) return std::nullopt;
        const Json& s = (*surfaces)[static_cast<size_t>(k)];
        if (!s.is_object()) return std::nullopt;
        auto t = s.find("type");
        if (t == s.end() || !t->is_string()) return std::nullopt;
        return semanticClass(t->get<std::string>());
    }

    struct Target {
        ObjectMesh& om;
        std::optional<SurfaceClass> land;  // class of up faces without semantics (non-buildings)
    };

    void polygon(const Json& surface, const VertexSource& src, bool flip, std::optional<SurfaceClass> sem,
                 Target& tgt, const std::string& where) {
        array(surface, "a surface", where);
        pts_.clear();
        sizes_.clear();
        for (const Json& ring : surface) {
            array(ring, "a ring", where);
            const size_t start = pts_.size();
            for (const Json& idx : ring) pts_.push_back(vertex(idx, src, where));
            if (flip) std::reverse(pts_.begin() + static_cast<std::ptrdiff_t>(start), pts_.end());
            sizes_.push_back(static_cast<uint32_t>(pts_.size() - start));
        }
        if (sizes_.empty()) {
            ++degenerate_;
            return;
        }
        const Triangulation tri = triangulatePolygon(pts_, sizes_);
        if (tri.status == TriangulateStatus::Degenerate) {
            ++degenerate_;
            return;
        }
        if (tri.status == TriangulateStatus::Partial) ++partial_;
        const glm::vec3 n(tri.normal);
        SurfaceClass cls;
        if (sem) {
            cls = *sem;
        } else {
            cls = guessSurface(n);
            if (tgt.land && cls == SurfaceClass::Roof) cls = *tgt.land;
        }
        ObjectMesh& om = tgt.om;
        triangles_ += tri.triangles.size() / 3;
        if (triangles_ > maxTriangles_)
            fail("more than " + std::to_string(maxTriangles_) + " triangles for a file of this size (templates or "
                 "instances repeated too often)", where);
        remap_.assign(pts_.size(), -1);
        for (uint32_t k : tri.triangles) {
            if (remap_[k] < 0) {
                remap_[k] = static_cast<int64_t>(om.pos.size());
                om.pos.push_back(pts_[k]);
                om.normal.push_back(n);
                om.cls.push_back(cls);
            }
            om.indices.push_back(static_cast<uint32_t>(remap_[k]));
        }
    }

    void geometry(const Json& g, const VertexSource& src, bool flip, Target& tgt, const std::string& where,
                  bool allowInstance) {
        if (!g.is_object()) fail("malformed geometry: not an object", where);
        auto typeIt = g.find("type");
        if (typeIt == g.end() || !typeIt->is_string()) fail("malformed geometry: no type", where);
        const std::string& type = typeIt->get_ref<const std::string&>();
        if (!isSurfaceType(type)) {
            ++skippedTypes_[type];
            return;
        }
        if (type == "GeometryInstance") {
            if (!allowInstance) fail("malformed geometry: a template is itself a GeometryInstance", where);
            instance(g, src, tgt, where);
            return;
        }
        auto bIt = g.find("boundaries");
        if (bIt == g.end()) fail("malformed geometry: no boundaries", where);
        const Json& b = array(*bIt, "boundaries", where);
        const Json* surfaces = nullptr;
        const Json* values = nullptr;
        if (auto s = g.find("semantics"); s != g.end() && s->is_object()) {
            if (auto sf = s->find("surfaces"); sf != s->end()) surfaces = &*sf;
            if (auto v = s->find("values"); v != s->end()) values = &*v;
        }
        auto shell = [&](const Json& sh, const Json* shellValues) {
            array(sh, "a shell", where);
            for (size_t k = 0; k < sh.size(); ++k) polygon(sh[k], src, flip, semantic(element(shellValues, k), surfaces), tgt, where);
        };
        auto solid = [&](const Json& so, const Json* solidValues) {
            array(so, "a solid", where);
            for (size_t s = 0; s < so.size(); ++s) shell(so[s], element(solidValues, s));
        };
        if (type == "MultiSurface" || type == "CompositeSurface") {
            shell(b, values);
        } else if (type == "Solid") {
            solid(b, values);
        } else {  // MultiSolid, CompositeSolid
            for (size_t s = 0; s < b.size(); ++s) solid(b[s], element(values, s));
        }
    }

    const Json* templateOf(const Json& g, const std::string& where) const {
        auto t = g.find("template");
        if (t == g.end() || !t->is_number_integer()) fail("malformed GeometryInstance: no template index", where);
        const int64_t k = t->get<int64_t>();
        if (k < 0 || static_cast<size_t>(k) >= templates_.size())
            fail("template index " + std::to_string(k) + " out of range (" + std::to_string(templates_.size()) +
                     " geometry-templates)",
                 where);
        return &templates_[static_cast<size_t>(k)];
    }

    void instance(const Json& g, const VertexSource& src, Target& tgt, const std::string& where) {
        const Json* tpl = templateOf(g, where);
        auto b = g.find("boundaries");
        if (b == g.end() || !b->is_array() || b->size() != 1)
            fail("malformed GeometryInstance: boundaries is not one reference point", where);
        const glm::dvec3 ref = vertex((*b)[0], src, where);
        glm::dmat3 m(1.0);
        glm::dvec3 offset(0.0);
        if (auto mIt = g.find("transformationMatrix"); mIt != g.end()) {
            if (!mIt->is_array() || mIt->size() != 16)
                fail("malformed GeometryInstance: transformationMatrix is not 16 numbers", where);
            double v[16];
            for (int k = 0; k < 16; ++k) {
                if (!(*mIt)[k].is_number()) fail("malformed GeometryInstance: transformationMatrix is not 16 numbers", where);
                v[k] = (*mIt)[k].get<double>();
                if (!std::isfinite(v[k])) fail("GeometryInstance transformationMatrix is not finite", where);
            }
            // Row-major: row r is v[4r .. 4r+3]; glm is column-major (m[col][row]).
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) m[c][r] = v[4 * r + c];
            offset = glm::dvec3(v[3], v[7], v[11]);
        }
        VertexSource inst;
        inst.verts = &templateVertices_;
        inst.instanced = true;
        inst.m = m;
        inst.offset = offset + ref;
        inst.what = "template vertex";
        const bool mirror = glm::determinant(m) < 0.0;
        geometry(*tpl, inst, mirror, tgt, where + ", template " + std::to_string(tpl - &templates_[0]), false);
    }

    double geometryLod(const Json& g) const {
        double lod = parseLod(g);
        if (lod < 0.0 && g.value("type", "") == "GeometryInstance") {
            auto t = g.find("template");
            if (t != g.end() && t->is_number_integer()) {
                const int64_t k = t->get<int64_t>();
                if (k >= 0 && static_cast<size_t>(k) < templates_.size() && templates_[static_cast<size_t>(k)].is_object())
                    lod = parseLod(templates_[static_cast<size_t>(k)]);
            }
        }
        return lod;
    }

    // The LoD to draw among `lods` (see the file comment).
    double chooseLod(const std::vector<double>& lods) const {
        double best = -std::numeric_limits<double>::infinity();
        if (opts_.lod < 0) {
            for (double l : lods) best = std::max(best, l);
            return best;
        }
        const double want = opts_.lod;
        for (double l : lods)
            if (std::floor(l) == want) best = std::max(best, l);
        if (best > -std::numeric_limits<double>::infinity()) return best;
        for (double l : lods)
            if (l < want) best = std::max(best, l);
        if (best > -std::numeric_limits<double>::infinity()) return best;
        best = std::numeric_limits<double>::infinity();
        for (double l : lods) best = std::min(best, l);
        return best;
    }

    bool childHasSolidLod(const Json& obj, const Json& all) const {
        auto ch = obj.find("children");
        if (ch == obj.end() || !ch->is_array()) return false;
        for (const Json& id : *ch) {
            if (!id.is_string()) continue;
            auto c = all.find(id.get<std::string>());
            if (c == all.end() || !c->is_object()) continue;
            auto geo = c->find("geometry");
            if (geo == c->end() || !geo->is_array()) continue;
            for (const Json& g : *geo)
                if (g.is_object() && isSurfaceType(g.value("type", "")) && geometryLod(g) >= 1.0) return true;
        }
        return false;
    }

    void object(const std::string& id, const Json& obj, const Json& all, const VertexSource& src,
                const std::string& where) {
        const std::string prefix = where.empty() ? std::string() : where + ", ";
        if (!obj.is_object()) fail("CityObject is not an object", prefix + "CityObject '" + id + "'");
        auto geo = obj.find("geometry");
        if (geo == obj.end()) return;
        if (!geo->is_array()) fail("malformed CityObject: geometry is not an array", prefix + "CityObject '" + id + "'");
        if (geo->empty()) return;
        ++withGeometry_;
        const std::string type = obj.value("type", "");
        std::vector<double> lods;
        for (const Json& g : *geo) {
            if (!g.is_object()) fail("malformed geometry: not an object", prefix + "CityObject '" + id + "'");
            if (isSurfaceType(g.value("type", ""))) lods.push_back(geometryLod(g));
            else ++skippedTypes_[g.value("type", "(no type)")];
        }
        if (lods.empty()) return;
        const double lod = chooseLod(lods);
        if (lod >= 0.0 && lod < 1.0 && opts_.lod != 0 && childHasSolidLod(obj, all)) return;

        ObjectMesh om;
        om.name = id;
        const bool building = isBuildingType(type);
        Target tgt{om, building ? std::nullopt : landClass(type)};
        for (size_t k = 0; k < geo->size(); ++k) {
            const Json& g = (*geo)[k];
            if (!isSurfaceType(g.value("type", "")) || geometryLod(g) != lod) continue;
            geometry(g, src, false, tgt, prefix + "CityObject '" + id + "', geometry " + std::to_string(k), true);
            if (!building && g.contains("semantics")) om.refineEdges = true;
        }
        if (building) om.refineEdges = true;
        if (om.indices.empty()) {
            ++emptyObjects_;
            return;
        }
        meshes_.push_back(std::move(om));
    }
};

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
    std::istringstream in(text);
    Reader reader(path, opts, text.size());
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
    }
    if (values == 0) throw Error(path + ": empty file");
    return reader.finish();
}

}  // namespace vedute::models
