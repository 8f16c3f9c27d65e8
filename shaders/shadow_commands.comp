#version 460
// Shadow pass, command step (GPU-driven frames): the cull pass's face
// commands say which objects are drawn this frame (firstInstance = the
// object); each becomes one draw of that object's edges as shadow quads,
// EDGE_QUAD_VERTICES vertices an edge, in the same slot, so the shadow draws
// take the face lists' counts (vkCmdDrawIndirectCount) and the cull shaders
// need no third list. One thread per command slot of the lists.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(local_size_x = CULL_GROUP_SIZE) in;

layout(set = 0, binding = 0, std430) readonly buffer FaceCommands { uint faceCommands[]; };
layout(set = 0, binding = 1, std430) readonly buffer Counters { uint counters[]; };
layout(set = 0, binding = 2, std430) readonly buffer Objects { GpuObject objects[]; };
layout(set = 0, binding = 3, std430) writeonly buffer ShadowCommands { uint commands[]; };

layout(push_constant) uniform Push {
    uint lists;     // 1: the single (or early) phase's list; 2: and the late phase's
    uint listSize;  // command slots per list (CULL_LATE_FACE_FIRST of the object count)
} pc;

void main() {
    uint k = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * CULL_GROUP_SIZE + gl_GlobalInvocationID.x;
    uint list = k / pc.listSize;
    if (list >= pc.lists) return;
    uint count = counters[list == 0u ? CULL_COUNTER_FACE_DRAWS : CULL_COUNTER_FACE_DRAWS_LATE];
    if (k - list * pc.listSize >= count) return;
    uint object = faceCommands[k * FACE_COMMAND_WORDS + FACE_COMMAND_OBJECT];
    GpuObject o = objects[object];
    uint b = k * EDGE_COMMAND_WORDS;
    commands[b + 0u] = o.edgeCount * EDGE_QUAD_VERTICES;  // vertexCount
    commands[b + 1u] = 1u;                                 // instanceCount
    commands[b + 2u] = o.firstEdge * EDGE_QUAD_VERTICES;   // firstVertex: edge = gl_VertexIndex / 6
    commands[b + 3u] = object;                             // firstInstance: the object
}
