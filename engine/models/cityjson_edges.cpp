#include "models/cityjson_edges.hpp"

#include <glm/geometric.hpp>

#include <bit>
#include <cmath>
#include <optional>
#include <unordered_map>

namespace vedute::models::cityjson {

namespace {

using city::EdgeClass;
using city::SurfaceClass;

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

}  // namespace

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

}  // namespace vedute::models::cityjson
