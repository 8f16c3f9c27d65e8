#version 460
// Tileset level of detail (issue 15; render/tile_selection.hpp, the CPU
// reference): one thread per tile, before the object dispatches of a frame
// (SINGLE, EARLY, STILL; the late phase keeps the early one's), writes
// whether the tile is selected by screen-space error, and counts the selected.
// A tile's verdict walks its ancestors: trees are shallow (a few levels to a
// few dozen), and no barrier is needed between levels.
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

float tileSse(GpuTile t) {
    if (t.sphere.w < 0.0) return 1e30;  // no bounding volume: always refined
    if ((cull.flags & CULL_FLAG_ORTHO) != 0u) return t.geometricError * cull.pixelsPerMetre;
    float d = length(t.sphere.xyz - cull.eye) - t.sphere.w;
    if (d <= 0.0) return 1e30;  // the eye inside: refined
    return t.geometricError * cull.pixelsPerMetre / d;
}

bool hasContent(GpuTile t) { return (t.flags & TILE_FLAG_CONTENT) != 0u; }

bool refines(GpuTile t) {
    if (t.childCount == 0u) return false;
    // A child not resident (a tile without content is resident once all its
    // children are: streaming keeps it so) leaves its parent standing in.
    for (uint c = t.firstChild; c < t.firstChild + t.childCount; ++c)
        if ((tiles[c].flags & TILE_FLAG_RESIDENT) == 0u) return false;
    return !hasContent(t) || tileSse(t) > cull.maxScreenSpaceError;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= cull.tileCount) return;
    GpuTile t = tiles[i];
    bool selected = hasContent(t) && (t.flags & TILE_FLAG_RESIDENT) != 0u &&
                    ((t.flags & TILE_FLAG_ADD) != 0u || !refines(t));
    for (uint p = t.parent; selected && p != GPU_NO_TILE; p = tiles[p].parent) selected = refines(tiles[p]);
    tileSelected[i] = selected ? 1u : 0u;
    if (selected) atomicAdd(counters[CULL_COUNTER_TILES_SELECTED], 1u);
}
