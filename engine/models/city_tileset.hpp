// A synthetic city written straight to a 3D Tiles tileset, one tile at a
// time (issue 15: cities larger than memory): the city model (footprints,
// patches, trees) is held, but only the objects of the tile being written
// are meshed, so the host peak is the city model plus one tile's mesh and
// the quadtree's boxes, not the whole city's mesh.
#pragma once

#include "city/city.hpp"
#include "models/tileset_export.hpp"

#include <string>

namespace vedute::models {

// Writes `c` as writeTileset(meshCity(c)) would (the same objects in the
// same order and names, "building i", "trees i", "block i"; leaves of
// buildings and tree groups, inner tiles of generalized prisms, the ground
// in an ADD root), meshing each tile's objects only when it is written.
// Object boxes come from the model (footprint bounds, eave height plus
// roof rise; tree crowns; blocks), not from a mesh.
TilesetExportSummary writeCityTileset(const std::string& tilesetPath, const city::City& c,
                                      const TilesetExportOptions& opts = {});

// Heap bytes the city model holds (vectors' capacities), for the report.
size_t cityModelBytes(const city::City& c);

}  // namespace vedute::models
