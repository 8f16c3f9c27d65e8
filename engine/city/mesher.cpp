// Building and ground meshes. Every face polygon gets its own vertices (flat
// shading) and is triangulated counter-clockwise seen from outside; corner
// positions are computed once per building and shared by all faces, so after
// welding by position the solid is closed with no T-junctions.
// The synthetic city sets no colour hints (MeshVertex::hint 0: palette only).
#include "city/mesh.hpp"

#include "city/geometry.hpp"
#include "city/mesh_emitter.hpp"
#include "city/roof_shape.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

namespace vedute::city {
namespace {

constexpr float kCurbHeight = 0.15f;   // street surface below the blocks, m
constexpr float kStreetMargin = 40.0f;  // street plane beyond the city bounds, m
constexpr glm::vec3 kUp{0.0f, 0.0f, 1.0f};
constexpr glm::vec3 kDown{0.0f, 0.0f, -1.0f};
using detail::Emitter;

struct MeshSize {
    size_t vertices = 0, indices = 0, edges = 0;
};

// Exactly what meshBuilding appends for b (used to reserve up front).
MeshSize buildingMeshSize(const Building& b) {
    const size_t n = b.footprint.count;
    if (n < 3) return {};
    switch (effectiveRoof(b)) {
        case RoofStyle::Flat: return {6 * n, 6 * n + 6 * (n - 2), 3 * n};
        case RoofStyle::Gable: return {30, 48, 15};
        case RoofStyle::Hip: return {34, 48, 17};
        case RoofStyle::Pyramid: return {32, 42, 16};
    }
    return {};
}

// The footprint as a 2D ring and its corners at the foot and the eave.
struct Corners {
    int n = 0;
    std::array<glm::vec2, kMaxFootprint> ring;
    std::array<glm::vec3, kMaxFootprint> foot, eave;
    std::array<glm::vec3, kMaxFootprint> wallNormal;  // of the wall from corner i to i + 1
};

Corners cornersOf(const Building& b) {
    Corners c;
    c.n = b.footprint.count;
    for (int i = 0; i < c.n; ++i) {
        c.ring[i] = b.footprint[i];
        c.foot[i] = glm::vec3(b.footprint[i], 0.0f);
        c.eave[i] = glm::vec3(b.footprint[i], b.height);
    }
    for (int i = 0; i < c.n; ++i) {
        const glm::vec2 d = c.ring[(i + 1) % c.n] - c.ring[i];
        const float len = glm::length(d);
        // Outward for a counter-clockwise footprint: the right of each edge.
        c.wallNormal[i] = len > 0.0f ? glm::vec3(d.y / len, -d.x / len, 0.0f) : kUp;
    }
    return c;
}

// A flat face over the footprint ring at the given corners: one polygon,
// triangulated by ear clipping when it is not convex (L-shapes).
void footprintFace(Emitter& e, const Corners& c, const std::array<glm::vec3, kMaxFootprint>& pts, glm::vec3 normal,
                   SurfaceClass cls, bool facingDown) {
    const std::span<const glm::vec2> ring(c.ring.data(), static_cast<size_t>(c.n));
    const uint32_t base = e.vertices(std::span<const glm::vec3>(pts.data(), ring.size()), normal, cls);
    const size_t first = e.out.indices.size();
    if (isConvex(ring))
        e.fan(base, ring.size());
    else
        triangulate(ring, e.out.indices, base);
    if (facingDown)
        for (size_t t = first; t + 2 < e.out.indices.size(); t += 3) std::swap(e.out.indices[t + 1], e.out.indices[t + 2]);
}

void flatBuilding(Emitter& e, const Corners& c) {
    for (int i = 0; i < c.n; ++i) {
        const int j = (i + 1) % c.n;
        e.fan(e.vertices({c.foot[i], c.foot[j], c.eave[j], c.eave[i]}, c.wallNormal[i], SurfaceClass::Wall), 4);
    }
    footprintFace(e, c, c.eave, kUp, SurfaceClass::Roof, false);
    for (int i = 0; i < c.n; ++i)
        e.edge(c.eave[i], c.eave[(i + 1) % c.n], c.wallNormal[i], kUp, EdgeClass::RoofOutline);
}

// Sloped roofs on a rectangle q0..q3 (q0 -> q1 along the ridge).
void slopedBuilding(Emitter& e, const Corners& c, const Building& b, RoofStyle style) {
    const RoofFrame frame = roofFrame(b);
    std::array<int, 4> k;
    for (int i = 0; i < 4; ++i) k[i] = (frame.first + i) % 4;
    const glm::vec3 B0 = c.foot[k[0]], B1 = c.foot[k[1]], B2 = c.foot[k[2]], B3 = c.foot[k[3]];
    const glm::vec3 T0 = c.eave[k[0]], T1 = c.eave[k[1]], T2 = c.eave[k[2]], T3 = c.eave[k[3]];
    const glm::vec3 W0 = c.wallNormal[k[0]], W1 = c.wallNormal[k[1]], W2 = c.wallNormal[k[2]], W3 = c.wallNormal[k[3]];
    const float top = b.height + roofRise(b);
    auto atTop = [top](glm::vec3 p) { return glm::vec3(p.x, p.y, top); };

    if (style == RoofStyle::Gable) {
        const glm::vec3 mA = atTop(0.5f * (T3 + T0)), mB = atTop(0.5f * (T1 + T2));
        e.fan(e.vertices({B0, B1, T1, T0}, W0, SurfaceClass::Wall), 4);
        e.fan(e.vertices({B1, B2, T2, mB, T1}, W1, SurfaceClass::Wall), 5);  // gable end: one pentagon
        e.fan(e.vertices({B2, B3, T3, T2}, W2, SurfaceClass::Wall), 4);
        e.fan(e.vertices({B3, B0, T0, mA, T3}, W3, SurfaceClass::Wall), 5);
        const glm::vec3 front = e.convex({T0, T1, mB, mA}, SurfaceClass::Roof);
        const glm::vec3 back = e.convex({T2, T3, mA, mB}, SurfaceClass::Roof);
        e.edge(T0, T1, W0, front, EdgeClass::Eave);
        e.edge(T2, T3, W2, back, EdgeClass::Eave);
        e.edge(mA, mB, front, back, EdgeClass::Ridge);
        e.edge(T1, mB, W1, front, EdgeClass::Rake);
        e.edge(mB, T2, W1, back, EdgeClass::Rake);
        e.edge(T3, mA, W3, back, EdgeClass::Rake);
        e.edge(mA, T0, W3, front, EdgeClass::Rake);
        return;
    }

    e.fan(e.vertices({B0, B1, T1, T0}, W0, SurfaceClass::Wall), 4);
    e.fan(e.vertices({B1, B2, T2, T1}, W1, SurfaceClass::Wall), 4);
    e.fan(e.vertices({B2, B3, T3, T2}, W2, SurfaceClass::Wall), 4);
    e.fan(e.vertices({B3, B0, T0, T3}, W3, SurfaceClass::Wall), 4);

    if (style == RoofStyle::Hip) {
        // The ridge stops half the span short of each end, so all four
        // planes share the pitch.
        const glm::vec3 along = (T1 - T0) / frame.length;
        const float inset = 0.5f * frame.span;
        const glm::vec3 rA = atTop(0.5f * (T3 + T0) + along * inset);
        const glm::vec3 rB = atTop(0.5f * (T1 + T2) - along * inset);
        const glm::vec3 front = e.convex({T0, T1, rB, rA}, SurfaceClass::Roof);
        const glm::vec3 right = e.convex({T1, T2, rB}, SurfaceClass::Roof);
        const glm::vec3 back = e.convex({T2, T3, rA, rB}, SurfaceClass::Roof);
        const glm::vec3 left = e.convex({T3, T0, rA}, SurfaceClass::Roof);
        e.edge(T0, T1, W0, front, EdgeClass::Eave);
        e.edge(T1, T2, W1, right, EdgeClass::Eave);
        e.edge(T2, T3, W2, back, EdgeClass::Eave);
        e.edge(T3, T0, W3, left, EdgeClass::Eave);
        e.edge(rA, rB, front, back, EdgeClass::Ridge);
        e.edge(T0, rA, left, front, EdgeClass::Hip);
        e.edge(T1, rB, front, right, EdgeClass::Hip);
        e.edge(T2, rB, right, back, EdgeClass::Hip);
        e.edge(T3, rA, back, left, EdgeClass::Hip);
        return;
    }

    // Pyramid: four triangles to an apex over the centre.
    const glm::vec3 apex = atTop(0.25f * (T0 + T1 + T2 + T3));
    const std::array<glm::vec3, 4> T{T0, T1, T2, T3}, W{W0, W1, W2, W3};
    std::array<glm::vec3, 4> face;
    for (int i = 0; i < 4; ++i) face[i] = e.convex({T[i], T[(i + 1) % 4], apex}, SurfaceClass::Roof);
    for (int i = 0; i < 4; ++i) e.edge(T[i], T[(i + 1) % 4], W[i], face[i], EdgeClass::Eave);
    for (int i = 0; i < 4; ++i) e.edge(T[i], apex, face[(i + 3) % 4], face[i], EdgeClass::Hip);
}

void extendBounds(CityMesh& m, size_t firstVertex) {
    if (firstVertex >= m.vertices.size()) return;
    if (firstVertex == 0) m.boundsMin = m.boundsMax = m.vertices[0].pos;
    for (size_t i = firstVertex; i < m.vertices.size(); ++i) {
        m.boundsMin = glm::min(m.boundsMin, m.vertices[i].pos);
        m.boundsMax = glm::max(m.boundsMax, m.vertices[i].pos);
    }
}

SurfaceClass groundClass(PatchKind k) {
    switch (k) {
        case PatchKind::Park: return SurfaceClass::Park;
        case PatchKind::Square: return SurfaceClass::Square;
        case PatchKind::Block: break;
    }
    return SurfaceClass::Block;
}

}  // namespace

// The street plane under the whole city, then each patch's block on top.
void meshGround(const City& c, CityMesh& m) {
    const size_t firstVertex = m.vertices.size();
    m.groundFirstIndex = static_cast<uint32_t>(m.indices.size());
    Emitter e{m, kNoBuilding, false};
    const glm::vec2 lo = c.bounds.min - glm::vec2(kStreetMargin), hi = c.bounds.max + glm::vec2(kStreetMargin);
    e.fan(e.vertices({glm::vec3(lo.x, lo.y, -kCurbHeight), glm::vec3(hi.x, lo.y, -kCurbHeight),
                      glm::vec3(hi.x, hi.y, -kCurbHeight), glm::vec3(lo.x, hi.y, -kCurbHeight)},
                     kUp, SurfaceClass::Street),
          4);
    for (const Patch& p : c.patches) {
        if (p.block.size() < 3) continue;
        const auto base = static_cast<uint32_t>(m.vertices.size());
        for (glm::vec2 v : p.block) m.vertices.push_back({glm::vec3(v, 0.0f), kUp, groundClass(p.kind), false, kNoBuilding});
        triangulate(p.block, m.indices, base);
    }
    m.groundIndexCount = static_cast<uint32_t>(m.indices.size()) - m.groundFirstIndex;
    extendBounds(m, firstVertex);
}

float patchPrismHeight(const City& c, const Patch& patch) {
    double sum = 0.0;
    for (uint32_t b = patch.firstBuilding; b < patch.firstBuilding + patch.buildingCount; ++b)
        sum += c.buildings[b].height + 0.5 * roofRise(c.buildings[b]);
    return patch.buildingCount ? float(sum / patch.buildingCount) : 0.0f;
}

const char* surfaceClassName(SurfaceClass c) {
    switch (c) {
        case SurfaceClass::Wall: return "wall";
        case SurfaceClass::Roof: return "roof";
        case SurfaceClass::Ground: return "ground";
        case SurfaceClass::Street: return "street";
        case SurfaceClass::Block: return "block";
        case SurfaceClass::Park: return "park";
        case SurfaceClass::Square: return "square";
        case SurfaceClass::Window: return "window";
        case SurfaceClass::Door: return "door";
        case SurfaceClass::Tree: return "tree";
    }
    return "unknown";
}

const char* edgeClassName(EdgeClass c) {
    switch (c) {
        case EdgeClass::GroundOutline: return "ground-outline";
        case EdgeClass::VerticalCorner: return "vertical-corner";
        case EdgeClass::Eave: return "eave";
        case EdgeClass::Ridge: return "ridge";
        case EdgeClass::Hip: return "hip";
        case EdgeClass::Rake: return "rake";
        case EdgeClass::RoofOutline: return "roof-outline";
        case EdgeClass::Crease: return "crease";
        case EdgeClass::Smooth: return "smooth";
        case EdgeClass::Boundary: return "boundary";
    }
    return "unknown";
}

float edgeImportance(EdgeClass c) {
    switch (c) {
        case EdgeClass::RoofOutline: return 1.0f;
        case EdgeClass::Ridge: return 1.0f;
        case EdgeClass::Eave: return 0.9f;
        case EdgeClass::VerticalCorner: return 0.8f;
        case EdgeClass::Rake: return 0.8f;
        case EdgeClass::Hip: return 0.7f;
        case EdgeClass::GroundOutline: return 0.6f;
        case EdgeClass::Boundary: return 0.9f;
        case EdgeClass::Crease: return 0.8f;
        case EdgeClass::Smooth: return 0.5f;
    }
    return 0.0f;
}

void meshBuilding(const Building& b, uint32_t buildingIndex, CityMesh& out) {
    BuildingRange range;
    range.firstIndex = static_cast<uint32_t>(out.indices.size());
    range.firstEdge = static_cast<uint32_t>(out.edges.size());
    range.floorHeight = b.floorHeight;
    const size_t firstVertex = out.vertices.size();
    if (b.footprint.count >= 3) {
        Emitter e{out, buildingIndex, b.landmark};
        const Corners c = cornersOf(b);
        const RoofStyle style = effectiveRoof(b);
        if (style == RoofStyle::Flat)
            flatBuilding(e, c);
        else
            slopedBuilding(e, c, b, style);
        footprintFace(e, c, c.foot, kDown, SurfaceClass::Ground, true);
        for (int i = 0; i < c.n; ++i) {
            const int j = (i + 1) % c.n;
            e.edge(c.foot[i], c.foot[j], c.wallNormal[i], kDown, EdgeClass::GroundOutline);
            e.edge(c.foot[j], c.eave[j], c.wallNormal[i], c.wallNormal[j], EdgeClass::VerticalCorner);
        }
    }
    range.indexCount = static_cast<uint32_t>(out.indices.size()) - range.firstIndex;
    range.edgeCount = static_cast<uint32_t>(out.edges.size()) - range.firstEdge;
    out.buildings.push_back(range);
    extendBounds(out, firstVertex);
}

CityMesh meshCity(const City& c, const std::function<void(float)>& progress) {
    MeshSize total{4, 6, 0};
    for (const Patch& p : c.patches)
        if (p.block.size() >= 3) {
            total.vertices += p.block.size();
            total.indices += 3 * (p.block.size() - 2);
        }
    for (const Building& b : c.buildings) {
        const MeshSize s = buildingMeshSize(b);
        total.vertices += s.vertices;
        total.indices += s.indices;
        total.edges += s.edges;
    }
    total.vertices += kTreeVertices * c.trees.size();
    total.indices += kTreeIndices * c.trees.size();
    total.edges += kTreeEdges * c.trees.size();
    CityMesh m;
    m.vertices.reserve(total.vertices);
    m.indices.reserve(total.indices);
    m.edges.reserve(total.edges);
    m.buildings.reserve(c.buildings.size());
    meshGround(c, m);
    for (size_t i = 0; i < c.buildings.size(); ++i) {
        meshBuilding(c.buildings[i], static_cast<uint32_t>(i), m);
        m.buildings.back().patch = c.buildings[i].patch;
        if (progress && i % 1024 == 1023) progress(0.9f * float(i + 1) / float(c.buildings.size()));
    }
    for (size_t p = 0; p < c.patches.size(); ++p) {  // one object per patch with trees
        const Patch& patch = c.patches[p];
        if (patch.treeCount == 0) continue;
        meshTrees(std::span<const Tree>(c.trees).subspan(patch.firstTree, patch.treeCount),
                  static_cast<uint32_t>(m.buildings.size()), static_cast<uint32_t>(p), m);
    }
    m.patchCentres.resize(c.patches.size(), glm::vec3(0.0f));
    for (size_t p = 0; p < c.patches.size(); ++p) {
        const Patch& patch = c.patches[p];
        glm::vec2 centre(0.0f);
        for (glm::vec2 v : patch.block) centre += v;
        if (!patch.block.empty()) centre /= float(patch.block.size());
        m.patchCentres[p] = glm::vec3(centre, 0.0f);
        if (patch.buildingCount == 0 || patch.block.size() < 3) continue;
        meshPatchPrism(patch.block, patchPrismHeight(c, patch), static_cast<uint32_t>(m.buildings.size()),
                       static_cast<uint32_t>(p), m);
    }
    if (progress) progress(1.0f);
    return m;
}

void meshPatchPrism(const std::vector<glm::vec2>& block, float height, uint32_t objectIndex, uint32_t patch,
                    CityMesh& out) {
    BuildingRange range;
    range.firstIndex = static_cast<uint32_t>(out.indices.size());
    range.firstEdge = static_cast<uint32_t>(out.edges.size());
    range.patch = patch;
    range.generalized = true;
    Emitter e{out, objectIndex, false};
    const size_t n = block.size();
    std::vector<glm::vec3> top(n), bottom(n);
    for (size_t i = 0; i < n; ++i) {
        top[i] = glm::vec3(block[i], height);
        bottom[n - 1 - i] = glm::vec3(block[i], 0.0f);  // reversed: faces down
    }
    std::vector<glm::vec3> wallNormal(n);
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        const glm::vec2 d = block[j] - block[i];
        const float len = glm::length(d);
        wallNormal[i] = len > 0.0f ? glm::vec3(d.y / len, -d.x / len, 0.0f) : kUp;
        e.fan(e.vertices({glm::vec3(block[i], 0.0f), glm::vec3(block[j], 0.0f), top[j], top[i]}, wallNormal[i],
                         SurfaceClass::Wall),
              4);
    }
    e.fan(e.vertices(std::span<const glm::vec3>(top), kUp, SurfaceClass::Roof), n);
    e.fan(e.vertices(std::span<const glm::vec3>(bottom), kDown, SurfaceClass::Ground), n);
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n, h = (i + n - 1) % n;
        e.edge(glm::vec3(block[i], 0.0f), glm::vec3(block[j], 0.0f), wallNormal[i], kDown, EdgeClass::GroundOutline);
        e.edge(top[i], top[j], wallNormal[i], kUp, EdgeClass::RoofOutline);
        e.edge(glm::vec3(block[i], 0.0f), top[i], wallNormal[h], wallNormal[i], EdgeClass::VerticalCorner);
    }
    range.indexCount = static_cast<uint32_t>(out.indices.size()) - range.firstIndex;
    range.edgeCount = static_cast<uint32_t>(out.edges.size()) - range.firstEdge;
    for (uint32_t k = range.firstIndex; k < range.firstIndex + range.indexCount; ++k) {
        out.boundsMin = glm::min(out.boundsMin, out.vertices[out.indices[k]].pos);
        out.boundsMax = glm::max(out.boundsMax, out.vertices[out.indices[k]].pos);
    }
    out.buildings.push_back(range);
}

}  // namespace vedute::city
