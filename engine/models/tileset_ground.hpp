// The ground cut along a written tileset's quadtree (issue 15): a far view
// of a 10M city drew the whole ground, one root object of 536k patch
// blocks (3M triangles, most of its frame). Block surfaces lie under their
// buildings and prisms, so only a near view shows them: each goes to the
// leaf whose square holds its centre. The street plane, parks and squares
// (seen from every distance) stay in the root. Internal to engine/models.
#pragma once

#include "city/mesh.hpp"
#include "models/tileset_export_tree.hpp"

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace vedute::models::tileset_export {

// Ground triangles (numbers within `ground`'s ground range) of blocks
// (SurfaceClass::Block) go to the leaf whose square holds their centre
// (Node::ground), the boxes on the way grown to hold them; with `fit`
// (implicit tiling, whose tile volumes are the squares themselves) only
// those that lie inside it whole. The others (and those over an empty
// quadrant or outside the square) are returned: the root's. `lo`, `side`:
// the quadtree's square.
std::vector<uint32_t> cutGround(const city::CityMesh& ground, Node& root, glm::vec2 lo, float side, bool fit);

// Triangles `triangles` of `ground`'s ground range appended as `out`'s
// ground range (which must be last and empty), its bounds grown.
void appendGround(const city::CityMesh& ground, const std::vector<uint32_t>& triangles, city::CityMesh& out);

}  // namespace vedute::models::tileset_export
