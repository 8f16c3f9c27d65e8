#version 460
// Shadow pass, once per scene (GPU-driven frames): each object's edges that
// may ever cast a ground shadow, whatever the light and height scaling,
// listed in place of its edge range (candidates[firstEdge + i], i <
// counts[object]), so the command step tests only those each frame. Left
// out: vertical edges (their quad has no area under any light: height
// scaling moves only z) and edges at the object's base (their height above
// it stays 0: scaling keeps points at or below `ground` there); a tree keeps
// its first edge (it casts one quad). A box's 12 edges become its 4 roof
// edges. One thread an object.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"

layout(local_size_x = CULL_GROUP_SIZE) in;

layout(set = 0, binding = 0, std430) readonly buffer Objects { GpuObject objects[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Candidates { uint candidates[]; };
layout(set = 0, binding = 2, std430) writeonly buffer Counts { uint counts[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EdgeList { GpuEdge edges[]; };

layout(push_constant) uniform Push {
    uint objectCount;
    uint pad;
    uvec2 edgeAddress;  // the edge buffer
} pc;

// False when the shadow pass's castsShadow() (shadow_caster.glsl) is false
// for this edge under every light and height scaling.
bool mayCast(GpuEdge e, GpuObject o) {
    if (e.p0.x == e.p1.x && e.p0.y == e.p1.y) return false;  // vertical
    // At or below `ground`, which is not above the base: scaled, still there.
    return !(o.ground <= o.boxMin.z && max(e.p0.z, e.p1.z) <= o.ground);
}

void main() {
    uint k = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * CULL_GROUP_SIZE + gl_GlobalInvocationID.x;
    if (k >= pc.objectCount) return;
    GpuObject o = objects[k];
    if ((o.flags & OBJECT_FLAG_SPLIT) != 0u) {  // its parts list its edges
        counts[k] = 0u;
        return;
    }
    o.boxMin.z = objects[o.identity].boxMin.z;  // a part's heights count from its object's base
    uint n = 0u, end = min(o.firstEdge + o.edgeCount, uint(candidates.length()));
    EdgeList edges = EdgeList(pc.edgeAddress);
    if ((o.flags & OBJECT_FLAG_TREES) != 0u) {
        for (uint e = o.firstEdge; e < end; e += TREE_EDGES) candidates[o.firstEdge + n++] = e;
    } else {
        for (uint e = o.firstEdge; e < end; ++e)
            if (mayCast(edges.edges[e], o)) candidates[o.firstEdge + n++] = e;
    }
    counts[k] = n;
}
