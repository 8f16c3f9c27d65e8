// The compute stroke path's binning (stroke_bin_count.comp,
// stroke_bin_scatter.comp): a thread per stroke number, the tiles its quad
// overlaps. The quad is the quad path's (strokeQuad() from edge_expand.glsl,
// its vertex-stage outputs left out).
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"
#include "stroke_common.glsl"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EdgeList { GpuEdge edges[]; };

#define STROKE_QUAD_ONLY
#include "edge_expand.glsl"

layout(local_size_x = STROKE_GROUP) in;

uint strokeNumber() {
    return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * STROKE_GROUP + gl_LocalInvocationID.x;
}

// The quad's corners (start -, end -, start +, end + across) from its record.
void corners(vec4 minus, vec4 plus, out vec2 c[4]) {
    c[0] = minus.xy;
    c[1] = minus.zw;
    c[2] = plus.xy;
    c[3] = plus.zw;
}

// The quad's extent along a unit axis.
vec2 extentAlong(vec2 c[4], vec2 axis) {
    float a = dot(c[0], axis), b = dot(c[1], axis), d = dot(c[2], axis), e = dot(c[3], axis);
    return vec2(min(min(a, b), min(d, e)), max(max(a, b), max(d, e)));
}

// The tiles a stroke may cover: its padded bounding box in tiles (empty when
// off screen); tileOverlaps() then drops those its quad misses. Padding:
// one pixel, for the rasterization rules at the quad's edges.
const float kPad = 1.0;

uvec4 tileRange(vec2 c[4]) {
    vec2 lo = min(min(c[0], c[1]), min(c[2], c[3])) - kPad;
    vec2 hi = max(max(c[0], c[1]), max(c[2], c[3])) + kPad;
    vec2 size = vec2(params[STROKE_PARAM_WIDTH], params[STROKE_PARAM_HEIGHT]);
    if (hi.x < 0.0 || hi.y < 0.0 || lo.x >= size.x || lo.y >= size.y) return uvec4(1u, 1u, 0u, 0u);
    uvec2 t0 = uvec2(clamp(lo, vec2(0.0), size - 1.0)) / uint(STROKE_TILE);
    uvec2 t1 = uvec2(clamp(hi, vec2(0.0), size - 1.0)) / uint(STROKE_TILE);
    return uvec4(t0, t1);
}

// Separating axes along and across the stroke (the box's axes are the
// tile range's): conservative, never misses a tile the quad touches. The
// count and scatter steps call it on the same record: the same tiles.
bool tileOverlaps(vec2 c[4], uvec2 tile) {
    float h = 0.5 * float(STROKE_TILE) + kPad;
    vec2 centre = (vec2(tile) + 0.5) * float(STROKE_TILE);
    vec2 along = (c[1] - c[0]) + (c[3] - c[2]);
    vec2 dir = dot(along, along) > 1e-12 ? normalize(along) : vec2(1.0, 0.0);
    vec2 perp = vec2(-dir.y, dir.x);
    for (int i = 0; i < 2; ++i) {
        vec2 axis = i == 0 ? perp : dir;
        vec2 q = extentAlong(c, axis);
        float m = dot(centre, axis), r = h * (abs(axis.x) + abs(axis.y));
        if (q.y < m - r || q.x > m + r) return false;
    }
    return true;
}
