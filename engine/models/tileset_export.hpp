// A city or model written as a 3D Tiles 1.1 tileset (issue 15): what other
// 3D Tiles clients (CesiumJS, deck.gl, Unreal) and Vedute itself read back.
#pragma once

#include "city/mesh.hpp"
#include "models/geo_frame.hpp"
#include "models/gltf_export.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace vedute::models {

struct TilesetExportOptions {
    uint32_t maxObjectsPerTile = 1000;  // a quadtree node with more objects is split
    int maxDepth = 10;                  // below it a node stays a leaf whatever it holds
    // What the property tables say of each object (by BuildingRange index;
    // optional, see ObjectFacts; writeTileset of a CityMesh only: a
    // TilesetSource says its own).
    std::vector<ObjectFacts> facts;
    // 3D Tiles 1.1 implicit tiling instead of an explicit tree (see
    // tileset_export_implicit.cpp); maxDepth is then at most 14 (one subtree).
    bool implicitTiling = false;
    // Hears each content file written: (files so far, files in all).
    std::function<void(size_t, size_t)> progress;
};

// What a tileset is written from: objects by index, each with its box (in
// the mesh's Z-up frame; lo > hi: nothing to draw, left out), meshed only
// when its tile is written, so a city never has to be meshed whole.
class TilesetSource {
public:
    virtual ~TilesetSource() = default;
    virtual size_t objects() const = 0;
    // Bounds of object i and whether it is a generalized prism (an inner tile's stand-in).
    virtual void box(uint32_t i, glm::vec3& lo, glm::vec3& hi, bool& prism) const = 0;
    // The objects in this order as a mesh of their own (ranges in order,
    // generalized flags cleared), with the ground when `ground`.
    virtual city::CityMesh mesh(const std::vector<uint32_t>& objects, bool ground) const = 0;
    // Names stay unique across tiles; "" writes "building i" / "trees i" / "block i".
    virtual std::string name(uint32_t i) const = 0;
    virtual ObjectFacts facts(uint32_t i) const = 0;
};

// What writeTileset wrote (for the report and the tests).
struct TilesetExportSummary {
    uint32_t tiles = 0;        // tiles in the tree
    uint32_t contentFiles = 0; // GLBs written
    uint32_t leafObjects = 0;  // objects in leaf contents (every building and tree group once)
    uint32_t prisms = 0;       // generalized prisms in parent contents
    uint32_t districts = 0;    // boxes over cells of prisms in the contents above those
    uint32_t grounds = 0;      // contents holding a part of the ground (the root's and leaves' block surfaces)
    int depth = 0;             // levels of the quadtree below the root
};

// Writes `mesh` (Z up, positions relative to `origin`) as `tilesetPath`
// (a ".json" file, e.g. "city/tileset.json") and its contents in
// "content/" beside it: an explicit tileset whose root (refine ADD) holds the
// ground, over a quadtree of the objects' xy centres (refine REPLACE). A leaf
// holds its objects, one glTF node each (writeGltf: names kept, Y up as 3D
// Tiles wants); an inner node the generalized prisms of the patches whose
// centres lie in it (the renderer's far stand-ins), so a client that does
// not refine sees the blocks; the inner nodes above those hold district
// boxes over the prisms of their inner children (tileset_districts.hpp), so
// a far view that stops refining there still draws the city's mass.
// Bounding volumes are boxes. Geometric errors: leaves 0, the prisms' tiles
// the tallest object in them (what a mean-height block leaves out), each
// level above at least twice the one below and a district cell's side. The
// root transform places the frame: with `frame` geocentric, its
// east-north-up frame in ECEF; else the model's own frame
// (origin translated). Each file is written to a temporary name and renamed,
// tileset.json last, so a failed export leaves no tileset.json. Throws
// vedute::Error (kExitOutput) naming the path when it cannot write.
//
// Contents carry their objects as features (writeGltf with features: names,
// classes, heights and roofs in a property table) and their surface classes.
TilesetExportSummary writeTileset(const std::string& tilesetPath, const city::CityMesh& mesh, glm::dvec3 origin,
                                  const GeoFrame& frame, const std::vector<std::string>& names = {},
                                  const TilesetExportOptions& opts = {});
// The same from any source (one content meshed at a time).
TilesetExportSummary writeTileset(const std::string& tilesetPath, const TilesetSource& source, glm::dvec3 origin,
                                  const GeoFrame& frame, const TilesetExportOptions& opts = {});

// The objects of `mesh` listed in `ranges` (BuildingRange indices), with
// the ground when `withGround`, as a mesh of their own (vertices, edges and
// hint colours they use; ranges renumbered in order; generalized flags
// cleared, since the export writes prisms as plain objects).
city::CityMesh subMesh(const city::CityMesh& mesh, const std::vector<uint32_t>& ranges, bool withGround);

}  // namespace vedute::models
