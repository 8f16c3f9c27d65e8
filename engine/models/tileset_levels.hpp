// A tileset loaded with every level (LoadOptions::tileLod, issue 15): the
// content of every tile, each object tagged with its tile, and the tile
// tree as CityMesh::tiles for the renderer's screen-space-error selection.
#pragma once

#include "models/model.hpp"
#include "models/tileset_tree.hpp"

#include <string>
#include <vector>

namespace vedute::models::tiles {

// Loads the contents of `root`'s tree breadth first (coarse levels first,
// so the triangle cap leaves out the finest), keeps the tiles with loaded
// content in them or below them (a tile whose subtree loaded nothing is
// dropped: its parent stands alone, as in the finest-level load), and
// returns them merged with their tile table. Throws vedute::Error as
// loadTileset does when nothing could be loaded.
LoadedModel loadTileLevels(const Tile& root, const std::string& path, const LoadOptions& opts,
                           std::vector<std::string>& warnings);

}  // namespace vedute::models::tiles
