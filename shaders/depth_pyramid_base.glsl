// Depth pyramid, every level in one dispatch (included by
// depth_pyramid_base{,_ms}.comp with depthImage and fetchFarthest()
// defined). A workgroup owns a tile of PYRAMID_TILE base texels a side and
// writes that tile's texels of levels 0 .. PYRAMID_MAX_LEVELS - 1: each
// thread reduces 4x4 base texels in registers (levels 0-2), then the
// workgroup halves its level-2 values in shared memory (levels 3-6). The
// pyramid stops there: the late cull does not test boxes wider than three
// texels of the deepest level (cull_common.glsl's occluded()), so deeper
// levels would only cost more dispatches.
// Level 0 texels take the farthest depth (reversed Z: the minimum) over
// every source pixel they touch, coarser ones of their 2x2 children, so the
// pyramid never claims something is nearer than it is. Texels outside a
// level (a side already at one texel) hold 1.0, which no minimum keeps.
layout(local_size_x = PYRAMID_GROUP_SIZE, local_size_y = PYRAMID_GROUP_SIZE) in;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D dst[PYRAMID_MAX_LEVELS];
layout(push_constant) uniform Push { PyramidPush push; };

shared float tile[PYRAMID_GROUP_SIZE][PYRAMID_GROUP_SIZE];

uvec2 levelSize(uint l) { return max(push.dstSize >> l, uvec2(1u)); }
uint levelCount() { return min(uint(findMSB(max(push.dstSize.x, push.dstSize.y))) + 1u, PYRAMID_MAX_LEVELS); }

// Constant indices only: the device need not index image arrays dynamically.
void store(uint l, uvec2 p, float d) {
    if (l >= levelCount() || any(greaterThanEqual(p, levelSize(l)))) return;
    const ivec2 q = ivec2(p);
    const vec4 v = vec4(d);
    switch (l) {
        case 0u: imageStore(dst[0], q, v); break;
        case 1u: imageStore(dst[1], q, v); break;
        case 2u: imageStore(dst[2], q, v); break;
        case 3u: imageStore(dst[3], q, v); break;
        case 4u: imageStore(dst[4], q, v); break;
        case 5u: imageStore(dst[5], q, v); break;
        default: imageStore(dst[6], q, v); break;
    }
}

// Base texel p: source pixels [floor(p * s / d), ceil((p + 1) * s / d)) in each axis.
float baseTexel(uvec2 p) {
    uvec2 s = push.srcSize, d = push.dstSize;
    if (p.x >= d.x || p.y >= d.y) return 1.0;
    uvec2 lo = (p * s) / d;
    uvec2 hi = min(((p + 1u) * s + d - 1u) / d, s);
    float farthest = 1.0;
    for (uint y = lo.y; y < hi.y; ++y)
        for (uint x = lo.x; x < hi.x; ++x) farthest = min(farthest, fetchFarthest(ivec2(x, y)));
    return farthest;
}

void main() {
    const uvec2 t = gl_LocalInvocationID.xy;
    const uvec2 origin = gl_WorkGroupID.xy * PYRAMID_TILE;  // base texels
    // Levels 0-2 of this thread's 4x4 base texels.
    float l2 = 1.0;
    for (uint j = 0u; j < 2u; ++j)
        for (uint i = 0u; i < 2u; ++i) {
            float l1 = 1.0;
            for (uint y = 0u; y < 2u; ++y)
                for (uint x = 0u; x < 2u; ++x) {
                    uvec2 p = origin + t * 4u + uvec2(i, j) * 2u + uvec2(x, y);
                    float d = baseTexel(p);
                    store(0u, p, d);
                    l1 = min(l1, d);
                }
            store(1u, (origin >> 1u) + t * 2u + uvec2(i, j), l1);
            l2 = min(l2, l1);
        }
    store(2u, (origin >> 2u) + t, l2);
    tile[t.y][t.x] = l2;
    // Levels 3-6: the 2x2 block of step k starting at (t << k) keeps its
    // minimum in its first entry (each block read and written by one thread).
    for (uint k = 1u; k < PYRAMID_MAX_LEVELS - 2u; ++k) {
        barrier();
        const uint n = PYRAMID_GROUP_SIZE >> k;
        if (t.x < n && t.y < n) {
            const uvec2 a = t << k, h = uvec2(1u << (k - 1u));
            float d = min(min(tile[a.y][a.x], tile[a.y][a.x + h.x]), min(tile[a.y + h.y][a.x], tile[a.y + h.y][a.x + h.x]));
            tile[a.y][a.x] = d;
            store(2u + k, (origin >> (2u + k)) + t, d);
        }
    }
}
