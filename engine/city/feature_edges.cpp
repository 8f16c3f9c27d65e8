#include "city/feature_edges.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace vedute::city {

namespace {

// Welds positions on a grid of cell size `tol`: points within tol of each
// other (in the same or a neighbouring cell) get one id.
std::vector<uint32_t> weld(const std::vector<glm::vec3>& pos, float tol) {
    struct Key {
        int64_t x, y, z;
        bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    };
    struct KeyHash {
        size_t operator()(const Key& k) const {  // unsigned arithmetic: wraps, never overflows
            return size_t(uint64_t(k.x) * 73856093u ^ uint64_t(k.y) * 19349663u ^ uint64_t(k.z) * 83492791u);
        }
    };
    std::unordered_map<Key, std::vector<uint32_t>, KeyHash> grid;
    grid.reserve(pos.size());
    std::vector<uint32_t> id(pos.size());
    std::vector<uint32_t> reps;  // representative vertex per welded id
    // Cells relative to the first point, clamped: far-off coordinates never
    // overflow the integer conversion.
    const glm::vec3 o = pos.empty() ? glm::vec3(0.0f) : pos[0];
    auto cell = [&](float v, float base) {
        double c = std::floor((double(v) - double(base)) / double(tol));
        return int64_t(std::clamp(c, -4.0e18, 4.0e18));
    };
    for (uint32_t i = 0; i < pos.size(); ++i) {
        const glm::vec3 p = pos[i];
        Key k{cell(p.x, o.x), cell(p.y, o.y), cell(p.z, o.z)};
        int64_t found = -1;
        for (int dx = -1; dx <= 1 && found < 0; ++dx)
            for (int dy = -1; dy <= 1 && found < 0; ++dy)
                for (int dz = -1; dz <= 1 && found < 0; ++dz) {
                    auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
                    if (it == grid.end()) continue;
                    for (uint32_t w : it->second)
                        if (glm::length(pos[reps[w]] - p) <= tol) { found = w; break; }
                }
        if (found < 0) {
            found = int64_t(reps.size());
            reps.push_back(i);
            grid[k].push_back(uint32_t(found));
        }
        id[i] = uint32_t(found);
    }
    return id;
}

// Undirected welded edge -> its adjacent triangles (normals).
struct Adjacent {
    uint32_t a, b;  // original vertex indices of one occurrence (for positions)
    glm::vec3 n[2];
    int faces = 0;
    bool fileDecided = false;  // a triangle whose edges the file names touches it
};

uint64_t edgeKey(uint32_t ia, uint32_t ib) { return ia < ib ? (uint64_t(ia) << 32 | ib) : (uint64_t(ib) << 32 | ia); }

struct Adjacency {
    std::vector<uint32_t> id;  // welded id per position
    std::unordered_map<uint64_t, Adjacent> edges;
    std::vector<uint64_t> order;  // first-seen order: deterministic output
};

// Positions welded (tolerance as FeatureEdgeOptions says) and every
// non-degenerate triangle's edges collected; `fileDecided` (per triangle,
// may be null) marks the edges of triangles whose edges the file names.
Adjacency buildAdjacency(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                         const FeatureEdgeOptions& opts, const std::vector<uint8_t>* fileDecided) {
    Adjacency adj;
    float tol = opts.weldTolerance;
    if (tol <= 0.0f) {
        glm::vec3 lo(positions[0]), hi(positions[0]);
        for (const auto& p : positions) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
        tol = std::max(glm::length(hi - lo) * 1e-5f, 1e-7f);
    }
    adj.id = weld(positions, tol);
    const std::vector<uint32_t>& id = adj.id;
    adj.edges.reserve(indices.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        uint32_t v[3] = {indices[t], indices[t + 1], indices[t + 2]};
        if (v[0] >= positions.size() || v[1] >= positions.size() || v[2] >= positions.size()) continue;
        glm::vec3 n = glm::cross(positions[v[1]] - positions[v[0]], positions[v[2]] - positions[v[0]]);
        float len = glm::length(n);
        if (!(len > 0.0f) || id[v[0]] == id[v[1]] || id[v[1]] == id[v[2]] || id[v[0]] == id[v[2]]) continue;
        n /= len;
        const bool decided = fileDecided && t / 3 < fileDecided->size() && (*fileDecided)[t / 3];
        for (int k = 0; k < 3; ++k) {
            uint32_t a = v[k], b = v[(k + 1) % 3];
            auto [it, inserted] = adj.edges.try_emplace(edgeKey(id[a], id[b]), Adjacent{a, b, {n, glm::vec3(0.0f)}, 0, false});
            if (inserted) adj.order.push_back(it->first);
            Adjacent& e = it->second;
            if (e.faces < 2) e.n[e.faces] = n;
            ++e.faces;
            e.fileDecided = e.fileDecided || decided;
        }
    }
    return adj;
}

// The class the crease angle gives an edge; false when it is smooth and
// smooth edges are not kept.
bool classifyByAngle(const Adjacent& e, float creaseCos, bool keepSmooth, EdgeClass& cls) {
    if (e.faces == 1) cls = EdgeClass::Boundary;
    else if (e.faces > 2 || glm::dot(e.n[0], e.n[1]) < creaseCos) cls = EdgeClass::Crease;  // non-manifold: always drawn
    else cls = EdgeClass::Smooth;
    return cls != EdgeClass::Smooth || keepSmooth;
}

// The class of an edge the file names: one face is a boundary, a hard
// edge a crease whatever its angle (the file says it is drawn), a
// silhouette edge smooth (drawn where it is a silhouette) unless it is
// non-manifold; false when it is smooth and smooth edges are not kept.
bool classifyNamed(const Adjacent& e, NamedEdgeKind kind, bool keepSmooth, EdgeClass& cls) {
    if (e.faces == 1) cls = EdgeClass::Boundary;
    else if (e.faces > 2 || kind == NamedEdgeKind::Hard) cls = EdgeClass::Crease;
    else cls = EdgeClass::Smooth;
    return cls != EdgeClass::Smooth || keepSmooth;
}

MeshEdge makeEdge(const std::vector<glm::vec3>& positions, const Adjacent& e, EdgeClass cls, uint32_t building) {
    const glm::vec3 n1 = cls == EdgeClass::Boundary ? glm::vec3(0.0f) : e.n[1];
    return {positions[e.a], positions[e.b], e.n[0], n1, cls, edgeImportance(cls), building};
}

}  // namespace

