#include "models/tileset_ground.hpp"

#include <glm/common.hpp>

#include <unordered_map>

namespace vedute::models::tileset_export {

namespace {

// A block's surface as city::meshGround lays it (under its buildings).
bool isBlockGround(city::SurfaceClass c) { return c == city::SurfaceClass::Block; }

struct Triangle {
    Box box;
    glm::vec2 centre{0.0f};
};

// The leaf whose square holds the triangle's centre (as objects are
// placed; with `fit`, the whole triangle), the boxes on the way grown to
// hold it; false: none there.
bool place(Node& n, uint32_t t, const Triangle& tri, glm::vec2 lo, float side, bool fit) {
    if (n.children.empty()) {
        const glm::vec2 hi = lo + glm::vec2(side);
        if (fit && !(tri.box.lo.x >= lo.x && tri.box.lo.y >= lo.y && tri.box.hi.x <= hi.x && tri.box.hi.y <= hi.y))
            return false;
        n.ground.push_back(t);
        n.bounds.grow(tri.box);
        return true;
    }
    const float half = 0.5f * side;
    const uint32_t qx = tri.centre.x >= lo.x + half ? 1 : 0, qy = tri.centre.y >= lo.y + half ? 1 : 0;
    for (Node& c : n.children)
        if (c.x == 2 * n.x + qx && c.y == 2 * n.y + qy) {
            if (!place(c, t, tri, lo + glm::vec2(float(qx), float(qy)) * half, half, fit)) return false;
            n.bounds.grow(tri.box);
            return true;
        }
    return false;  // an empty quadrant: no leaf there
}

}  // namespace

std::vector<uint32_t> cutGround(const city::CityMesh& ground, Node& root, glm::vec2 lo, float side, bool fit) {
    std::vector<uint32_t> rootTriangles;
    for (uint32_t t = 0; t < ground.groundIndexCount / 3; ++t) {
        const uint32_t* v = &ground.indices[ground.groundFirstIndex + 3 * t];
        Triangle tri;
        for (int k = 0; k < 3; ++k) tri.box.grow(ground.vertices[v[k]].pos);
        tri.centre = glm::vec2(tri.box.centre());
        const bool block = isBlockGround(ground.vertices[v[0]].surface);
        const bool inSquare = tri.centre.x >= lo.x && tri.centre.y >= lo.y && tri.centre.x < lo.x + side &&
                              tri.centre.y < lo.y + side;
        if (!block || !inSquare || !place(root, t, tri, lo, side, fit)) rootTriangles.push_back(t);
    }
    return rootTriangles;
}

void appendGround(const city::CityMesh& ground, const std::vector<uint32_t>& triangles, city::CityMesh& out) {
    const bool first = out.vertices.empty();
    out.groundFirstIndex = uint32_t(out.indices.size());
    std::unordered_map<uint32_t, uint32_t> remap;
    for (uint32_t t : triangles)
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = ground.indices[ground.groundFirstIndex + 3 * t + uint32_t(k)];
            auto [it, fresh] = remap.try_emplace(v, uint32_t(out.vertices.size()));
            if (fresh) {
                city::MeshVertex mv = ground.vertices[v];
                mv.building = city::kNoBuilding;
                if (first && out.vertices.empty()) out.boundsMin = out.boundsMax = mv.pos;
                out.boundsMin = glm::min(out.boundsMin, mv.pos);
                out.boundsMax = glm::max(out.boundsMax, mv.pos);
                out.vertices.push_back(mv);
            }
            out.indices.push_back(it->second);
        }
    out.groundIndexCount = uint32_t(out.indices.size()) - out.groundFirstIndex;
}

}  // namespace vedute::models::tileset_export
