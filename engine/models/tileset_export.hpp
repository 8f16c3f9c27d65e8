// A city or model written as a 3D Tiles 1.1 tileset (issue 15): what other
// 3D Tiles clients (CesiumJS, deck.gl, Unreal) and Vedute itself read back.
#pragma once

#include "city/mesh.hpp"
#include "models/geo_frame.hpp"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace vedute::models {

struct TilesetExportOptions {
    uint32_t maxObjectsPerTile = 1000;  // a quadtree node with more objects is split
    int maxDepth = 10;                  // below it a node stays a leaf whatever it holds
};

// What writeTileset wrote (for the report and the tests).
struct TilesetExportSummary {
    uint32_t tiles = 0;        // tiles in the tree
    uint32_t contentFiles = 0; // GLBs written
    uint32_t leafObjects = 0;  // objects in leaf contents (every building and tree group once)
    uint32_t prisms = 0;       // generalized prisms in parent contents
    int depth = 0;             // levels of the quadtree below the root
};

// Writes `mesh` (Z up, positions relative to `origin`) as `tilesetPath`
// (a ".json" file, e.g. "city/tileset.json") and its contents in
// "content/" beside it: an explicit tileset whose root (refine ADD) holds the
// ground, over a quadtree of the objects' xy centres (refine REPLACE). A leaf
// holds its objects, one glTF node each (writeGltf: names kept, Y up as 3D
// Tiles wants); an inner node the generalized prisms of the patches whose
// centres lie in it (the renderer's far stand-ins), so a client that does
// not refine sees the blocks. Bounding volumes are boxes; the geometric
// error of an inner node is the tallest object in it (what its prisms leave
// out), leaves 0. The root transform places the frame: with `frame`
// geocentric, its east-north-up frame in ECEF; else the model's own frame
// (origin translated). Each file is written to a temporary name and renamed,
// tileset.json last, so a failed export leaves no tileset.json. Throws
// vedute::Error (kExitOutput) naming the path when it cannot write.
TilesetExportSummary writeTileset(const std::string& tilesetPath, const city::CityMesh& mesh, glm::dvec3 origin,
                                  const GeoFrame& frame, const std::vector<std::string>& names = {},
                                  const TilesetExportOptions& opts = {});

// The objects of `mesh` listed in `ranges` (BuildingRange indices), with
// the ground when `withGround`, as a mesh of their own (vertices, edges and
// hint colours they use; ranges renumbered in order; generalized flags
// cleared, since the export writes prisms as plain objects).
city::CityMesh subMesh(const city::CityMesh& mesh, const std::vector<uint32_t>& ranges, bool withGround);

}  // namespace vedute::models
