#version 460
// Compute stroke path, step 2: a thread per stroke number (draw order): its
// command (binary search over the command starts), its edge, its quad as
// the quad path computes it, written to its record; the tiles it overlaps
// counted (atomics: counts do not depend on order).
#extension GL_GOOGLE_include_directive : require
#include "stroke_bin.glsl"

uvec4 command(uint c) {
    uint host = params[STROKE_PARAM_HOST_COMMANDS];
    return c < host ? hostCommands[c] : indirectCommands[params[STROKE_PARAM_INDIRECT_FIRST] + c - host];
}

// The command whose strokes hold stroke number s (the last start <= s).
uint commandOf(uint s) {
    uint lo = 0u, hi = control[STROKE_COUNTER_COMMANDS];
    while (hi - lo > 1u) {
        uint mid = (lo + hi) / 2u;
        if (commandStart[mid] <= s) lo = mid;
        else hi = mid;
    }
    return lo;
}

mat2 inverseOf(vec2 e1, vec2 e2, out bool ok) {
    float det = e1.x * e2.y - e1.y * e2.x;
    ok = abs(det) > 1e-8;
    return ok ? mat2(e2.y, -e1.y, -e2.x, e1.x) / det : mat2(0.0);
}

// The record of quad q (stroke_common.glsl), corners as emitCorner() places them.
void writeRecord(uint base, StrokeQuad q) {
    vec2 s0 = q.a0 - q.perp * 0.5 * q.w0, e0 = q.a1 - q.perp * 0.5 * q.w1;
    vec2 s1 = q.a0 + q.perp * 0.5 * q.w0, e1 = q.a1 + q.perp * 0.5 * q.w1;
    bool ok0, ok1;
    mat2 m0 = inverseOf(e0 - s0, s1 - s0, ok0), m1 = inverseOf(e0 - s1, e1 - s1, ok1);
    uint flags = (q.middleOnly != 0u ? STROKE_FLAG_MIDDLE_ONLY : 0u) | (ok0 ? STROKE_FLAG_TRIANGLE0 : 0u) |
                 (ok1 ? STROKE_FLAG_TRIANGLE1 : 0u);
    records[base + STROKE_RECORD_MINUS] = vec4(s0, e0);
    records[base + STROKE_RECORD_PLUS] = vec4(s1, e1);
    records[base + STROKE_RECORD_INVERSE0] = vec4(m0[0], m0[1]);
    records[base + STROKE_RECORD_INVERSE1] = vec4(m1[0], m1[1]);
    records[base + STROKE_RECORD_ATTR] =
        vec4(q.total, clamp(q.za, 0.0, 1.0), clamp(q.zb, 0.0, 1.0), uintBitsToFloat(flags));
    records[base + STROKE_RECORD_COLOR] = (ok0 || ok1) ? q.color : vec4(0.0, 0.0, 0.0, -1.0);
}

void main() {
    uint s = strokeNumber();
    if (s >= min(control[STROKE_COUNTER_SUBMITTED], params[STROKE_PARAM_STROKE_CAPACITY])) return;
    uint c = commandOf(s);
    uvec4 cmd = command(c);
    uint edge = cmd.z / EDGE_QUAD_VERTICES + (s - commandStart[c]);
    StrokeQuad q;
    uint base = s * STROKE_RECORD_VEC4;
    if (!strokeQuad(EdgeList(pc.edgeAddress).edges[edge], cmd.w, q)) {
        records[base + STROKE_RECORD_COLOR] = vec4(0.0, 0.0, 0.0, -1.0);
        return;
    }
    writeRecord(base, q);
    if (records[base + STROKE_RECORD_COLOR].a < 0.0) return;
    vec2 k[4];
    corners(records[base + STROKE_RECORD_MINUS], records[base + STROKE_RECORD_PLUS], k);
    uvec4 range = tileRange(k);
    uint n = 0u;
    uint tilesX = params[STROKE_PARAM_TILES_X];
    for (uint ty = range.y; ty <= range.w; ++ty)
        for (uint tx = range.x; tx <= range.z; ++tx)
            if (tileOverlaps(k, uvec2(tx, ty))) {
                atomicAdd(tiles[ty * tilesX + tx], 1u);
                ++n;
            }
    atomicAdd(control[STROKE_COUNTER_DRAWN], 1u);
    atomicAdd(control[STROKE_COUNTER_ENTRIES], n);
}
