// A 3D Tiles tileset opened for streaming (issue 15, cities larger than
// memory): the tile tree read whole (it is small: a few hundred bytes a
// tile), no content loaded; each tile's content is loaded on its own later,
// on a background thread, into the frame chosen here once from the root's
// bounding volume, so tiles loaded in any order fit together.
#pragma once

#include "city/mesh.hpp"
#include "models/model.hpp"

#include <glm/mat4x4.hpp>

#include <string>
#include <vector>

namespace vedute::models {

struct StreamedTileset {
    std::string path;
    // Breadth first, as loadTileLevels numbers them (tile 0 the root,
    // children consecutive): bounding spheres in the model frame, geometric
    // error, refinement, parent and children. objectCount 0 and firstObject 0
    // (objects come with content); resident false for a tile with content,
    // true for one without (nothing to wait for).
    std::vector<city::MeshTile> tiles;
    std::vector<std::vector<std::string>> contents;  // per tile: its content files (paths resolved)
    std::vector<std::string> names;                  // per tile: for warnings ("tile 2/3/2", "/root/children/1")
    std::vector<glm::dmat4> tileToModel;             // per tile: its coordinates -> the model frame
    // The model frame (as LoadedModel has them): earth-centred tilesets in
    // the east-north-up frame at the root volume's centre, down to its
    // bottom; others around the root volume's centre, bottom at z = 0.
    glm::dvec3 origin{0.0};
    GeoFrame geoFrame;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // the root volume's box in the model frame
    std::vector<std::string> warnings;            // the reader's (external tilesets, subtrees)
    uint64_t hostBytes() const;                   // what this table holds (the host budget counts it)
};

// Reads tileset.json (explicit and implicit tiling, external tilesets) as
// tileset_reader does, no content. Throws vedute::Error (one line) when
// tileset.json is malformed or the root has no bounding volume.
StreamedTileset openStreamedTileset(const std::string& path, const LoadOptions& opts);

// One tile's content files loaded and merged into the tileset's model frame
// (same transforms and hint merging as the whole load), every object's
// BuildingRange::tile = `tile`; mesh.tiles empty, groundIndexCount 0,
// bounds of this content. Thread-safe (reads `ts` only). Throws
// vedute::Error "<tile name>: <file>: <why>" when no content file of the
// tile could be loaded; a tile some of whose files failed loads the rest,
// their errors in warnings.
LoadedModel loadStreamedTile(const StreamedTileset& ts, uint32_t tile, const LoadOptions& opts);

}  // namespace vedute::models
