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

// Edges a file names (glTF CESIUM_primitive_outline, EXT_mesh_primitive_edge_visibility):
// a hard edge is always drawn, a silhouette edge only where it is one.
enum class NamedEdgeKind : uint8_t { Hard, Silhouette };
struct NamedEdge {
    uint32_t a, b;  // indices into the positions
    NamedEdgeKind kind;
};
struct NamedEdges {
    std::vector<NamedEdge> edges;
    // Per triangle (of the index triples): 1 when the file names its edges,
    // so that its edges not named are not drawn; 0: its edges are guessed
    // from the crease angle as appendFeatureEdges does. Missing entries are 0.
    std::vector<uint8_t> fileDecided;
};

// Like appendFeatureEdges (the same welding and adjacency, both face
// normals), but the edges of file-decided triangles are exactly the named
// ones that are triangle edges: one adjacent face makes a Boundary, a hard
// edge a Crease whatever its dihedral angle, a silhouette edge Smooth
// (non-manifold ones Crease); an edge named twice is emitted once, hard
// winning. Returns how many named edges match no triangle edge (not
// emitted); `matched` (optional) gets 1 per named edge that matched.
size_t appendNamedEdges(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                        const NamedEdges& named, uint32_t building, const FeatureEdgeOptions& opts,
                        std::vector<MeshEdge>& out, std::vector<uint8_t>* matched = nullptr);

}  // namespace vedute::city
