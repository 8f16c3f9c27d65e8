#include "models/gltf_outline.hpp"

#include "core/error.hpp"
#include "models/gltf_features.hpp"
#include "models/gltf_meshes.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace vedute::models::gltf {

namespace {

constexpr const char* kOutline = "CESIUM_primitive_outline";
constexpr const char* kVisibility = "EXT_mesh_primitive_edge_visibility";

// What makes an extension unusable; caught by readFileEdges.
struct Unusable {
    std::string why;
};

std::string numberText(double d) {
    if (d == std::floor(d) && std::abs(d) < 1e15) return std::to_string(int64_t(d));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", d);
    return buf;
}

// The accessor index under `key` of the extension object `ext`.
int accessorOf(const tinygltf::Model& m, const tinygltf::Value& ext, const char* key, const std::string& what) {
    const tinygltf::Value& v = ext.IsObject() ? ext.Get(key) : ext;
    if (!ext.IsObject() || !v.IsNumber()) throw Unusable{what + " has no accessor index \"" + key + "\""};
    const double d = v.GetNumberAsDouble();
    if (!(d >= 0.0 && d < double(m.accessors.size())) || d != std::floor(d))
        throw Unusable{what + " refers to accessor " + numberText(d) + ", which does not exist"};
    return int(d);
}

// Accessor `ai` as integers: SCALAR, an integer component type (unsigned
// ones only when `unsignedOnly`; the Cesium sample's outline is signed
// short), not normalized.
std::vector<double> integers(const Accessors& acc, const tinygltf::Model& m, int ai, bool unsignedOnly,
                             const std::string& what, const std::string& where) {
    const auto& a = m.accessors[size_t(ai)];
    const std::string name = what + " " + accWhere(ai);
    if (a.type != TINYGLTF_TYPE_SCALAR) throw Unusable{name + " is " + typeName(a.type) + ", expected SCALAR"};
    const int ct = a.componentType;
    const bool isUnsigned = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                            ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    const bool isSigned = ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_SHORT ||
                          ct == TINYGLTF_COMPONENT_TYPE_INT;
    if (!isUnsigned && !(isSigned && !unsignedOnly))
        throw Unusable{name + " has component type " + componentName(ct) + " (expected " +
                       (unsignedOnly ? "unsigned byte, short or int" : "an integer type") + ")"};
    if (a.normalized) throw Unusable{name + " must not be normalized"};
    return acc.decode<double>(ai, where);
}

void checkVertex(double v, size_t vertexCount, size_t element, const std::string& name) {
    if (!(v >= 0.0 && v < double(vertexCount)))
        throw Unusable{name + " index " + std::to_string(int64_t(v)) + " out of range: POSITION has " +
                       std::to_string(vertexCount) + " vertices (element " + std::to_string(element) + ")"};
}

// CESIUM_primitive_outline: {"indices": accessor of vertex pairs}.
void readOutline(const Accessors& acc, const tinygltf::Model& m, const tinygltf::Value& ext, const std::string& where,
                 size_t vertexCount, FileEdges& out) {
    const int ai = accessorOf(m, ext, "indices", kOutline);
    const std::string name = std::string(kOutline) + " indices " + accWhere(ai);
    const std::vector<double> v = integers(acc, m, ai, false, std::string(kOutline) + " indices", where);
    if (v.size() % 2 != 0)
        throw Unusable{name + " has an odd count " + std::to_string(v.size()) + " (pairs of vertex indices expected)"};
    out.segments.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        checkVertex(v[i], vertexCount, i, name);
        out.segments[i] = uint32_t(v[i]);
    }
    out.source = FileEdges::Source::Outline;
}

// EXT_mesh_primitive_edge_visibility lineStrings: hard edges as strings of
// vertex indices, strings separated by the type's maximum (restart) value.
void readLineStrings(const Accessors& acc, const tinygltf::Model& m, const tinygltf::Value& strings,
                     const std::string& where, size_t vertexCount, FileEdges& out) {
    if (!strings.IsArray()) throw Unusable{std::string(kVisibility) + " lineStrings is not an array"};
    for (size_t s = 0; s < strings.ArrayLen(); ++s) {
        const std::string what = std::string(kVisibility) + " lineStrings[" + std::to_string(s) + "]";
        const int ai = accessorOf(m, strings.Get(int(s)), "indices", what);
        const std::vector<double> v = integers(acc, m, ai, true, what + " indices", where);
        const int ct = m.accessors[size_t(ai)].componentType;
        const double restart = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 255.0
                               : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 65535.0
                                                                              : 4294967295.0;
        for (size_t i = 0; i < v.size(); ++i) {
            if (v[i] == restart) continue;
            checkVertex(v[i], vertexCount, i, what + " " + accWhere(ai));
            if (i > 0 && v[i - 1] != restart) out.segments.insert(out.segments.end(), {uint32_t(v[i - 1]), uint32_t(v[i])});
        }
    }
}

