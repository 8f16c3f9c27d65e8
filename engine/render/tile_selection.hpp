// Tileset level of detail (issue 15, 3D Tiles refinement): a loaded
// tileset's tiles (city::CityMesh::tiles) as GpuTile records, and the
// selection cull_tiles.comp makes of them every frame, here on the CPU for
// tests. A tile refines when it has children, every child with content is
// resident and its screen-space error exceeds the threshold (a tile without
// content always refines: it has nothing of its own to stand in for its
// children); it is selected when it has content, is resident, every
// ancestor refines, and it is ADD or does not refine (REPLACE). The object
// cull then leaves out the objects of unselected tiles. Streaming (later)
// clears a tile's TILE_FLAG_RESIDENT until its content is in: its parent
// then cannot refine and stands in for it.
#pragma once

#include "shared_types.h"

#include <span>
#include <vector>

namespace vedute::city { struct CityMesh; }

namespace vedute::render {

// 3D Tiles' default maximumScreenSpaceError (px).
inline constexpr float kDefaultMaxScreenSpaceError = 16.0f;

// One record per tile of the mesh (empty when it has none).
std::vector<gpu::GpuTile> tileRecords(const city::CityMesh& mesh);

// sse = geometricError * pixelsPerMetre / distance from the eye to the
// tile's sphere (orthographic: geometricError * pixelsPerMetre); the eye
// inside the sphere, or a tile without a sphere (radius < 0): unbounded.
float tileScreenSpaceError(const gpu::GpuTile& t, const gpu::CullUniforms& u);
bool tileRefines(std::span<const gpu::GpuTile> tiles, uint32_t t, const gpu::CullUniforms& u);

struct TileSelection {
    std::vector<uint8_t> selected;    // per tile: 1 selected
    // Per tile: some tile its selection depends on has a screen-space error
    // within a part in 10^4 of the threshold (float rounding may decide
    // otherwise on the GPU).
    std::vector<uint8_t> borderline;
    uint32_t count = 0;               // tiles selected
};
TileSelection selectTiles(std::span<const gpu::GpuTile> tiles, const gpu::CullUniforms& u);

}  // namespace vedute::render
