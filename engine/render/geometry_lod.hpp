// Geometry LOD for the far field (issue 14): every drawn record of the
// object buffer gets a second, cheaper index range, built once at scene
// build, which the cull pass draws instead of its full range while the
// object is small on screen (cull_common.glsl faceRange(); CPU reference:
// cull_reference.hpp coarseFaces()).
//
// The cheaper forms, in record order in a region of their own after the
// scene's indices (their vertices after the scene's vertices):
//  - a building with a bottom face and a roof above its eave: its box, the
//    bottom face's outline extruded from the ground to the eave, with a flat
//    cap at the eave and no bottom face;
//  - any other record with faces (flat-roofed buildings, prisms, a model's
//    objects and parts): its own triangles without those facing down at
//    its object's ground (never seen from above the ground), no new vertices;
//  - a group of trees: per tree an octahedron in the crown's bounds (8
//    triangles instead of 26), no trunk.
// A record with no cheaper form uses its full range.
#pragma once

#include "city/mesh.hpp"
#include "render/object_clusters.hpp"
#include "render/style.hpp"
#include "render/wall_coordinates.hpp"
#include "shared_types.h"

#include <cstdint>
#include <vector>

namespace vedute::render {

struct CoarseRange {
    uint32_t firstIndex = 0, indexCount = 0;  // in the scene's index buffer
};

struct CoarseGeometry {
    // Appended to the scene's vertices (index mesh.vertices.size() + k).
    std::vector<city::MeshVertex> vertices;
    // Appended to the scene's indices (index buffer position
    // mesh.indices.size() + k); they name scene vertex indices.
    std::vector<uint32_t> indices;
    // Per record of objectRecords(mesh, cut): objects, then cut.parts.
    std::vector<CoarseRange> ranges;
};

// The coarse forms of every record of the scene cut by `cut`.
CoarseGeometry coarseGeometry(const city::CityMesh& mesh, const ObjectCut& cut);

// Window coordinates of the coarse vertices (the new walls' own), the
// tone pass's second vertex stream after the scene's; vertexBase: the
// scene's vertex count.
std::vector<WallVertex> coarseWallCoordinates(const CoarseGeometry& g, uint32_t vertexBase);

// Whether a style draws coarse forms at all (else a scene need not build them).
inline bool usesCoarseForms(const GeometryLodStyle& g) { return g.coarseBelowPx > 0.0f; }

// The style's geometry LOD thresholds into the cull uniforms.
void setGeometryLod(gpu::CullUniforms& u, const GeometryLodStyle& g);

}  // namespace vedute::render
