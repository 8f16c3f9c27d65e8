// glTF 2.0 export of a CityMesh: one node (and mesh) per building plus one
// for the ground, under a root node that carries the origin.
#pragma once

#include "city/mesh.hpp"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace vedute::models {

// Writes `mesh` (Z up, positions relative to `origin`) as glTF 2.0, by the
// extension of `path`: ".glb" a binary glTF, ".gltf" JSON with the binary
// data in a sibling "<stem>.bin". Positions are converted back to glTF's
// Y-up frame ((x, y, z) -> (x, z, -y)); the root node's translation is the
// origin in that frame (a double), so float positions stay small. Each
// BuildingRange becomes one node "names[i]" (default "building i", or "trees
// i" for a patch's trees) with one triangle primitive (POSITION with
// min/max, NORMAL, uint32 indices), except generalized ranges (the
// renderer's patch stand-ins), which are left out; the
// ground range [groundFirstIndex, +groundIndexCount) becomes the node
// "ground" when it is not empty. Files are written to a temporary name and
// renamed, so nothing is left half-written. Throws vedute::Error with
// kExitOutput naming the path when it cannot be written.
//
// Every primitive also carries the vertices' semantic surface class as the
// application-specific attribute "_VEDUTE_SURFACE" (UNSIGNED_BYTE SCALAR,
// stride 4 as glTF wants for vertex attributes: the city::SurfaceClass in
// bits 0..6, the landmark flag in bit 7), which Vedute's loader restores
// (other clients ignore it; files of other tools do not have it, so their
// classes are still guessed from normals).
//
// With `opts.features` (3D Tiles content) the objects are features instead
// of nodes: one node "objects" with one primitive holding every object and
// the ground, each its own feature (EXT_mesh_features: FLOAT _FEATURE_ID_0,
// exact up to 2^24 features; featureCount, propertyTable 0), and an
// EXT_structural_metadata property table of class "object": "name"
// (STRING, what the node would be named), "class" (STRING: "building",
// "trees", "block", "ground" or the model's type; noData ""), "height"
// (FLOAT32 m, noData -1) and "roof" (STRING, noData ""). Both extensions
// are listed in extensionsUsed (not required: a client without them still
// draws the geometry).
struct ObjectFacts {
    std::string cls;       // empty: "trees" or "building" by the range's flags
    float height = -1.0f;  // < 0: the object's vertical extent
    std::string roof;      // empty: unknown
};
struct GltfExportOptions {
    bool features = false;
    std::vector<ObjectFacts> facts;  // by BuildingRange index (optional)
};
void writeGltf(const std::string& path, const city::CityMesh& mesh, glm::dvec3 origin,
               const std::vector<std::string>& names = {}, const GltfExportOptions& opts = {});

// The attribute name of the surface classes, and its landmark bit.
inline constexpr const char* kSurfaceAttribute = "_VEDUTE_SURFACE";
inline constexpr uint8_t kSurfaceLandmarkBit = 0x80;

}  // namespace vedute::models
