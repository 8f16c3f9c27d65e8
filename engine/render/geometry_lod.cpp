#include "render/geometry_lod.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <utility>

namespace vedute::render {

namespace {

using city::MeshVertex;
using city::SurfaceClass;

constexpr float kGroundSlack = 0.05f;  // m: a face this close to the object's ground lies on it
constexpr float kDownNormalZ = -0.99f; // a face's unit normal.z below this faces down

// Appends coarse faces to `g`; indices name scene vertices (base: the scene's vertex count).
struct Builder {
    const city::CityMesh& mesh;
    const ObjectCut& cut;
    uint32_t vertexBase;
    uint32_t indexBase;
    CoarseGeometry& g;

    uint32_t index(uint32_t k) const { return cut.index(mesh.indices, k); }
    const MeshVertex& vertex(uint32_t k) const { return mesh.vertices[index(k)]; }
    uint32_t nextIndex() const { return indexBase + uint32_t(g.indices.size()); }

    uint32_t addVertex(const MeshVertex& like, glm::vec3 pos, glm::vec3 normal, SurfaceClass surface) {
        MeshVertex v = like;
        v.pos = pos;
        v.normal = normal;
        v.surface = surface;
        g.vertices.push_back(v);
        return vertexBase + uint32_t(g.vertices.size() - 1);
    }
    // A triangle of new vertices, wound counter-clockwise about its normal.
    void addTriangle(const MeshVertex& like, glm::vec3 a, glm::vec3 b, glm::vec3 c, SurfaceClass surface) {
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (glm::vec3 p : {a, b, c}) g.indices.push_back(addVertex(like, p, n, surface));
    }

    float lowestZ(uint32_t first, uint32_t count) const {
        float z = std::numeric_limits<float>::max();
        for (uint32_t k = first; k < first + count; ++k) z = std::min(z, vertex(k).pos.z);
        return z;
    }

    CoarseRange trees(uint32_t first, uint32_t count);
    CoarseRange box(uint32_t first, uint32_t count);
    CoarseRange withoutBottom(uint32_t first, uint32_t count, float ground);
};

// Per tree (city::kTreeIndices consecutive indices, the crown's 60 first):
// an octahedron in the crown's bounds.
CoarseRange Builder::trees(uint32_t first, uint32_t count) {
    const uint32_t start = nextIndex();
    constexpr uint32_t kCrownIndices = 60;
    for (uint32_t t = first; t + city::kTreeIndices <= first + count; t += uint32_t(city::kTreeIndices)) {
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (uint32_t k = t; k < t + kCrownIndices; ++k) {
            lo = glm::min(lo, vertex(k).pos);
            hi = glm::max(hi, vertex(k).pos);
        }
        const glm::vec3 c = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
        const glm::vec3 top(c.x, c.y, hi.z), bottom(c.x, c.y, lo.z);
        const std::array<glm::vec3, 4> ring = {c + glm::vec3(half.x, 0, 0), c + glm::vec3(0, half.y, 0),
                                               c - glm::vec3(half.x, 0, 0), c - glm::vec3(0, half.y, 0)};
        const MeshVertex& like = vertex(t);
        for (int k = 0; k < 4; ++k) {
            const glm::vec3 a = ring[size_t(k)], b = ring[size_t((k + 1) % 4)];
            addTriangle(like, top, a, b, SurfaceClass::Tree);
            addTriangle(like, bottom, b, a, SurfaceClass::Tree);
        }
    }
    return {start, nextIndex() - start};
}

// The bottom face's outline extruded to the eave, capped there; {0, 0}
// when the object has no bottom face or no roof above its eave.
CoarseRange Builder::box(uint32_t first, uint32_t count) {
    std::vector<std::array<uint32_t, 3>> bottom;
    float ground = std::numeric_limits<float>::max(), eave = std::numeric_limits<float>::max();
    float top = -std::numeric_limits<float>::max();
    const MeshVertex* wall = nullptr;
    for (uint32_t k = first; k + 2 < first + count; k += 3) {
        const MeshVertex& v = vertex(k);
        if (v.surface == SurfaceClass::Ground) bottom.push_back({index(k), index(k + 1), index(k + 2)});
        if (v.surface == SurfaceClass::Wall && !wall) wall = &v;
        for (uint32_t c = 0; c < 3; ++c) {
            const MeshVertex& w = vertex(k + c);
            ground = std::min(ground, w.pos.z);
            top = std::max(top, w.pos.z);
            if (w.surface == SurfaceClass::Roof) eave = std::min(eave, w.pos.z);
        }
    }
    if (bottom.empty() || !wall || eave > top || top <= eave + kGroundSlack || eave <= ground) return {};
    // The outline: bottom-face edges used by one triangle, with the triangle's third corner.
    std::map<std::pair<uint32_t, uint32_t>, std::pair<int, uint32_t>> edges;
    for (const auto& t : bottom)
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = t[size_t(e)], b = t[size_t((e + 1) % 3)];
            auto& slot = edges[{std::min(a, b), std::max(a, b)}];
            slot = {slot.first + 1, t[size_t((e + 2) % 3)]};
        }
    const uint32_t outline = uint32_t(std::count_if(edges.begin(), edges.end(), [](const auto& e) { return e.second.first == 1; }));
    if (2 * outline + bottom.size() >= count / 3 - bottom.size()) return {};  // no cheaper than dropping the bottom
    const uint32_t start = nextIndex();
    const glm::vec3 up(0.0f, 0.0f, 1.0f);
    for (const auto& [key, use] : edges) {
        if (use.first != 1) continue;
        glm::vec3 a = mesh.vertices[key.first].pos, b = mesh.vertices[key.second].pos;
        const glm::vec3 inner = mesh.vertices[use.second].pos;
        // Counter-clockwise from outside: the outward side on the right of a -> b.
        if (glm::dot(glm::cross(b - a, up), inner - a) > 0.0f) std::swap(a, b);
        const glm::vec3 a0(a.x, a.y, ground), b0(b.x, b.y, ground), a1(a.x, a.y, eave), b1(b.x, b.y, eave);
        const glm::vec3 n = glm::normalize(glm::cross(b0 - a0, up));
        const uint32_t v0 = addVertex(*wall, a0, n, SurfaceClass::Wall), v1 = addVertex(*wall, b0, n, SurfaceClass::Wall);
        const uint32_t v2 = addVertex(*wall, b1, n, SurfaceClass::Wall), v3 = addVertex(*wall, a1, n, SurfaceClass::Wall);
        g.indices.insert(g.indices.end(), {v0, v1, v2, v0, v2, v3});
    }
    // The cap: the bottom face at the eave, turned up, its corners shared (one face polygon).
    const MeshVertex* roofLike = wall;
    std::map<uint32_t, uint32_t> cap;
    for (const auto& t : bottom) {
        std::array<uint32_t, 3> v{};
        for (size_t c = 0; c < 3; ++c) {
            auto [it, fresh] = cap.try_emplace(t[c], 0u);
            if (fresh) {
                const glm::vec3 p = mesh.vertices[t[c]].pos;
                it->second = addVertex(*roofLike, glm::vec3(p.x, p.y, eave), up, SurfaceClass::Roof);
            }
            v[c] = it->second;
        }
        g.indices.insert(g.indices.end(), {v[0], v[2], v[1]});  // the bottom's winding reversed
    }
    return {start, nextIndex() - start};
}

// The range's triangles less those facing down at `ground`; the full range
// when there are none.
CoarseRange Builder::withoutBottom(uint32_t first, uint32_t count, float ground) {
    auto hidden = [&](uint32_t k) {
        const glm::vec3 a = vertex(k).pos, b = vertex(k + 1).pos, c = vertex(k + 2).pos;
        if (std::max({a.z, b.z, c.z}) > ground + kGroundSlack) return false;
        const glm::vec3 n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        return len > 0.0f && n.z / len < kDownNormalZ;
    };
    bool any = false;
    for (uint32_t k = first; k + 2 < first + count && !any; k += 3) any = hidden(k);
    if (!any) return {first, count};
    const uint32_t start = nextIndex();
    for (uint32_t k = first; k + 2 < first + count; k += 3)
        if (!hidden(k)) g.indices.insert(g.indices.end(), {index(k), index(k + 1), index(k + 2)});
    return {start, nextIndex() - start};
}

}  // namespace

