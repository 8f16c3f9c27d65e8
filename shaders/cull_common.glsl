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

uint objectIndex() {
    return gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x + gl_GlobalInvocationID.x;
}
uint groupIndex() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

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