// EXT_mesh_primitive_edge_visibility: the visibility bitfield and lineStrings.
void readVisibility(const Accessors& acc, const tinygltf::Model& m, const tinygltf::Value& ext,
                    const std::string& where, size_t vertexCount, size_t triangles, FileEdges& out) {
    if (!ext.IsObject()) throw Unusable{std::string(kVisibility) + " is not an object"};
    if (!ext.Has("visibility") && !ext.Has("lineStrings"))
        throw Unusable{std::string(kVisibility) + " has neither visibility nor lineStrings"};
    if (ext.Has("visibility")) {
        const int ai = accessorOf(m, ext, "visibility", kVisibility);
        const auto& a = m.accessors[size_t(ai)];
        const std::string name = std::string(kVisibility) + " visibility " + accWhere(ai);
        if (a.type != TINYGLTF_TYPE_SCALAR || a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || a.normalized)
            throw Unusable{name + " must be SCALAR unsigned byte (is " + typeName(a.type) + " " +
                           componentName(a.componentType) + ")"};
        const uint64_t need = (uint64_t(triangles) * 6 + 7) / 8;
        if (uint64_t(a.count) < need)
            throw Unusable{name + " has " + std::to_string(a.count) + " bytes, " + std::to_string(need) + " needed for " +
                           std::to_string(triangles) + " triangles"};
        const std::vector<uint32_t> bytes = acc.decode<uint32_t>(ai, where);
        out.visibility.assign(bytes.begin(), bytes.end());
    }
    if (ext.Has("lineStrings")) readLineStrings(acc, m, ext.Get("lineStrings"), where, vertexCount, out);
    out.source = FileEdges::Source::Visibility;
}

}  // namespace

unsigned FileEdges::edgeVisibility(size_t tri, int k) const {
    const size_t bit = (tri * 3 + size_t(k)) * 2;
    if (bit / 8 >= visibility.size()) return 0;
    return (visibility[bit / 8] >> (bit % 8)) & 3u;
}

FileEdges readFileEdges(const Ctx& c, const Accessors& acc, const tinygltf::Model& m, const tinygltf::Primitive& prim,
                        const std::string& where, size_t vertexCount, size_t triangles) {
    FileEdges out;
    const auto vis = prim.extensions.find(kVisibility);
    const auto outline = prim.extensions.find(kOutline);
    if (vis == prim.extensions.end() && outline == prim.extensions.end()) return out;
    try {
        // The richer extension wins when a primitive carries both.
        if (vis != prim.extensions.end()) readVisibility(acc, m, vis->second, where, vertexCount, triangles, out);
        else readOutline(acc, m, outline->second, where, vertexCount, out);
    } catch (const Unusable& u) {
        out = FileEdges{};
        out.problem = where + ": " + u.why;
    } catch (const Error& e) {  // an accessor's buffer data unreadable: "<file>: <what> (<where>)"
        std::string msg = e.what();
        if (msg.rfind(c.file + ": ", 0) == 0) msg = msg.substr(c.file.size() + 2);
        const std::string suffix = " (" + where + ")";
        if (msg.size() > suffix.size() && msg.compare(msg.size() - suffix.size(), suffix.size(), suffix) == 0)
            msg.resize(msg.size() - suffix.size());
        out = FileEdges{};
        out.problem = where + ": " + (vis != prim.extensions.end() ? kVisibility : kOutline) + " " + msg;
    }
    return out;
}

void setWarning(std::vector<std::string>& warnings, size_t& slot, const std::string& text) {
    if (slot == std::string::npos) {
        slot = warnings.size();
        warnings.push_back(text);
    } else {
        warnings[slot] = text;
    }
}

