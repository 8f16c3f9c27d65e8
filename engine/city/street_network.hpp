// Faces of a planar street graph: the land enclosed by streets. Patches are
// these faces (the dual of the street network), so they follow whatever
// network is built, not grid indices.
#pragma once

#include "city/city.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vedute::city {

// Bounded faces in compressed form. Face f is nodes[offsets[f] .. offsets[f+1])
// counter-clockwise; edges[k] is the street from nodes[k] to the face's next
// node (so the two arrays run in step).
struct FaceSet {
    std::vector<uint32_t> offsets{0};
    std::vector<uint32_t> nodes;
    std::vector<uint32_t> edges;

    size_t size() const { return offsets.size() - 1; }
    std::span<const uint32_t> faceNodes(size_t f) const {
        return {nodes.data() + offsets[f], offsets[f + 1] - offsets[f]};
    }
    std::span<const uint32_t> faceEdges(size_t f) const {
        return {edges.data() + offsets[f], offsets[f + 1] - offsets[f]};
    }
};

// Walks the half-edge structure of the graph (at each node the next edge of
// a face is the one following the reverse edge clockwise) and keeps the faces
// with positive area; the outer face, which comes out clockwise, is dropped.
// Edges must not cross (the graph is planar as drawn); nodes without edges are
// ignored.
FaceSet extractFaces(std::span<const StreetNode> nodes, std::span<const StreetEdge> edges);

}  // namespace vedute::city
