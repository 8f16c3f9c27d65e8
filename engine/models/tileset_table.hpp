// The tile tree flattened into city::MeshTile tables (issue 15): breadth
// first, children consecutive, bounding spheres in the model's frame. Shared
// by the every-level load (tileset_levels.cpp, which keeps only the tiles
// whose subtree loaded something) and the streaming table
// (tileset_stream.cpp, which keeps every tile).
#pragma once

#include "city/mesh.hpp"
#include "models/tileset_tree.hpp"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace vedute::models::tiles {

// One tile of the flattened tree: a node's children are consecutive.
struct TileNode {
    const Tile* tile;
    uint32_t parent;  // city::kNoTile at the root
    uint32_t depth;
    bool loaded = false;             // some content of its own loaded
    bool keep = false;               // it, or a descendant, loaded some (in the table)
    uint32_t index = city::kNoTile;  // in the table kept
};

// The tree under `root` breadth first (root first); nothing kept yet.
std::vector<TileNode> flattenTiles(const Tile& root);

// The kept nodes' table (numbered by TileNode::index, in node order),
// bounding spheres taken by `toModel` (tileset coordinates -> the model's
// frame, a rigid motion); objects not counted, every tile resident.
std::vector<city::MeshTile> tileTable(const std::vector<TileNode>& nodes, const glm::dmat4& toModel);

}  // namespace vedute::models::tiles
