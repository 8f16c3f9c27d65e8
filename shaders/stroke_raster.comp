#version 460
// Compute stroke path, step 6: a workgroup per STROKE_TILE x STROKE_TILE
// tile, a thread per pixel: the tile's strokes, in draw order (the sorted
// list), blended over the pixel as the quad path's blend state does
// (colour: src alpha, one minus src alpha; alpha: one, one minus src
// alpha), over the target's colour: the hidden parts first when the style
// draws them (behind the faces, depth test <), then the visible ones
// (depth test >=, reversed Z, against the faces' depth, not written).
// Coverage: the quad's two triangles (start-, end-, start+) and (start+,
// end-, end+) at the pixel centre, attributes interpolated linearly in
// screen space (noperspective), as the rasterizer does. Every thread of a
// tile reads the same records (uniform loads); no shared memory, no barrier.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
#include "stroke_common.glsl"

layout(set = 1, binding = 1) uniform sampler2DArray strokes;
layout(set = 1, binding = 11) uniform sampler2D faceDepth;
layout(set = 1, binding = 12, rgba16f) uniform image2D target;

#include "stroke_ink.glsl"

layout(local_size_x = STROKE_TILE, local_size_y = STROKE_TILE) in;

// Blends stroke number s over `dst` at pixel centre p, when it covers p and passes the depth test.
void blend(uint s, vec2 p, float depth, bool hidden, inout vec4 dst) {
    uint base = s * STROKE_RECORD_VEC4;
    vec4 attr = records[base + STROKE_RECORD_ATTR];
    uint flags = floatBitsToUint(attr.w);
    vec4 o = records[base + STROKE_RECORD_MINUS];
    vec4 m = records[base + STROKE_RECORD_INVERSE0];
    vec2 uv = mat2(m.xy, m.zw) * (p - o.xy);
    float t, across;  // fraction along, 0..1 across
    if ((flags & STROKE_FLAG_TRIANGLE0) != 0u && uv.x >= 0.0 && uv.y >= 0.0 && uv.x + uv.y <= 1.0) {
        t = uv.x;
        across = uv.y;
    } else {
        if ((flags & STROKE_FLAG_TRIANGLE1) == 0u) return;
        o = records[base + STROKE_RECORD_PLUS];
        m = records[base + STROKE_RECORD_INVERSE1];
        uv = mat2(m.xy, m.zw) * (p - o.xy);
        if (!(uv.x >= 0.0 && uv.y > 0.0 && uv.x + uv.y <= 1.0)) return;  // v = 0: the shared edge, triangle 0's
        t = uv.x + uv.y;
        across = 1.0 - uv.x;
    }
    float z = attr.y + t * (attr.z - attr.y);
    if (hidden ? !(z < depth) : !(z >= depth)) return;
    vec4 ink;
    vec4 color = records[base + STROKE_RECORD_COLOR];
    if (!strokeInk(t * attr.x, across, attr.x, color, (flags & STROKE_FLAG_MIDDLE_ONLY) != 0u, hidden, ink)) return;
    dst.rgb = ink.rgb * ink.a + dst.rgb * (1.0 - ink.a);
    dst.a = ink.a + dst.a * (1.0 - ink.a);
}

void main() {
    uint T = tileCount();
    uint tile = gl_WorkGroupID.y * params[STROKE_PARAM_TILES_X] + gl_WorkGroupID.x;
    uint first = tiles[2u * T + tile];
    uint capacity = params[STROKE_PARAM_LIST_CAPACITY];
    uint n = first >= capacity ? 0u : min(tiles[tile], capacity - first);
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (n == 0u || px.x >= int(params[STROKE_PARAM_WIDTH]) || px.y >= int(params[STROKE_PARAM_HEIGHT])) return;
    float depth = texelFetch(faceDepth, px, 0).r;
    vec4 dst = imageLoad(target, px);
    vec2 p = vec2(px) + 0.5;
    if (params[STROKE_PARAM_HIDDEN] != 0u)
        for (uint i = 0u; i < n; ++i) blend(list[first + i], p, depth, true, dst);
    for (uint i = 0u; i < n; ++i) blend(list[first + i], p, depth, false, dst);
    imageStore(target, px, dst);
}
