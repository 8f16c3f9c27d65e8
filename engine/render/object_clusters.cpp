#include "render/object_clusters.hpp"

#include "city/mesh.hpp"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <limits>
#include <numeric>

namespace vedute::render {

namespace {

// A triangle (id < triangles) or an edge (id - triangles) of one object, at
// its centroid or midpoint.
struct Item {
    glm::vec3 at;
    uint32_t id;
};

struct Splitter {
    ClusterLimits limits;
    uint32_t triangles;  // ids below this are triangles
    std::vector<std::span<Item>> leaves;

    void split(std::span<Item> items) {
        const auto tris = uint32_t(std::count_if(items.begin(), items.end(), [&](const Item& i) { return i.id < triangles; }));
        const auto edges = uint32_t(items.size()) - tris;
        if ((tris <= limits.maxTriangles && edges <= limits.maxEdges) || items.size() < 2) {
            leaves.push_back(items);
            return;
        }
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (const Item& i : items) {
            lo = glm::min(lo, i.at);
            hi = glm::max(hi, i.at);
        }
        const glm::vec3 size = hi - lo;
        const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
        // A total order (position, then id): the same input cuts the same way.
        const auto before = [axis](const Item& a, const Item& b) {
            return a.at[axis] != b.at[axis] ? a.at[axis] < b.at[axis] : a.id < b.id;
        };
        if (tris < 2) {  // edges only (or one triangle): their median
            const size_t mid = items.size() / 2;
            std::nth_element(items.begin(), items.begin() + std::ptrdiff_t(mid), items.end(), before);
            split(items.first(mid));
            split(items.subspan(mid));
            return;
        }
        // The triangles' median, and each edge on its side of it: every part
        // keeps triangles, so its edges cast ground shadows (the shadow pass
        // takes casters from drawn faces).
        const auto edgesBegin = std::partition(items.begin(), items.end(), [&](const Item& i) { return i.id < triangles; });
        const auto triMid = items.begin() + std::ptrdiff_t(tris / 2);
        std::nth_element(items.begin(), triMid, edgesBegin, before);
        const Item pivot = *triMid;
        const auto edgesRight = std::partition(edgesBegin, items.end(), [&](const Item& e) { return before(e, pivot); });
        // [left triangles | right triangles | left edges | right edges] -> [left | right]
        const auto rightBegin = std::rotate(triMid, edgesBegin, edgesRight);
        const auto left = size_t(rightBegin - items.begin());
        split(items.first(left));
        split(items.subspan(left));
    }
};

bool cuttable(const city::BuildingRange& r, ClusterLimits limits) {
    if (r.trees || r.generalized) return false;
    return r.indexCount / 3 > limits.maxTriangles || r.edgeCount > limits.maxEdges;
}

// Cuts object `b`: writes its ranges of `indices` and `edgeOrder` in part
// order and appends its parts.
void cutObject(const city::CityMesh& mesh, uint32_t b, ClusterLimits limits, ObjectCut& cut) {
    const city::BuildingRange& r = mesh.buildings[b];
    const uint32_t triangles = r.indexCount / 3;
    std::vector<Item> items;
    items.reserve(triangles + r.edgeCount);
    for (uint32_t t = 0; t < triangles; ++t) {
        const uint32_t* k = &mesh.indices[r.firstIndex + 3 * t];
        const glm::vec3 c = mesh.vertices[k[0]].pos + mesh.vertices[k[1]].pos + mesh.vertices[k[2]].pos;
        items.push_back({c / 3.0f, t});
    }
    for (uint32_t e = 0; e < r.edgeCount; ++e) {
        const city::MeshEdge& m = mesh.edges[r.firstEdge + e];
        items.push_back({0.5f * (m.p0 + m.p1), triangles + e});
    }
    Splitter s{limits, triangles, {}};
    s.split(items);
    uint32_t nextIndex = r.firstIndex, nextEdge = r.firstEdge;
    for (std::span<Item> leaf : s.leaves) {
        // Within a part, the file's own order (vertex locality, stroke order).
        std::sort(leaf.begin(), leaf.end(), [](const Item& a, const Item& c) { return a.id < c.id; });
        ObjectPart p{b, nextIndex, 0, nextEdge, 0};
        for (const Item& i : leaf) {
            if (i.id < triangles) {
                for (uint32_t c = 0; c < 3; ++c) cut.indices[nextIndex++] = mesh.indices[r.firstIndex + 3 * i.id + c];
            } else {
                cut.edgeOrder[nextEdge++] = r.firstEdge + (i.id - triangles);
            }
        }
        p.indexCount = nextIndex - p.firstIndex;
        p.edgeCount = nextEdge - p.firstEdge;
        cut.parts.push_back(p);
    }
}

}  // namespace

ObjectCut cutObjects(const city::CityMesh& mesh, ClusterLimits limits) {
    limits.maxTriangles = std::max(limits.maxTriangles, 1u);
    limits.maxEdges = std::max(limits.maxEdges, 1u);
    ObjectCut cut;
    const auto n = uint32_t(mesh.buildings.size());
    for (uint32_t b = 0; b < n; ++b) {
        if (!cuttable(mesh.buildings[b], limits)) continue;
        if (cut.split.empty()) {
            cut.split.assign(n, 0);
            cut.indices = mesh.indices;
            cut.edgeOrder.resize(mesh.edges.size());
            std::iota(cut.edgeOrder.begin(), cut.edgeOrder.end(), 0u);
        }
        cut.split[b] = 1;
        cutObject(mesh, b, limits, cut);
    }
    return cut;
}

}  // namespace vedute::render
