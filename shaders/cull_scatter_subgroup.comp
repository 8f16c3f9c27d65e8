#version 460
// Deterministic cull, step 3, with subgroup arithmetic: the rank is the
// exclusive sum within the subgroup plus the totals of the subgroups before
// it (a handful of shared reads instead of up to 63).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

shared uvec2 subgroupTotal[CULL_GROUP_SIZE];  // enough for subgroups of one invocation

uvec2 ranks(bool faces, bool edges) {
    uvec2 f = uvec2(faces ? 1u : 0u, edges ? 1u : 0u);
    uvec2 before = subgroupExclusiveAdd(f);
    uvec2 total = subgroupAdd(f);
    if (subgroupElect()) subgroupTotal[gl_SubgroupID] = total;
    barrier();
    for (uint s = 0u; s < gl_SubgroupID; ++s) before += subgroupTotal[s];
    return before;
}

#include "cull_scatter.glsl"
