#version 460
// Compute stroke path, step 3 (one workgroup): each tile's list start, the
// prefix sum of the tiles' counts, and the largest count (statistics).
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
#include "stroke_common.glsl"

layout(local_size_x = 256) in;

shared uint partial[256];
shared uint largest[256];

void main() {
    uint T = tileCount();
    uint t = gl_LocalInvocationID.x;
    uint chunk = (T + 255u) / 256u;
    uint first = min(t * chunk, T), last = min(first + chunk, T);
    uint sum = 0u, most = 0u;
    for (uint i = first; i < last; ++i) { sum += tiles[i]; most = max(most, tiles[i]); }
    partial[t] = sum;
    largest[t] = most;
    barrier();
    if (t == 0u) {
        uint run = 0u, m = 0u;
        for (uint i = 0u; i < 256u; ++i) { uint v = partial[i]; partial[i] = run; run += v; m = max(m, largest[i]); }
        control[STROKE_COUNTER_TILE_MAX] = m;
    }
    barrier();
    uint run = partial[t];
    for (uint i = first; i < last; ++i) {
        tiles[2u * T + i] = run;
        run += tiles[i];
    }
}
