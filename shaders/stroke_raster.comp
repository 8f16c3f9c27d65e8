#version 460
// Compute stroke path, step 6: a workgroup per STROKE_TILE x STROKE_TILE
// tile: the tile's strokes, in draw order (the sorted list), blended over
// each pixel as the quad path's blend state does
// (colour: src alpha, one minus src alpha; alpha: one, one minus src
// alpha), over the target's colour: the hidden parts first when the style
// draws them (behind the faces, depth test <), then the visible ones
// (depth test >=, reversed Z, against the faces' depth, not written).
// Coverage: the quad's two triangles (start-, end-, start+) and (start+,
// end-, end+) at the pixel centre, attributes interpolated linearly in
// screen space (noperspective), as the rasterizer does. Every thread of a
// tile reads the same records; no shared memory, no barrier.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
#include "stroke_common.glsl"

layout(set = 1, binding = 1) uniform sampler2DArray strokes;
layout(set = 1, binding = 11) uniform sampler2D faceDepth;
layout(set = 1, binding = 12, rgba16f) uniform image2D target;

#include "stroke_ink.glsl"

// A thread per STROKE_BLOCK x STROKE_BLOCK pixels of the tile: each
// record is loaded once for the block (on lavapipe a load is a gather
// over the SIMD lanes, so loads, not arithmetic, bound the cost).
#define STROKE_BLOCK 4
#define BLOCK_PIXELS (STROKE_BLOCK * STROKE_BLOCK)
layout(local_size_x = STROKE_TILE / STROKE_BLOCK, local_size_y = STROKE_TILE / STROKE_BLOCK) in;

struct Stroke {
    vec4 minus, plus, inverse0, inverse1, attr, color;
    vec2 lo, hi;  // its bounding box
};

Stroke loadStroke(uint s) {
    uint base = s * STROKE_RECORD_VEC4;
    Stroke k;
    k.minus = records[base + STROKE_RECORD_MINUS];
    k.plus = records[base + STROKE_RECORD_PLUS];
    k.inverse0 = records[base + STROKE_RECORD_INVERSE0];
    k.inverse1 = records[base + STROKE_RECORD_INVERSE1];
    k.attr = records[base + STROKE_RECORD_ATTR];
    k.color = records[base + STROKE_RECORD_COLOR];
    k.lo = min(min(k.minus.xy, k.minus.zw), min(k.plus.xy, k.plus.zw));
    k.hi = max(max(k.minus.xy, k.minus.zw), max(k.plus.xy, k.plus.zw));
    return k;
}

// Blends stroke k over `dst` at pixel centre p, when it covers p and passes the depth test.
void blend(Stroke k, vec2 p, float depth, bool hidden, inout vec4 dst) {
    uint flags = floatBitsToUint(k.attr.w);
    vec2 uv = mat2(k.inverse0.xy, k.inverse0.zw) * (p - k.minus.xy);
    float t, across;  // fraction along, 0..1 across
    if ((flags & STROKE_FLAG_TRIANGLE0) != 0u && uv.x >= 0.0 && uv.y >= 0.0 && uv.x + uv.y <= 1.0) {
        t = uv.x;
        across = uv.y;
    } else {
        if ((flags & STROKE_FLAG_TRIANGLE1) == 0u) return;
        uv = mat2(k.inverse1.xy, k.inverse1.zw) * (p - k.plus.xy);
        if (!(uv.x >= 0.0 && uv.y > 0.0 && uv.x + uv.y <= 1.0)) return;  // v = 0: the shared edge, triangle 0's
        t = uv.x + uv.y;
        across = 1.0 - uv.x;
    }
    float z = k.attr.y + t * (k.attr.z - k.attr.y);
    if (hidden ? !(z < depth) : !(z >= depth)) return;
    vec4 ink;
    if (!strokeInk(t * k.attr.x, across, k.attr.x, k.color, (flags & STROKE_FLAG_MIDDLE_ONLY) != 0u, hidden, ink))
        return;
    dst.rgb = ink.rgb * ink.a + dst.rgb * (1.0 - ink.a);
    dst.a = ink.a + dst.a * (1.0 - ink.a);
}

void main() {
    uint T = tileCount();
    uint tile = gl_WorkGroupID.y * params[STROKE_PARAM_TILES_X] + gl_WorkGroupID.x;
    uint first = tiles[2u * T + tile];
    uint capacity = params[STROKE_PARAM_LIST_CAPACITY];
    uint n = first >= capacity ? 0u : min(tiles[tile], capacity - first);
    ivec2 size = ivec2(params[STROKE_PARAM_WIDTH], params[STROKE_PARAM_HEIGHT]);
    ivec2 corner = ivec2(gl_GlobalInvocationID.xy) * STROKE_BLOCK;
    if (n == 0u || corner.x >= size.x || corner.y >= size.y) return;
    float depth[BLOCK_PIXELS];
    vec4 dst[BLOCK_PIXELS];
    for (int j = 0; j < BLOCK_PIXELS; ++j) {
        ivec2 px = min(corner + ivec2(j % STROKE_BLOCK, j / STROKE_BLOCK), size - 1);
        depth[j] = texelFetch(faceDepth, px, 0).r;
        dst[j] = imageLoad(target, px);
    }
    // The block's pixel centres lie in [lo, hi].
    vec2 lo = vec2(corner) + 0.5, hi = lo + float(STROKE_BLOCK - 1);
    for (uint phase = params[STROKE_PARAM_HIDDEN] != 0u ? 0u : 1u; phase < 2u; ++phase) {
        for (uint i = 0u; i < n; ++i) {
            Stroke k = loadStroke(list[first + i]);
            if (any(lessThan(k.hi, lo)) || any(greaterThan(k.lo, hi))) continue;
            for (int j = 0; j < BLOCK_PIXELS; ++j)
                blend(k, lo + vec2(j % STROKE_BLOCK, j / STROKE_BLOCK), depth[j], phase == 0u, dst[j]);
        }
    }
    for (int j = 0; j < BLOCK_PIXELS; ++j) {
        ivec2 px = corner + ivec2(j % STROKE_BLOCK, j / STROKE_BLOCK);
        if (px.x < size.x && px.y < size.y) imageStore(target, px, dst[j]);
    }
}
