#version 460
// Shadow pass, command step (GPU-driven frames): the cull pass's face
// commands say which objects are drawn this frame (firstInstance = the
// object); each becomes one draw of that object's casting edges as shadow
// quads, EDGE_QUAD_VERTICES vertices an edge, in the same slot, so the
// shadow draws take the face lists' counts (vkCmdDrawIndirectCount) and the
// cull shaders need no third list. One thread per command slot of the lists.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"

layout(local_size_x = CULL_GROUP_SIZE) in;

layout(set = 0, binding = 0, std430) readonly buffer FaceCommands { uint faceCommands[]; };
layout(set = 0, binding = 1, std430) readonly buffer Counters { uint counters[]; };
layout(set = 0, binding = 2, std430) readonly buffer Objects { GpuObject objects[]; };
layout(set = 0, binding = 3, std430) writeonly buffer ShadowCommands { uint commands[]; };
layout(set = 0, binding = 4, std140) readonly buffer Shadow { ShadowUniforms shadow; };
// Per object, from its firstEdge: the indices of its edges that cast.
layout(set = 0, binding = 5, std430) writeonly buffer Casters { uint casters[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EdgeList { GpuEdge edges[]; };

layout(push_constant) uniform Push {
    uint lists;         // 1: the single (or early) phase's list; 2: and the late phase's
    uint listSize;      // command slots per list (CULL_LATE_FACE_FIRST of the object count)
    uvec2 edgeAddress;  // the edge buffer
} pc;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }
#include "height_scale.glsl"
#include "shadow_caster.glsl"

void main() {
    uint k = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * CULL_GROUP_SIZE + gl_GlobalInvocationID.x;
    uint list = k / pc.listSize;
    if (list >= pc.lists) return;
    uint count = counters[list == 0u ? CULL_COUNTER_FACE_DRAWS : CULL_COUNTER_FACE_DRAWS_LATE];
    if (k - list * pc.listSize >= count) return;
    uint object = faceCommands[k * FACE_COMMAND_WORDS + FACE_COMMAND_OBJECT];
    GpuObject o = objects[object];
    // Its casting edges, packed from its firstEdge (an object is in one list
    // at most, so the ranges never overlap): the others would only be
    // degenerate triangles, and vertices are lavapipe's dearest work here.
    EdgeList edges = EdgeList(pc.edgeAddress);
    uint n = 0u;
    for (uint e = o.firstEdge; e < o.firstEdge + o.edgeCount; ++e) {
        CasterEdge c;
        if (castsShadow(edges.edges[e], o, c)) casters[o.firstEdge + n++] = e;
    }
    uint b = k * EDGE_COMMAND_WORDS;
    commands[b + 0u] = n * EDGE_QUAD_VERTICES;             // vertexCount
    commands[b + 1u] = 1u;                                 // instanceCount
    commands[b + 2u] = o.firstEdge * EDGE_QUAD_VERTICES;   // firstVertex: caster slot = gl_VertexIndex / 6
    commands[b + 3u] = object;                             // firstInstance: the object
}