void appendFeatureEdges(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                        uint32_t building, const FeatureEdgeOptions& opts, std::vector<MeshEdge>& out) {
    if (positions.empty() || indices.size() < 3) return;
    const Adjacency adj = buildAdjacency(positions, indices, opts, nullptr);
    const float creaseCos = std::cos(glm::radians(opts.creaseAngleDeg));
    for (uint64_t key : adj.order) {
        const Adjacent& e = adj.edges.at(key);
        EdgeClass cls;
        if (classifyByAngle(e, creaseCos, opts.keepSmooth, cls)) out.push_back(makeEdge(positions, e, cls, building));
    }
}

size_t appendNamedEdges(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                        const NamedEdges& named, uint32_t building, const FeatureEdgeOptions& opts,
                        std::vector<MeshEdge>& out, std::vector<uint8_t>* matched) {
    if (matched) matched->assign(named.edges.size(), 0);
    if (positions.empty() || indices.size() < 3) return named.edges.size();
    const Adjacency adj = buildAdjacency(positions, indices, opts, &named.fileDecided);
    // Welded edge -> the strongest kind the file gives it (an edge named twice is drawn once).
    std::unordered_map<uint64_t, NamedEdgeKind> kinds;
    size_t unmatched = 0;
    for (size_t i = 0; i < named.edges.size(); ++i) {
        const NamedEdge& ne = named.edges[i];
        if (ne.a >= positions.size() || ne.b >= positions.size() || !adj.edges.count(edgeKey(adj.id[ne.a], adj.id[ne.b]))) {
            ++unmatched;
            continue;
        }
        if (matched) (*matched)[i] = 1;
        auto [it, inserted] = kinds.try_emplace(edgeKey(adj.id[ne.a], adj.id[ne.b]), ne.kind);
        if (ne.kind == NamedEdgeKind::Hard) it->second = NamedEdgeKind::Hard;
    }
    const float creaseCos = std::cos(glm::radians(opts.creaseAngleDeg));
    for (uint64_t key : adj.order) {
        const Adjacent& e = adj.edges.at(key);
        EdgeClass cls;
        bool keep;
        if (auto k = kinds.find(key); k != kinds.end()) keep = classifyNamed(e, k->second, opts.keepSmooth, cls);
        else if (e.fileDecided) keep = false;  // the file leaves it out: not drawn
        else keep = classifyByAngle(e, creaseCos, opts.keepSmooth, cls);
        if (keep) out.push_back(makeEdge(positions, e, cls, building));
    }
    return unmatched;
}

}  // namespace vedute::city
