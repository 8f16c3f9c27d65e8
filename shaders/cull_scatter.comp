#version 460
// Deterministic cull, step 3: every visible object writes its commands at
// its group's base plus its rank among the visible objects before it in the
// group: commands end up in object order, the same every run.
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

shared uint faceFlag[CULL_GROUP_SIZE], edgeFlag[CULL_GROUP_SIZE];

void main() {
    uint i = objectIndex();
    uint t = gl_LocalInvocationIndex;
    uint lod = i < cull.counts.x ? objectLod[i] : TIER_CULLED;
    bool faces = (lod & OBJECT_LOD_FACES) != 0u;
    bool edges = (lod & 3u) != TIER_CULLED;
    faceFlag[t] = faces ? 1u : 0u;
    edgeFlag[t] = edges ? 1u : 0u;
    barrier();
    if (!faces && !edges) return;
    uint rankF = 0u, rankE = 0u;
    for (uint k = 0u; k < t; ++k) { rankF += faceFlag[k]; rankE += edgeFlag[k]; }
    uint g = groupIndex(), G = objectGroups();
    GpuObject o = objects[i];
    if (faces) writeFaceCommand(faceCommandBase() + groups[2u * G + 2u * g] + rankF, o, i);
    if (edges) writeEdgeCommand(groups[2u * G + 2u * g + 1u] + rankE, o, i);
}