InstanceFileEdges::InstanceFileEdges(const MeshData& md, bool flip)
    : md_(md), flip_(flip), start_(md.prims.size()), incident_(md.prims.size()), segmentDrawn_(md.prims.size()) {
    for (size_t p = 0; p < md.prims.size(); ++p) segmentDrawn_[p].assign(md.prims[p].fileEdges.segments.size() / 2, 0);
}

bool InstanceFileEdges::any(const std::vector<TriRef>& tris) const {
    for (const TriRef& t : tris)
        if (md_.prims[t.prim].fileEdges.present()) return true;
    return false;
}

void InstanceFileEdges::buildIncident(uint32_t p) {
    std::vector<uint32_t>& st = start_[p];
    if (!st.empty()) return;
    const std::vector<uint32_t>& seg = md_.prims[p].fileEdges.segments;
    st.assign(md_.prims[p].pos->size() + 1, 0);
    for (uint32_t v : seg) ++st[v + 1];
    for (size_t v = 0; v + 1 < st.size(); ++v) st[v + 1] += st[v];
    std::vector<uint32_t>& inc = incident_[p];
    inc.resize(seg.size());
    std::vector<uint32_t> fill(st.begin(), st.end() - 1);
    for (size_t i = 0; i < seg.size(); ++i) inc[fill[seg[i]]++] = uint32_t(i / 2);
}

city::NamedEdges InstanceFileEdges::named(const std::vector<TriRef>& tris) {
    city::NamedEdges out;
    lastSegments_.clear();
    out.fileDecided.resize(tris.size(), 0);
    // (primitive, file vertex) -> a stored vertex of the object, for outline segments.
    std::unordered_map<uint64_t, uint32_t> local;
    for (size_t i = 0; i < tris.size(); ++i) {
        const PrimData& pd = md_.prims[tris[i].prim];
        if (!pd.fileEdges.present()) continue;
        out.fileDecided[i] = 1;
        const uint32_t* t = &pd.tris[size_t(tris[i].tri) * 3];
        uint32_t stored[3];  // the stored vertex of each file corner (corners 1 and 2 swapped by a flip)
        for (int k = 0; k < 3; ++k) stored[k] = uint32_t(3 * i) + uint32_t(k == 0 ? 0 : flip_ ? 3 - k : k);
        for (int k = 0; k < 3; ++k) {
            if (!pd.fileEdges.segments.empty()) local.try_emplace((uint64_t(tris[i].prim) << 32) | t[k], stored[k]);
            const unsigned vis = pd.fileEdges.edgeVisibility(tris[i].tri, k);
            if (vis == 0) continue;
            out.edges.push_back({stored[k], stored[(k + 1) % 3],
                                 vis == 1 ? city::NamedEdgeKind::Silhouette : city::NamedEdgeKind::Hard});
            lastSegments_.push_back(~uint64_t(0));
        }
    }
    for (const auto& [key, a] : local) {
        const uint32_t p = uint32_t(key >> 32), v = uint32_t(key);
        buildIncident(p);
        const std::vector<uint32_t>& start = start_[p];
        const std::vector<uint32_t>& inc = incident_[p];
        const std::vector<uint32_t>& seg = md_.prims[p].fileEdges.segments;
        for (uint32_t k = start[v]; k < start[v + 1]; ++k) {
            const uint32_t s = inc[k];
            if (seg[2 * s] != v) continue;  // each segment once, from its first vertex
            auto b = local.find((uint64_t(p) << 32) | seg[2 * s + 1]);
            if (b == local.end()) continue;  // another object's, or no drawn triangle uses it
            out.edges.push_back({a, b->second, city::NamedEdgeKind::Hard});
            lastSegments_.push_back((uint64_t(p) << 32) | s);
        }
    }
    return out;
}

void InstanceFileEdges::markMatched(const std::vector<uint8_t>& matched) {
    for (size_t i = 0; i < matched.size() && i < lastSegments_.size(); ++i)
        if (matched[i] && lastSegments_[i] != ~uint64_t(0))
            segmentDrawn_[size_t(lastSegments_[i] >> 32)][size_t(uint32_t(lastSegments_[i]))] = 1;
}

uint64_t InstanceFileEdges::unmatchedSegments() const {
    uint64_t n = 0;
    for (const auto& drawn : segmentDrawn_)
        for (uint8_t d : drawn) n += d == 0;
    return n;
}

}  // namespace vedute::models::gltf
