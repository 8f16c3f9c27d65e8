// Shared by the cull pass's shaders (cull.comp, cull_scan.comp,
// cull_scatter.comp): bindings and the per-object decision.
#include "shared_types.h"

layout(set = 0, binding = 0, std140) uniform Cull { CullUniforms cull; };
layout(set = 0, binding = 1, std430) readonly buffer Objects { GpuObject objects[]; };
layout(set = 0, binding = 2, std430) buffer FaceCommands { uint faceCommands[]; };  // 5 words each
layout(set = 0, binding = 3, std430) buffer EdgeCommands { uint edgeCommands[]; };  // 4 words each
layout(set = 0, binding = 4, std430) buffer Counters { uint counters[]; };
layout(set = 0, binding = 5, std430) buffer ObjectLod { uint objectLod[]; };  // see OBJECT_LOD_FACES
layout(set = 0, binding = 6, std430) buffer Groups { uint groups[]; };  // [2g]: face, edge counts; [2G + 2g]: bases
layout(set = 0, binding = 7) uniform sampler2D depthPyramid;  // farthest depth per texel (see depth_pyramid.hpp)
layout(set = 0, binding = 8, std430) buffer Visibility { uint visibleLastFrame[]; };  // per object, kept across frames
layout(push_constant) uniform CullPush { uint phase; } cullPush;  // CULL_PHASE_*

// Late-phase face commands follow the early ones in the same buffer.
uint faceCommandBase() { return cullPush.phase == CULL_PHASE_LATE ? cull.counts.x : 0u; }
uint faceCounter() { return cullPush.phase == CULL_PHASE_LATE ? CULL_COUNTER_FACE_DRAWS_LATE : CULL_COUNTER_FACE_DRAWS; }

layout(set = 0, binding = 9, std430) readonly buffer Clusters { GpuCluster clusters[]; };
// Hierarchical culling's work area, C clusters in Gc = ceil(C / 64) groups:
// [0, C) objects of each cluster when visible (else 0), [C, C + Gc) per
// group, [C + Gc, C + 2Gc) group bases, then from C + 2Gc the objects of
// the visible clusters in object order (counters[CULL_COUNTER_LISTED] of them).
layout(set = 0, binding = 10, std430) buffer ClusterWork { uint clusterWork[]; };

bool hierarchical() { return (cull.counts.y & CULL_FLAG_HIERARCHICAL) != 0u; }
uint clusterGroups() { return (cull.counts.w + CULL_GROUP_SIZE - 1u) / CULL_GROUP_SIZE; }
uint groupIndex() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

// The object of this invocation (>= cull.counts.x: none). Flat: one thread
// per object. Hierarchical: one thread per listed object (those of the
// visible clusters), densely packed.
uint objectIndex() {
    uint k = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x + gl_GlobalInvocationID.x;
    if (!hierarchical()) return k;
    return k < counters[CULL_COUNTER_LISTED] ? clusterWork[cull.counts.w + 2u * clusterGroups() + k] : 0xffffffffu;
}
// Workgroups of the object dispatches (the deterministic scan's G).
uint objectGroups() {
    return hierarchical() ? (counters[CULL_COUNTER_LISTED] + CULL_GROUP_SIZE - 1u) / CULL_GROUP_SIZE : cull.counts.z;
}

bool sphereInside(vec3 c, float r) {
    for (int i = 0; i < 6; ++i)
        if (dot(cull.planes[i].xyz, c) + cull.planes[i].w < -r) return false;
    return true;
}

bool boxInside(vec3 lo, vec3 hi) {
    for (int i = 0; i < 6; ++i) {
        vec3 n = cull.planes[i].xyz;
        vec3 p = vec3(n.x >= 0.0 ? hi.x : lo.x, n.y >= 0.0 ? hi.y : lo.y, n.z >= 0.0 ? hi.z : lo.z);
        if (dot(n, p) + cull.planes[i].w < 0.0) return false;
    }
    return true;
}

void writeFaceCommand(uint slot, GpuObject o, uint i) {
    uint b = slot * 5u;
    faceCommands[b + 0u] = o.ranges.y;  // indexCount
    faceCommands[b + 1u] = 1u;          // instanceCount
    faceCommands[b + 2u] = o.ranges.x;  // firstIndex
    faceCommands[b + 3u] = 0u;          // vertexOffset
    faceCommands[b + 4u] = i;           // firstInstance: the object
}

void writeEdgeCommand(uint slot, GpuObject o, uint i) {
    uint b = slot * 4u;
    edgeCommands[b + 0u] = o.ranges.w * 6u;  // vertexCount
    edgeCommands[b + 1u] = 1u;
    edgeCommands[b + 2u] = o.ranges.z * 6u;  // firstVertex: edge = gl_VertexIndex / 6
    edgeCommands[b + 3u] = i;                // firstInstance: the object
}
