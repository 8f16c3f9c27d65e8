// Feature edges of CityJSON objects refined by the surface classes of the
// faces on either side: wall/ground -> ground outline, wall/wall (steep) ->
// vertical corner, wall/flat roof -> roof outline, wall/sloped roof -> eave
// (horizontal) or rake, roof/roof -> ridge (horizontal) or hip.
// Internal to engine/models.
#pragma once

#include "city/mesh.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vedute::models::cityjson {

// Upgrades the crease edges edges[first..] of one object using the classes of
// the two triangles along each (found by exact position).
void refineEdges(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& idx,
                 const std::vector<city::SurfaceClass>& cls, const std::vector<glm::vec3>& normal,
                 std::vector<city::MeshEdge>& edges, size_t first);

}  // namespace vedute::models::cityjson
