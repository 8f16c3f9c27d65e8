#version 460
// Deterministic cull, step 3, for devices without subgroup arithmetic: ranks
// by counting the flags of the invocations before this one in shared memory.
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

shared uint faceFlag[CULL_GROUP_SIZE], edgeFlag[CULL_GROUP_SIZE];

uvec2 ranks(bool faces, bool edges) {
    uint t = gl_LocalInvocationIndex;
    faceFlag[t] = faces ? 1u : 0u;
    edgeFlag[t] = edges ? 1u : 0u;
    barrier();
    uvec2 r = uvec2(0u);
    if (faces || edges)
        for (uint k = 0u; k < t; ++k) r += uvec2(faceFlag[k], edgeFlag[k]);
    return r;
}

#include "cull_scatter.glsl"
