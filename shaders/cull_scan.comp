#version 460
// Deterministic cull, step 2: one workgroup turns the per-workgroup face and
// edge counts into exclusive prefix sums (each group's first command slot)
// and writes the totals, the draw counts of the indirect-count draws.
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = 256) in;

shared uvec2 partial[256];

void main() {
    uint t = gl_LocalInvocationIndex;
    uint G = objectGroups();
    uint per = (G + 255u) / 256u;
    uint begin = min(t * per, G), end = min(begin + per, G);
    uvec2 sum = uvec2(0u);
    for (uint g = begin; g < end; ++g) sum += uvec2(groups[CULL_GROUP_SUMS(g)], groups[CULL_GROUP_SUMS(g) + 1u]);
    partial[t] = sum;
    barrier();
    if (t == 0u) {  // 256 entries: a serial exclusive scan is cheap and exact
        uvec2 run = uvec2(0u);
        for (uint k = 0u; k < 256u; ++k) {
            uvec2 v = partial[k];
            partial[k] = run;
            run += v;
        }
        counters[faceCounter()] = run.x;
        if (cullPush.phase != CULL_PHASE_EARLY) counters[CULL_COUNTER_EDGE_DRAWS] = run.y;
    }
    barrier();
    uvec2 run = partial[t];
    for (uint g = begin; g < end; ++g) {
        groups[CULL_GROUP_BASES(G, g)] = run.x;
        groups[CULL_GROUP_BASES(G, g) + 1u] = run.y;
        run += uvec2(groups[CULL_GROUP_SUMS(g)], groups[CULL_GROUP_SUMS(g) + 1u]);
    }
}
