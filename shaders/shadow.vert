#version 460
// Shadow pass, mask stage (paper section 7): every feature edge of a drawn
// object becomes one quad ON THE GROUND, at its object's base height,
// between the edge's vertical foot and its shadow (each endpoint p moved
// along the light by its height h above the base: p.xy + h * offset). The
// union of these quads (and the footprint, which the building covers) is
// the shadow of the object's extrusion, ridges and apexes at their own
// heights. Pulled from the edge buffer like the strokes, but indexed: four
// vertices a quad, not six (corner = gl_VertexIndex % SHADOW_QUAD_CORNERS,
// the index buffer's two triangles share two of them; the edge: see
// SHADOW_SOURCE_*).
//
// Skipped (degenerate triangles): edges at ground level, edges whose quad
// has no area (vertical corners, walls along the light), and edges off the
// object's outline as the light sees it (both faces lit, or both unlit):
// the outline's quads and the footprint cover those (shadow_caster.glsl).
// In GPU-driven frames the command step has already left them out of the
// caster lists, so they cost no vertices there. A tree casts one quad
// (its crown's ellipse and its trunk), drawn for its first edge. Soft shadows widen each
// quad by its penumbra; shadow_soft.frag computes the ramp.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shadow_common.glsl"
#include "height_scale.glsl"
#include "shadow_caster.glsl"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EdgeList { GpuEdge edges[]; };
layout(push_constant) uniform Push { uvec2 edgeAddress; } pc;

layout(location = 0) out vec3 outGround;     // the ground point (world)
layout(location = 1) flat out vec4 outFeet;  // the edge's feet f0.xy, f1.xy (soft)
layout(location = 2) flat out vec2 outHeights;  // their heights above the base (soft)
layout(location = 3) flat out vec4 outTree;     // a tree's ellipse: centre.xy, half axes along and across (0: no tree)
layout(location = 4) flat out float outTreeHeight;  // its crown's centre above the base (its trunk: the offset back to the foot)

void cull() {
    gl_Position = vec4(0.0, 0.0, -1.0, 1.0);  // outside the depth range: clipped
    outGround = vec3(0.0);
    outFeet = vec4(0.0);
    outHeights = vec2(0.0);
    outTree = vec4(0.0);
    outTreeHeight = 0.0;
}

// Ground point (a, b) of the quad: f0 + a (f1 - f0) + b offset.
vec2 quadPoint(vec2 f0, vec2 edge, vec2 off, float a, float b) { return f0 + a * edge + b * off; }

// The quad's four corners on the ground: the trapezoid itself, or with a
// penumbra r grown so that it holds every point within r of it (each side
// moved out by r; beside the base nothing is needed, the penumbra there is 0).
void corners(vec2 f0, vec2 f1, float h0, float h1, float r, out vec2 q[4]) {
    vec2 off = shadow.offsetPerMetre, edge = f1 - f0;
    q = vec2[4](f0, f1, f1 + h1 * off, f0 + h0 * off);
    if (r <= 0.0) return;
    float offLen = length(off);
    float dv = abs(cross2(edge, off)) / offLen;  // the edge's extent across the light
    float ea = r / dv;                          // r across, in units of the edge
    float top = r * length(edge + (h1 - h0) * off) / (dv * offLen);  // r beyond the shadowed edge, in b
    float b0 = h0 - ea * (h1 - h0) + top, b1 = h1 + ea * (h1 - h0) + top;
    if (dv >= 0.25 * length(edge) && b0 >= 0.0 && b1 >= 0.0) {
        q = vec2[4](quadPoint(f0, edge, off, -ea, 0.0), quadPoint(f0, edge, off, 1.0 + ea, 0.0),
                    quadPoint(f0, edge, off, 1.0 + ea, b1), quadPoint(f0, edge, off, -ea, b0));
        return;
    }
    // Nearly along the light: the rectangle along and across it, grown by r.
    vec2 u = off / offLen, v = vec2(-u.y, u.x);
    vec2 lo = vec2(1e30), hi = vec2(-1e30);
    for (int k = 0; k < 4; ++k) {
        vec2 c = vec2(dot(q[k], u), dot(q[k], v));
        lo = min(lo, c);
        hi = max(hi, c);
    }
    lo -= vec2(r);
    hi += vec2(r);
    q = vec2[4](lo.x * u + lo.y * v, hi.x * u + lo.y * v, hi.x * u + hi.y * v, lo.x * u + hi.y * v);
}

