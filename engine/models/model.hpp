// Real models loaded from files: glTF 2.0 (.gltf/.glb), CityJSON
// (.json/.city.json/.jsonl CityJSONSeq) and OpenStreetMap (.osm), all turned
// into the same CityMesh the synthetic city produces, so every pass works on
// them unchanged.
#pragma once

#include "city/mesh.hpp"
#include "models/geo_frame.hpp"
#include "models/object_attributes.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vedute::models {

struct LoadOptions {
    std::optional<bool> zUp;      // nullopt: guess (glTF is Y-up by spec; CityJSON/OSM are Z-up)
    float creaseAngleDeg = 30.0f; // feature edges: dihedral angle above which an edge is a crease
    int lod = -1;                 // CityJSON level of detail; -1: the highest present
    // Called now and then with the share done (0..1, not decreasing): coarse,
    // by phases (and CityJSONSeq features read), 1 at the end. It may throw
    // to abandon the load (the viewer's cancellation): a type not derived
    // from std::exception passes through unchanged (the glTF loader turns
    // std::exceptions into its own errors). Empty: none.
    std::function<void(float)> progress;
    // The file's up direction (glTF), any length but zero: the model is
    // rotated so that it points to +Z (used when zUp is unset). Either
    // given, an earth-centred model is not placed upright in its
    // east-north-up frame (the caller knows better).
    std::optional<glm::dvec3> up;
    // glTF from memory (loadGltfBytes; the b3dm loader sets it for its
    // GLB): a primitive without EXT_mesh_features but with a _BATCHID (or
    // BATCHID) vertex attribute is split into one object per batch id, as
    // for feature IDs. Off, glTFs load as always (loadGltf ignores it).
    bool batchIdObjects = false;
    // glTF: ignore the edges a file names (CESIUM_primitive_outline,
    // EXT_mesh_primitive_edge_visibility) and guess them from crease angles.
    bool guessEdges = false;
    // 3D Tiles tilesets: load the content of every level, not only the
    // finest, each object tagged with its tile (BuildingRange::tile), and
    // the tile tree in CityMesh::tiles, for the renderer to select tiles by
    // screen-space error. Off: the finest available level, merged.
    bool tileLod = false;
};

// Calls opts.progress, when set.
inline void reportProgress(const LoadOptions& opts, float fraction) {
    if (opts.progress) opts.progress(fraction);
}

struct LoadedModel {
    // Faces and feature edges in metres, Z up, around a local origin; one
    // BuildingRange per object (a glTF mesh instance, a CityObject, an OSM building).
    city::CityMesh mesh;
    // Where the local origin lies (double), in the Z-up frame of the output
    // (glTF's Y-up coordinates already converted); OSM: (lon, lat, 0) degrees.
    glm::dvec3 origin{0.0};
    std::vector<std::string> objectNames;  // per BuildingRange
    std::vector<std::string> warnings;     // loaded anyway ("3 point primitives skipped")
    std::string format;                    // "glTF", "CityJSON", "OSM"
    // What the file says of each object (per BuildingRange; see object_attributes.hpp).
    ObjectAttributes attributes;
    // Earth-centred models: the east-north-up frame they were placed in
    // (origin above is then (0, 0, 0) of it); else geocentric is false.
    GeoFrame geoFrame;
};

// By extension. Throws vedute::Error (one line: "<file>: <what> (<where>)")
// for unreadable, malformed or empty models.
LoadedModel loadModel(const std::string& path, const LoadOptions& opts = {});

LoadedModel loadGltf(const std::string& path, const LoadOptions& opts);
LoadedModel loadCityJson(const std::string& path, const LoadOptions& opts);
LoadedModel loadOsm(const std::string& path, const LoadOptions& opts);

// Semantic class of a face from its normal when a format gives none:
// up-facing is roof, down-facing ground, the rest walls.
city::SurfaceClass guessSurface(glm::vec3 normal);

// Each object's storey height (BuildingRange::floorHeight, the windows'
// rows) from its "storey_height" attribute where it has a positive one up
// to 100 m: what Vedute's own glTF and 3D Tiles exports carry.
void storeyHeightsFromAttributes(LoadedModel& model);

// A glTF already in memory (GLB bytes, or a .gltf's JSON text whose buffers
// are embedded), loaded as loadGltf loads a file; errors name `name`.
LoadedModel loadGltfBytes(const std::vector<uint8_t>& bytes, const std::string& name, const LoadOptions& opts);

}  // namespace vedute::models
