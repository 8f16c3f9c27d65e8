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

}  // namespace

void appendFeatureEdges(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                        uint32_t building, const FeatureEdgeOptions& opts, std::vector<MeshEdge>& out) {
    if (positions.empty() || indices.size() < 3) return;
    float tol = opts.weldTolerance;
    if (tol <= 0.0f) {
        glm::vec3 lo(positions[0]), hi(positions[0]);
        for (const auto& p : positions) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
        tol = std::max(glm::length(hi - lo) * 1e-5f, 1e-7f);
    }
    std::vector<uint32_t> id = weld(positions, tol);

    // Undirected welded edge -> adjacent triangles (normals).
    struct Adjacent {
        uint32_t a, b;         // original vertex indices of one occurrence (for positions)
        glm::vec3 n[2];
        int faces = 0;
    };
    std::unordered_map<uint64_t, Adjacent> edges;
    edges.reserve(indices.size());
    std::vector<uint64_t> order;  // first-seen order: deterministic output
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        uint32_t v[3] = {indices[t], indices[t + 1], indices[t + 2]};
        if (v[0] >= positions.size() || v[1] >= positions.size() || v[2] >= positions.size()) continue;
        glm::vec3 n = glm::cross(positions[v[1]] - positions[v[0]], positions[v[2]] - positions[v[0]]);
        float len = glm::length(n);
        if (!(len > 0.0f) || id[v[0]] == id[v[1]] || id[v[1]] == id[v[2]] || id[v[0]] == id[v[2]]) continue;
        n /= len;
        for (int k = 0; k < 3; ++k) {
            uint32_t a = v[k], b = v[(k + 1) % 3];
            uint32_t ia = id[a], ib = id[b];
            uint64_t key = ia < ib ? (uint64_t(ia) << 32 | ib) : (uint64_t(ib) << 32 | ia);
            auto [it, inserted] = edges.try_emplace(key, Adjacent{a, b, {n, glm::vec3(0.0f)}, 0});
            if (inserted) order.push_back(key);
            Adjacent& e = it->second;
            if (e.faces < 2) e.n[e.faces] = n;
            ++e.faces;
        }
    }
    const float creaseCos = std::cos(glm::radians(opts.creaseAngleDeg));
    for (uint64_t key : order) {
        const Adjacent& e = edges[key];
        EdgeClass cls;
        glm::vec3 n1 = e.n[1];
        if (e.faces == 1) {
            cls = EdgeClass::Boundary;
            n1 = glm::vec3(0.0f);
        } else if (e.faces > 2 || glm::dot(e.n[0], e.n[1]) < creaseCos) {
            cls = EdgeClass::Crease;  // non-manifold edges are always drawn
        } else {
            if (!opts.keepSmooth) continue;
            cls = EdgeClass::Smooth;
        }
        out.push_back({positions[e.a], positions[e.b], e.n[0], n1, cls, edgeImportance(cls), building});
    }
}

}  // namespace vedute::city
