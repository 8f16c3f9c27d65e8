// A 3D Tiles 1.0 / 1.1 tileset.json as one model, loaded whole at its
// finest available level, or with every level for the renderer to refine
// by screen-space error (LoadOptions::tileLod, tileset_levels.hpp; no
// streaming yet).
#pragma once

#include "models/model.hpp"

#include <string>

namespace vedute::models {

// Which tiles: the leaves of what is available. REPLACE: a tile's content
// stands only where none of its descendants gave any content (those that
// load replace it; a subtree whose content is all missing or broken falls
// back to the tile's own). ADD: the tile's content and its descendants'.
// Missing, broken and unsupported content files, external tilesets and
// subtree files are warnings naming the tile and the file. Throws
// vedute::Error (one line) when tileset.json itself is malformed or no
// content at all could be loaded.
LoadedModel loadTileset(const std::string& path, const LoadOptions& opts);

// Whether loadModel takes `path` as a tileset (tiles::looksLikeTileset).
bool isTileset(const std::string& path);

}  // namespace vedute::models
