// What the viewer's selection window shows of a picked object: its index
// and what the scene keeps of it. A synthetic building: height, floors,
// storey height, roof style and pitch, patch, landmark; a patch's trees or
// generalized stand-in: which patch; a loaded model's object: its id (the
// glTF node or mesh name or feature id, the CityJSON CityObject id, the OSM
// way or relation id), the model's format and what its file says of it
// (models::ObjectAttributes: CityJSON type, parents, children and
// attributes; glTF node and mesh names, extras, feature id and property
// table row; OSM tags), in the file's order; a streamed tileset's object:
// its tile, its place in it and what the tile's file says of it.
#pragma once

#include "common/scene_source.hpp"
#include "stream/tile_streamer.hpp"
#include "ui/object_window.hpp"

#include <cstdint>

namespace vedute::view {

// `streamer`: the scene's when it is a streamed tileset (then it names the object).
ui::ObjectInfo describeObject(const cli::LoadedScene& scene, uint32_t object,
                              const stream::TileStreamer* streamer = nullptr);

}  // namespace vedute::view
