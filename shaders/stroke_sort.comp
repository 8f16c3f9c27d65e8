#version 460
// Compute stroke path, step 5: a thread per tile sorts its list of stroke
// numbers into draw order (ascending), whatever order the scatter's
// atomics gave: so the strokes blend as the quad path blends them and
// frames are bit-identical. Heap sort in place: no recursion, no extra
// memory, n log n at worst (a tile under a dense far field holds thousands).
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
#include "stroke_common.glsl"

layout(local_size_x = STROKE_GROUP) in;

// Sifts the key at `root` down the heap of `n` keys at `first`.
void siftDown(uint first, uint root, uint n) {
    uint key = list[first + root];
    for (;;) {
        uint child = 2u * root + 1u;
        if (child >= n) break;
        if (child + 1u < n && list[first + child + 1u] > list[first + child]) ++child;
        uint c = list[first + child];
        if (c <= key) break;
        list[first + root] = c;
        root = child;
    }
    list[first + root] = key;
}

void main() {
    uint tile = gl_GlobalInvocationID.x;
    uint T = tileCount();
    if (tile >= T) return;
    uint first = tiles[2u * T + tile];
    uint capacity = params[STROKE_PARAM_LIST_CAPACITY];
    uint n = first >= capacity ? 0u : min(tiles[tile], capacity - first);
    // Mostly sorted already (two threads' atomics interleave little): check first.
    bool sorted = true;
    for (uint i = 1u; i < n && sorted; ++i) sorted = list[first + i - 1u] <= list[first + i];
    if (sorted) return;
    for (uint i = n / 2u; i > 0u; --i) siftDown(first, i - 1u, n);
    for (uint end = n - 1u; end > 0u; --end) {
        uint top = list[first];
        list[first] = list[first + end];
        list[first + end] = top;
        siftDown(first, 0u, end);
    }
}
