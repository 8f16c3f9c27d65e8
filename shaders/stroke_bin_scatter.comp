#version 460
// Compute stroke path, step 4: a thread per stroke number: its number
// appended to the list of every tile its quad overlaps (the same tiles as
// counted in step 2). The order within a list follows the atomics; the
// sort step puts it back into draw order. Entries past the list
// buffer's capacity are dropped (the host grows it for the next frame).
#extension GL_GOOGLE_include_directive : require
#include "stroke_bin.glsl"

void main() {
    uint s = strokeNumber();
    if (s >= min(control[STROKE_COUNTER_SUBMITTED], params[STROKE_PARAM_STROKE_CAPACITY])) return;
    uint base = s * STROKE_RECORD_VEC4;
    if (records[base + STROKE_RECORD_COLOR].a < 0.0) return;
    vec2 k[4];
    corners(records[base + STROKE_RECORD_MINUS], records[base + STROKE_RECORD_PLUS], k);
    uvec4 range = tileRange(k);
    uint tilesX = params[STROKE_PARAM_TILES_X], T = tileCount(), capacity = params[STROKE_PARAM_LIST_CAPACITY];
    for (uint ty = range.y; ty <= range.w; ++ty)
        for (uint tx = range.x; tx <= range.z; ++tx)
            if (tileOverlaps(k, uvec2(tx, ty))) {
                uint t = ty * tilesX + tx;
                uint rank = atomicAdd(tiles[T + t], 1u);
                uint at = tiles[2u * T + t] + rank;
                if (rank < tiles[t] && at < capacity) list[at] = s;  // never into the next tile's list
            }
}