CoarseGeometry coarseGeometry(const city::CityMesh& mesh, const ObjectCut& cut) {
    CoarseGeometry g;
    Builder b{mesh, cut, uint32_t(mesh.vertices.size()), uint32_t(mesh.indices.size()), g};
    const auto objects = uint32_t(mesh.buildings.size());
    g.ranges.resize(objects + cut.parts.size());
    std::vector<float> ground(objects, 0.0f);
    for (uint32_t i = 0; i < objects; ++i) {
        const city::BuildingRange& r = mesh.buildings[i];
        ground[i] = b.lowestZ(r.firstIndex, r.indexCount);
        CoarseRange c{r.firstIndex, r.indexCount};
        if (cut.isSplit(i) || r.indexCount == 0) {
            // drawn by its parts (or nothing to draw)
        } else if (r.trees) {
            c = b.trees(r.firstIndex, r.indexCount);
        } else {
            c = r.generalized ? CoarseRange{} : b.box(r.firstIndex, r.indexCount);
            if (c.indexCount == 0) c = b.withoutBottom(r.firstIndex, r.indexCount, ground[i]);
        }
        g.ranges[i] = c;
    }
    for (size_t p = 0; p < cut.parts.size(); ++p) {
        const ObjectPart& part = cut.parts[p];
        g.ranges[objects + p] = b.withoutBottom(part.firstIndex, part.indexCount, ground[part.object]);
    }
    return g;
}

std::vector<WallVertex> coarseWallCoordinates(const CoarseGeometry& g, uint32_t vertexBase) {
    city::CityMesh walls;
    walls.vertices = g.vertices;
    for (size_t k = 0; k + 2 < g.indices.size(); k += 3) {
        const uint32_t a = g.indices[k], b = g.indices[k + 1], c = g.indices[k + 2];
        if (a < vertexBase || b < vertexBase || c < vertexBase) continue;  // the scene's own vertices
        walls.indices.insert(walls.indices.end(), {a - vertexBase, b - vertexBase, c - vertexBase});
    }
    return wallCoordinates(walls);
}

void setGeometryLod(gpu::CullUniforms& u, const GeometryLodStyle& g) {
    u.coarseBelowPx = g.coarseBelowPx;
    u.generalizeBelowPx = g.generalizeBelowPx;
}

}  // namespace vedute::render
