#version 460
// Hierarchical culling, step 2: one workgroup turns the listed objects per
// cluster group into exclusive prefix sums, and writes the total and the
// indirect dispatch of the object passes (64 listed objects a workgroup,
// spread over y past 65,535 workgroups).
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = 256) in;

shared uint partial[256];

void main() {
    uint t = gl_LocalInvocationIndex;
    uint C = cull.clusterCount, G = clusterGroups();
    uint per = (G + 255u) / 256u;
    uint begin = min(t * per, G), end = min(begin + per, G);
    uint sum = 0u;
    for (uint g = begin; g < end; ++g) sum += clusterWork[CLUSTER_WORK_SUMS(C) + g];
    partial[t] = sum;
    barrier();
    if (t == 0u) {
        uint run = 0u;
        for (uint k = 0u; k < 256u; ++k) {
            uint v = partial[k];
            partial[k] = run;
            run += v;
        }
        counters[CULL_COUNTER_LISTED] = run;
        uint groups = CULL_GROUPS(run);
        uint x = min(groups, 65535u);
        counters[CULL_COUNTER_DISPATCH] = x;
        counters[CULL_COUNTER_DISPATCH + 1] = x == 0u ? 1u : (groups + x - 1u) / x;
        counters[CULL_COUNTER_DISPATCH + 2] = 1u;
    }
    barrier();
    uint run = partial[t];
    for (uint g = begin; g < end; ++g) {
        uint v = clusterWork[CLUSTER_WORK_SUMS(C) + g];
        clusterWork[CLUSTER_WORK_BASES(C) + g] = run;
        run += v;
    }
}
