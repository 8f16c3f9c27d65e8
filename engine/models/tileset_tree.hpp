// 3D Tiles 1.0 / 1.1 tilesets (issue 15): the tile tree as read from
// tileset.json, its external tilesets and its implicit tiling, before any
// content is loaded. Each tile keeps the transform composed from the root
// (in double), its refinement and its content files; which tiles are loaded
// is tileset_loader's choice (the finest level available).
#pragma once

#include "models/tileset_volume.hpp"

#include <glm/mat4x4.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace vedute::models::tiles {

struct Tile {
    // For messages: "tile 2/3/2" (implicit: level/x/y[/z]) or the JSON path
    // "/root/children/1" (prefixed with the external tileset's file).
    std::string name;
    glm::dmat4 transform{1.0};          // tile coordinates -> the top tileset's coordinates
    bool add = false;                   // refine ADD; else REPLACE
    std::vector<std::string> contents;  // content files (paths resolved), in order
    std::vector<Tile> children;
    // Level of detail (LoadOptions::tileLod): the error (m) of drawing this
    // tile instead of its children, and its bounding volume (implicit: the
    // root's subdivided, the error halved each level).
    double geometricError = 0.0;
    BoundingVolume volume;
};

// What a whole tree may hold: real city tilesets have thousands of tiles; a
// file that asks for more (an implicit tree of 2^40 tiles) is cut off with a warning.
inline constexpr size_t kMaxTiles = 1'000'000;
// External tilesets within external tilesets: deeper is a warning.
inline constexpr int kMaxExternalDepth = 16;

struct TreeBudget {
    size_t tiles = 0;
    bool cutOff = false;  // reported once
    // Counts one tile; false (and a warning once) past kMaxTiles.
    bool take(std::vector<std::string>& warnings);
};

// Whether `path` is a tileset.json: named *tileset*.json, or a .json whose
// top level has "asset" and "root" objects (only the file's start is read).
bool looksLikeTileset(const std::string& path);

// The tile tree of a tileset.json, external tilesets and implicit tiling
// expanded. Throws vedute::Error (one line: file, JSON path, reason) when
// this file is malformed; broken external tilesets and subtree files are
// warnings naming the tile and the file, their tiles left out.
Tile readTileset(const std::string& path, std::vector<std::string>& warnings);

}  // namespace vedute::models::tiles