// Toward the eye along the view ray (no shift on screen): wins the depth
// test against the ground faces the quad lies on.
vec3 pullTowardEye(vec3 p) {
    if (frame.orthographic != 0u) return p - frame.viewDir * shadow.depthPullM;
    return frame.eye + (p - frame.eye) * (1.0 - shadow.depthPull);
}

// One corner of a tree's quad: the rectangle along the light that holds
// its crown's ellipse, its trunk's line and, when soft, their penumbra.
vec2 treeCorner(TreeShadow t, uint corner) {
    const float trunkRadius = TREE_TRUNK_RADIUS;
    float pen = shadow.penumbraPerMetre * t.height;
    vec2 across = vec2(-t.along.y, t.along.x);
    float sc = dot(t.centre, t.along), sf = dot(t.foot, t.along);
    float lo = min(sc - t.a, sf - trunkRadius) - pen, hi = sc + t.a + pen;
    float w = max(t.b, trunkRadius) + pen, c = dot(t.centre, across);
    float s = (corner == 1u || corner == 2u) ? hi : lo;
    float v = corner >= 2u ? c + w : c - w;
    return s * t.along + v * across;
}

void main() {
    uint slot = uint(gl_VertexIndex) / SHADOW_QUAD_CORNERS;
    uint corner = uint(gl_VertexIndex) % SHADOW_QUAD_CORNERS;
    EdgeList list = EdgeList(pc.edgeAddress);
    uint edge = shadow.source == SHADOW_SOURCE_CASTERS ? casters[slot] : slot;
    GpuEdge e = list.edges[edge];
    uint object = shadow.source == SHADOW_SOURCE_OBJECT_EDGES ? uint(gl_InstanceIndex) : e.building;
    if (object >= uint(objects.length())) {
        cull();
        return;
    }
    GpuObject o = objects[objects[object].identity];  // a part casts as its object (base, trees)
    float base = o.boxMin.z;
    if (isTreeEdge(o)) {
        if (!isTreeFirstEdge(o, edge)) {
            cull();
            return;
        }
        TreeShadow t = treeShadow(e, list.edges[edge + TREE_EDGE_BOTTOM], o);
        vec3 ground = vec3(treeCorner(t, corner), base);
        gl_Position = frame.viewProj * vec4(pullTowardEye(ground), 1.0);
        outGround = ground;
        outFeet = vec4(0.0);
        outHeights = vec2(0.0);
        outTree = vec4(t.centre, max(t.a, 1e-6), t.b);
        outTreeHeight = t.height;
        return;
    }
    CasterEdge c;
    if (shadow.source == SHADOW_SOURCE_CASTERS) {
        c = casterEdge(e, o);  // the command step has tested it
    } else if (!castsShadow(e, o, c)) {
        cull();
        return;
    }
    vec2 q[4];
    corners(c.p0.xy, c.p1.xy, c.h0, c.h1, shadow.penumbraPerMetre * max(c.h0, c.h1), q);
    vec3 ground = vec3(q[corner], base);
    gl_Position = frame.viewProj * vec4(pullTowardEye(ground), 1.0);
    outGround = ground;
    outFeet = vec4(c.p0.xy, c.p1.xy);
    outHeights = vec2(c.h0, c.h1);
    outTree = vec4(0.0);
    outTreeHeight = 0.0;
}
