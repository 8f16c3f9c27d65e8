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
// [clusterEarlyBase() + c]: 1 when an object of cluster c was drawn in the early phase.
uint clusterEarlyBase() { return cull.counts.w + 2u * clusterGroups() + cull.counts.x; }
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

// Hi-Z test: true when the box is certainly behind what the pyramid holds.
// The box is first pulled toward the eye by the strokes' depth bias (their
// endpoints move that far), so an occluded object never has visible strokes.
bool occluded(vec3 lo, vec3 hi) {
    bool ortho = (cull.counts.y & CULL_FLAG_ORTHO) != 0u;
    vec2 uvMin = vec2(1.0), uvMax = vec2(0.0);
    float nearest = 0.0;  // reversed Z: the largest depth is the nearest
    for (int k = 0; k < 8; ++k) {
        vec3 c = vec3((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y, (k & 4) != 0 ? hi.z : lo.z);
        if (ortho) {
            c -= cull.viewDir.xyz * cull.occlusion.y;
        } else {
            float d = max(length(c - cull.eye.xyz), 1e-3);
            c = cull.eye.xyz + (c - cull.eye.xyz) * max(1.0 - cull.occlusion.x - cull.occlusion.y / d, 0.0);
        }
        vec4 clip = cull.viewProj * vec4(c, 1.0);
        if (clip.w <= 1e-6) return false;  // crosses the eye plane: never occluded
        vec3 ndc = clip.xyz / clip.w;
        if (ndc.z >= 1.0) return false;    // reaches the near plane
        uvMin = min(uvMin, ndc.xy * 0.5 + 0.5);
        uvMax = max(uvMax, ndc.xy * 0.5 + 0.5);
        nearest = max(nearest, ndc.z);
    }
    uvMin = clamp(uvMin, 0.0, 1.0);
    uvMax = clamp(uvMax, 0.0, 1.0);
    vec2 base = cull.occlusion.zw;
    vec2 size = (uvMax - uvMin) * base;
    // The level where the footprint spans at most 2x2 texels.
    int level = int(ceil(log2(max(max(size.x, size.y), 1.0))));
    level = clamp(level, 0, int(cull.viewDir.w) - 1);
    // Level size from the base, not textureSize(): llvmpipe (Mesa 22.3)
    // answers textureSize(sampler, lod) with the base size for every lod.
    ivec2 dim = max(ivec2(base) >> level, ivec2(1));
    ivec2 a = clamp(ivec2(floor(uvMin * vec2(dim))), ivec2(0), dim - 1);
    ivec2 b = clamp(ivec2(floor(uvMax * vec2(dim))), ivec2(0), dim - 1);
    float farthest = 1.0;
    for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) farthest = min(farthest, texelFetch(depthPyramid, ivec2(x, y), level).r);
    return nearest < farthest;
}
