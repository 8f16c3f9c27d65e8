// Feature edges of any triangle mesh (paper: "polygonal shapes in general"):
// vertices welded by position, adjacency built, and every edge classified
// as a crease (dihedral angle above a threshold), a smooth edge (a
// silhouette candidate, decided per frame in the shader) or a boundary
// edge, each with the normals of its adjacent faces.
#pragma once

#include "city/mesh.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace vedute::city {

struct FeatureEdgeOptions {
    float creaseAngleDeg = 30.0f;  // dihedral angle above which an edge is a crease
    float weldTolerance = 0.0f;    // 0: 1e-5 of the mesh's bounding-box diagonal
    bool keepSmooth = true;        // emit smooth edges (for silhouettes)
};

// Appends the feature edges of triangles (positions, index triples) to out,
// for object `building`. Degenerate triangles are skipped.
void appendFeatureEdges(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                        uint32_t building, const FeatureEdgeOptions& opts, std::vector<MeshEdge>& out);

}  // namespace vedute::city
