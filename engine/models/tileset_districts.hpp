// Stand-ins for the inner tiles above the generalized prisms (issue 15): a
// far view refines a written city only as deep as its screen-space error
// asks, and a tile there without content drew nothing (the 10M city's
// bird's-eye orbit drew its ground alone). Each such tile's square is cut
// into a grid of cells; each cell draws one box over the prisms whose
// centres lie in it (whole: a prism larger than a cell is not cut), as tall
// as their mean height weighted by footprint. Internal to engine/models.
#pragma once

#include "city/mesh.hpp"
#include "models/tileset_export_tree.hpp"

#include <cstdint>
#include <vector>

namespace vedute::models::tileset_export {

inline constexpr int kDistrictGrid = 16;  // cells a side: at most 256 boxes a tile

// The cells of the square lo..lo+side over the prisms `prisms` (indices into `boxes`).
std::vector<DistrictBox> districtBoxes(const std::vector<Box>& boxes, const std::vector<uint32_t>& prisms,
                                       glm::vec2 lo, float side, int grid = kDistrictGrid);

// Each box as a generalized prism object of `out` (meshPatchPrism over its rectangle).
void meshDistricts(const std::vector<DistrictBox>& districts, city::CityMesh& out);

}  // namespace vedute::models::tileset_export
