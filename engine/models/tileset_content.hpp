// The content of 3D Tiles tiles: one file loaded (glTF/GLB now; the legacy
// b3dm/i3dm/cmpt containers and point clouds reported), and all loaded
// contents merged into one model in one frame.
#pragma once

#include "models/model.hpp"

#include <glm/mat4x4.hpp>

#include <string>
#include <vector>

namespace vedute::models::tiles {

// One content file as a model in the 3D Tiles Z-up frame (glTF's Y-up
// converted, as the 3D Tiles spec says). Throws vedute::Error "<file>: <why>"
// for a missing, broken or unsupported file (b3dm for now, point clouds).
LoadedModel loadTileContent(const std::string& file, const LoadOptions& opts);

struct TileContent {
    LoadedModel model;
    glm::dmat4 tileTransform{1.0};  // the tile's composed transform
    std::string file;               // for warnings and the objects' attributes
    uint32_t tile = city::kNoTile;  // its objects' BuildingRange::tile
};

// All contents in one model: positions taken (content origin + float
// position, mapped back to its own ECEF first when its loader placed it in
// an ENU frame), through its tile's transform, into one frame for the whole
// tileset: the east-north-up frame at its centre when that centre is
// earth-centred (LoadedModel::geoFrame), else the tileset's own frame
// around the centre of its bounding box (bottom in z). All in double until
// relative to that origin. Warnings are prefixed with their content's file.
// tilesetToModel (when given): the tileset's coordinates -> the model's
// (a rigid motion), for the tiles' bounding volumes.
LoadedModel mergeTileContents(std::vector<TileContent>& contents, glm::dmat4* tilesetToModel = nullptr);

// One content appended to `out` (what mergeTileContents does with each, and
// tileset_stream with a tile's): its positions (as above) through
// tilesetToOut (the tileset's coordinates -> out's frame), normals turned
// with them, triangles rewound when that mirrors, hint colours merged into
// out's table, its objects tagged with c.tile, named (the file when
// unnamed), their attributes and "3D Tiles content" = c.file added, its
// warnings prefixed with c.file. c.model is left as it was.
void appendTileContent(const TileContent& c, const glm::dmat4& tilesetToOut, LoadedModel& out);

// The mesh's bounds from its vertices (left as they are when it has none).
void boundVertices(city::CityMesh& mesh);

}  // namespace vedute::models::tiles
