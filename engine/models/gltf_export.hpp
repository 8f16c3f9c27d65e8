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
void writeGltf(const std::string& path, const city::CityMesh& mesh, glm::dvec3 origin,
               const std::vector<std::string>& names = {});

}  // namespace vedute::models
