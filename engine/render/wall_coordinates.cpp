#include "render/wall_coordinates.hpp"

#include "city/mesh.hpp"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace vedute::render {

namespace {

using city::SurfaceClass;

// Union-find over vertices with path halving.
uint32_t root(std::vector<uint32_t>& parent, uint32_t v) {
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

void unite(std::vector<uint32_t>& parent, uint32_t a, uint32_t b) {
    a = root(parent, a);
    b = root(parent, b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

// Walls steeper than this (|normal.z| below it) get window coordinates.
constexpr float kVerticalNormalZ = 0.3f;
constexpr float kMaxHalf = 65504.0f;  // the largest float16

}  // namespace

std::vector<WallVertex> wallCoordinates(const city::CityMesh& mesh) {
    const size_t n = mesh.vertices.size();
    std::vector<WallVertex> out(n, WallVertex{0, 0});
    std::vector<uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto isWall = [&](uint32_t v) {
        const city::MeshVertex& m = mesh.vertices[v];
        return m.surface == SurfaceClass::Wall && std::abs(m.normal.z) < kVerticalNormalZ;
    };
    std::vector<bool> wall(n, false);
    for (size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
        const uint32_t a = mesh.indices[k], b = mesh.indices[k + 1], c = mesh.indices[k + 2];
        if (a >= n || b >= n || c >= n || !isWall(a) || !isWall(b) || !isWall(c)) continue;
        unite(parent, a, b);
        unite(parent, a, c);
        wall[a] = wall[b] = wall[c] = true;
    }
    // Each wall's extent along its own horizontal direction (its root's normal).
    auto along = [&](uint32_t v, uint32_t r) {
        const glm::vec3 nr = mesh.vertices[r].normal;
        const double len = std::hypot(double(nr.x), double(nr.y));
        const glm::vec3 p = mesh.vertices[v].pos;
        return (-double(nr.y) * p.x + double(nr.x) * p.y) / std::max(len, 1e-12);
    };
    std::vector<double> lo(n, std::numeric_limits<double>::max()), hi(n, -std::numeric_limits<double>::max());
    for (uint32_t v = 0; v < n; ++v) {
        if (!wall[v]) continue;
        const uint32_t r = root(parent, v);
        const double u = along(v, r);
        lo[r] = std::min(lo[r], u);
        hi[r] = std::max(hi[r], u);
    }
    for (uint32_t v = 0; v < n; ++v) {
        if (!wall[v]) continue;
        const uint32_t r = root(parent, v);
        const double width = hi[r] - lo[r];
        if (!(width > 1e-4)) continue;
        const double f = std::clamp((along(v, r) - lo[r]) / width, 0.0, 1.0);
        out[v].along = uint16_t(std::lround(f * 65535.0));
        out[v].width = glm::packHalf1x16(float(std::min(width, double(kMaxHalf))));
    }
    return out;
}

float wallAlong(const WallVertex& v) { return float(v.along) / 65535.0f; }
float wallWidth(const WallVertex& v) { return glm::unpackHalf1x16(v.width); }

}  // namespace vedute::render
