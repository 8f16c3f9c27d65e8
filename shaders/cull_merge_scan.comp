#version 460
// Merged face draws, deterministic mode, step 2: one workgroup turns the
// per-workgroup run counts into exclusive prefix sums (each workgroup's
// first merged command) and writes the total, the merged draw count.
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = 256) in;

shared uint partial[256];

void main() {
    uint t = gl_LocalInvocationIndex;
    uint G = objectGroups();
    uint per = (G + 255u) / 256u;
    uint begin = min(t * per, G), end = min(begin + per, G);
    uint sum = 0u;
    for (uint g = begin; g < end; ++g) sum += groups[CULL_GROUP_MERGE_SUMS(G, g)];
    partial[t] = sum;
    barrier();
    if (t == 0u) {  // 256 entries: a serial exclusive scan is cheap and exact
        uint run = 0u;
        for (uint k = 0u; k < 256u; ++k) {
            uint v = partial[k];
            partial[k] = run;
            run += v;
        }
        counters[cullPush.phase == CULL_PHASE_LATE ? CULL_COUNTER_MERGED_FACE_DRAWS_LATE
                                                   : CULL_COUNTER_MERGED_FACE_DRAWS] = run;
    }
    barrier();
    uint run = partial[t];
    for (uint g = begin; g < end; ++g) {
        groups[CULL_GROUP_MERGE_BASES(G, g)] = run;
        run += groups[CULL_GROUP_MERGE_SUMS(G, g)];
    }
}
