// Tree meshes: a crown that reads as round from every side at 20 triangles
// (an icosahedron: a pentagonal antiprism capped by two pyramids, scaled to
// the crown's radius and height) on a thin three-sided trunk. Flat faces,
// so the tone shading breaks the crown into a few facets like a drawn tree.
#include "city/mesh.hpp"

#include "city/mesh_emitter.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace vedute::city {
namespace {

constexpr float kCrownAspect = 1.1f;      // half height / radius of a free crown
constexpr float kMaxCrownShare = 0.32f;   // of the tree's height, each half of the crown
constexpr float kPi = 3.14159265358979f;
constexpr float kGolden = 0.61803399f;

struct Crown {
    glm::vec3 top, bottom;
    std::array<glm::vec3, 5> upper, lower;  // lower[k] sits between upper[k] and upper[k + 1]
};

// The crown of a tree; `turn` (0..1) rotates it about its axis so
// neighbouring trees do not show the same facets.
Crown crownOf(const Tree& t, float turn) {
    const float half = std::min(kCrownAspect * t.crownRadius, kMaxCrownShare * t.height);
    const glm::vec3 centre(t.pos, t.height - half);
    const float ringZ = half / std::sqrt(5.0f);  // the icosahedron's rings at +-1/sqrt(5) of its radius
    Crown c;
    c.top = centre + glm::vec3(0.0f, 0.0f, half);
    c.bottom = centre - glm::vec3(0.0f, 0.0f, half);
    for (int k = 0; k < 5; ++k) {
        const float a = 2.0f * kPi * (turn + float(k)) / 5.0f, b = a + kPi / 5.0f;
        c.upper[k] = centre + glm::vec3(t.crownRadius * std::cos(a), t.crownRadius * std::sin(a), ringZ);
        c.lower[k] = centre + glm::vec3(t.crownRadius * std::cos(b), t.crownRadius * std::sin(b), -ringZ);
    }
    return c;
}

// 20 faces, counter-clockwise from outside, and the 30 edges between them
// with both faces' normals (silhouette strokes need them).
void meshCrown(detail::Emitter& e, const Crown& c) {
    std::array<glm::vec3, 5> cap, down, up, base;  // face normals
    for (int k = 0; k < 5; ++k) {
        const int n = (k + 1) % 5;
        cap[k] = e.convex({c.top, c.upper[k], c.upper[n]}, SurfaceClass::Tree);
        down[k] = e.convex({c.upper[k], c.lower[k], c.upper[n]}, SurfaceClass::Tree);
        up[k] = e.convex({c.lower[k], c.lower[n], c.upper[n]}, SurfaceClass::Tree);
        base[k] = e.convex({c.bottom, c.lower[n], c.lower[k]}, SurfaceClass::Tree);
    }
    for (int k = 0; k < 5; ++k) {
        const int n = (k + 1) % 5, p = (k + 4) % 5;
        e.edge(c.top, c.upper[k], cap[p], cap[k], EdgeClass::Smooth);
        e.edge(c.upper[k], c.upper[n], cap[k], down[k], EdgeClass::Smooth);
        e.edge(c.upper[k], c.lower[k], down[k], up[p], EdgeClass::Smooth);
        e.edge(c.lower[k], c.upper[n], down[k], up[k], EdgeClass::Smooth);
        e.edge(c.lower[k], c.lower[n], up[k], base[k], EdgeClass::Smooth);
        e.edge(c.bottom, c.lower[k], base[p], base[k], EdgeClass::Smooth);
    }
}

// Three walls from the ground into the crown's centre.
void meshTrunk(detail::Emitter& e, const Tree& t, float top, float turn) {
    std::array<glm::vec2, 3> ring;
    for (int k = 0; k < 3; ++k) {
        const float a = 2.0f * kPi * (turn + float(k)) / 3.0f;
        ring[k] = t.pos + kTreeTrunkRadius * glm::vec2(std::cos(a), std::sin(a));
    }
    for (int k = 0; k < 3; ++k) {
        const glm::vec2 a = ring[k], b = ring[(k + 1) % 3];
        const glm::vec2 d = glm::normalize(b - a);
        const glm::vec3 outward(d.y, -d.x, 0.0f);  // right of a counter-clockwise edge
        e.fan(e.vertices({glm::vec3(a, 0.0f), glm::vec3(b, 0.0f), glm::vec3(b, top), glm::vec3(a, top)}, outward,
                         SurfaceClass::Tree),
              4);
    }
}

}  // namespace

void meshTrees(std::span<const Tree> trees, uint32_t objectIndex, uint32_t patch, CityMesh& out) {
    BuildingRange range;
    range.firstIndex = static_cast<uint32_t>(out.indices.size());
    range.firstEdge = static_cast<uint32_t>(out.edges.size());
    range.patch = patch;
    range.trees = true;
    const size_t firstVertex = out.vertices.size();
    detail::Emitter e{out, objectIndex, false};
    for (size_t i = 0; i < trees.size(); ++i) {
        const float turn = std::fmod(float(i) * kGolden, 1.0f);
        const Crown crown = crownOf(trees[i], turn);
        meshCrown(e, crown);
        meshTrunk(e, trees[i], 0.5f * (crown.top.z + crown.bottom.z), turn);
    }
    range.indexCount = static_cast<uint32_t>(out.indices.size()) - range.firstIndex;
    range.edgeCount = static_cast<uint32_t>(out.edges.size()) - range.firstEdge;
    if (firstVertex == 0 && out.vertices.size() > 0) out.boundsMin = out.boundsMax = out.vertices[0].pos;
    for (size_t v = firstVertex; v < out.vertices.size(); ++v) {
        out.boundsMin = glm::min(out.boundsMin, out.vertices[v].pos);
        out.boundsMax = glm::max(out.boundsMax, out.vertices[v].pos);
    }
    out.buildings.push_back(range);
}

}  // namespace vedute::city
