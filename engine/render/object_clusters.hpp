// Clusters as the unit of culling (issue 14): at scene build, every object
// larger than a cluster (a model's street block, or a whole city in one
// mesh) is cut into spatially coherent parts of bounded size, whatever the
// file's mesh structure. Each part becomes a record of its own in the object
// buffer (OBJECT_FLAG_PART, GpuObject::identity = its object), culled and
// LOD'd on its own; the object's own record (OBJECT_FLAG_SPLIT) keeps its
// identity (picking, selection, floors, height scaling) but is never drawn.
//
// The cut only reorders each split object's triangles and edges inside the
// object's own ranges, so every other range stays where it was, and edge
// seeds are taken before the reorder (the jitter does not change).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace vedute::city { struct CityMesh; }

namespace vedute::render {

// Largest part: a few dozen triangles and edges, a few buildings (synthetic buildings, trees
// and prisms stay whole; tree groups are never cut: their edges come in
// fixed runs per tree that the shadow pass reads).
struct ClusterLimits {
    uint32_t maxTriangles = 32;
    uint32_t maxEdges = 32;
};

// One part of a split object: ranges in the scene's index and edge buffers.
struct ObjectPart {
    uint32_t object = 0;  // CityMesh::buildings index
    uint32_t firstIndex = 0, indexCount = 0;
    uint32_t firstEdge = 0, edgeCount = 0;
};

// The GPU scene's order of faces and edges.
struct ObjectCut {
    std::vector<uint32_t> indices;    // the index buffer; empty: CityMesh::indices unchanged
    std::vector<uint32_t> edgeOrder;  // edge k of the edge buffer is CityMesh::edges[edgeOrder[k]]; empty: unchanged
    std::vector<ObjectPart> parts;    // every split object's parts, object by object, in space order
    std::vector<uint8_t> split;       // per object, 1 when it was cut (empty: none was)

    bool isSplit(uint32_t object) const { return object < split.size() && split[object] != 0; }
    // Index k of the scene's index buffer, edge k of its edge buffer.
    uint32_t index(const std::vector<uint32_t>& meshIndices, uint32_t k) const {
        return indices.empty() ? meshIndices[k] : indices[k];
    }
    uint32_t edge(uint32_t k) const { return edgeOrder.empty() ? k : edgeOrder[k]; }
};

// Cuts each object above the limits by recursive splits along the longest
// axis of its items' centroids, at the median triangle, each edge (by its
// midpoint) going to its side, until every part is within both limits.
// Every part of an object with triangles has some (its edges' ground
// shadows come with its drawn faces), unless one triangle meets more edges
// than the limit.
ObjectCut cutObjects(const city::CityMesh& mesh, ClusterLimits limits = {});

}  // namespace vedute::render
