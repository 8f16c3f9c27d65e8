// One streamed tile's content made ready for the GPU (issue 15): the same
// arrays a whole scene uploads (face vertices, wall coordinates, indices,
// edges, object and cluster records), cut and packed on the loader thread
// with indices local to the tile; placing it in the scene's pools
// (SceneBuffers::placeTile) only adds the pools' offsets on the way into
// the staging memory.
#pragma once

#include "render/scene_buffers.hpp"
#include "render/wall_coordinates.hpp"
#include "shared_types.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace vedute::city { struct CityMesh; }

namespace vedute::render {

struct PreparedTile {
    uint32_t tile = GPU_NO_TILE;
    std::vector<FaceVertex> vertices;        // material's building: the tile's object index
    std::vector<WallVertex> walls;           // one per vertex
    std::vector<uint32_t> indices;           // into `vertices`
    std::vector<gpu::GpuEdge> edges;         // building: the tile's object index
    std::vector<gpu::GpuObject> records;     // objects, then parts; identity and cluster local
    std::vector<gpu::GpuCluster> clusters;   // firstObject local
    std::vector<glm::vec3> hintColors;       // the vertices' hint k is entry k - 1
    uint32_t objects = 0;                    // records before the parts

    uint64_t hostBytes() const;
    // What its ranges take in the scene's pools.
    uint64_t gpuBytes() const;
};

// The tile's seeds (edge jitter) come from (tile, object in tile): an
// object keeps its jitter wherever in the pools its tile lands, and after
// an eviction and reload.
uint32_t streamedSeedObject(uint32_t tile, uint32_t objectInTile);

// content: one tile's objects (models::loadStreamedTile), in the scene's
// frame. Throws vedute::Error when it has more than one tile's worth of
// anything the 32-bit ranges can name, or colour hints past kMaxHintColors.
PreparedTile prepareTile(const city::CityMesh& content, uint32_t tile);

}  // namespace vedute::render
