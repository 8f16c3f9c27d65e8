// The mesher's face and edge emitter, shared by the building, prism and
// tree meshers (mesher.cpp, tree_mesh.cpp). Internal to engine/city.
#pragma once

#include "city/mesh.hpp"

#include <glm/geometric.hpp>

#include <initializer_list>
#include <span>

namespace vedute::city::detail {

inline constexpr glm::vec3 kUp{0.0f, 0.0f, 1.0f};

// Newell's normal of a planar polygon (robust for any vertex count).
inline glm::vec3 polygonNormal(std::initializer_list<glm::vec3> poly) {
    const glm::vec3 o = *poly.begin();
    glm::vec3 n(0.0f);
    const glm::vec3* p = poly.begin();
    const size_t count = poly.size();
    for (size_t i = 0; i < count; ++i) {
        const glm::vec3 a = p[i] - o, b = p[(i + 1) % count] - o;
        n += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const float len = glm::length(n);
    return len > 0.0f ? n / len : kUp;
}

// Appends faces and edges of one building (or ground) to a mesh.
struct Emitter {
    CityMesh& out;
    uint32_t building;
    bool landmark;

    uint32_t vertices(std::initializer_list<glm::vec3> poly, glm::vec3 normal, SurfaceClass cls) {
        const auto base = static_cast<uint32_t>(out.vertices.size());
        for (const glm::vec3& p : poly) out.vertices.push_back({p, normal, cls, landmark, building});
        return base;
    }
    uint32_t vertices(std::span<const glm::vec3> poly, glm::vec3 normal, SurfaceClass cls) {
        const auto base = static_cast<uint32_t>(out.vertices.size());
        for (const glm::vec3& p : poly) out.vertices.push_back({p, normal, cls, landmark, building});
        return base;
    }
    void fan(uint32_t base, size_t n) {
        for (uint32_t k = 1; k + 1 < n; ++k) {
            out.indices.push_back(base);
            out.indices.push_back(base + k);
            out.indices.push_back(base + k + 1);
        }
    }
    // A convex planar face; returns its normal.
    glm::vec3 convex(std::initializer_list<glm::vec3> poly, SurfaceClass cls) {
        const glm::vec3 n = polygonNormal(poly);
        fan(vertices(poly, n, cls), poly.size());
        return n;
    }
    void edge(glm::vec3 p0, glm::vec3 p1, glm::vec3 n0, glm::vec3 n1, EdgeClass cls) {
        out.edges.push_back({p0, p1, n0, n1, cls, edgeImportance(cls), building});
    }
};

}  // namespace vedute::city::detail
