// Normal cones of the culled records (issue 14: "back-facing clusters where
// a cluster's normals allow it"). A record's cone holds every face normal
// of it; where the cone is narrower than a half-space, an eye can lie where
// every face of the record turns away, and the record could be culled
// before the rasterizer does it face by face. This is the study that
// decides whether such a test pays for a given model (vedute-bench
// --cluster-cones); the cull pass has none (see BENCHMARKS.md).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace vedute::city { struct CityMesh; }

namespace vedute::render {

struct ObjectCut;

struct NormalCone {
    glm::vec3 axis{0.0f, 0.0f, 1.0f};  // unit mean of the face normals
    float halfAngle = 0.0f;            // radians: the widest normal from the axis (>= pi/2: never back-facing)
    glm::vec3 centre{0.0f};            // of the faces' bounding box
    float radius = 0.0f;               // half its diagonal
    uint32_t firstIndex = 0;           // its faces: in the scene's index order (ObjectCut::index)
    uint32_t triangles = 0;
};

// One cone per drawn record: every part of a split object, every other
// object with faces but the patch prisms (CityMesh::buildings order, parts first).
std::vector<NormalCone> recordCones(const city::CityMesh& mesh, const ObjectCut& cut);

// True only when every face of the cone's record certainly turns away from
// `eye` (meshoptimizer's conservative test for a perspective eye, the
// record's bounding sphere standing in for its positions).
bool coneFacesAway(const NormalCone& cone, glm::vec3 eye);

struct ConeSurvey {
    uint32_t records = 0;
    float medianHalfAngleDeg = 0.0f;
    double narrowTriangleShare = 0.0;  // of the triangles, in records whose cone is narrower than 90 degrees
    double streetCulledShare = 0.0;    // of the triangles, culled by the cone test from eyes 2 m above the ground
    double aboveCulledShare = 0.0;     // ... from eyes 300 m above it
};

// The cones' statistics and, over `eyes` random eyes inside the mesh's
// footprint at street level and from above, the share of triangles the
// cone test would cull (frustum left aside: an upper bound of the saving).
ConeSurvey surveyCones(const city::CityMesh& mesh, const std::vector<NormalCone>& cones, uint32_t eyes = 200);

}  // namespace vedute::render
