#version 460
// Hierarchical culling, step 3: each visible cluster lists its objects at
// its group's base plus the objects of the visible clusters before it in
// the group: the list is in object order, so the commands stay in order.
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

void main() {
    uint C = cull.clusterCount;
    uint c = groupIndex() * CULL_GROUP_SIZE + gl_LocalInvocationIndex;
    if (c >= C || clusterWork[c] == 0u) return;
    uint at = clusterWork[CLUSTER_WORK_BASES(C) + c / CULL_GROUP_SIZE];
    for (uint k = c - c % CULL_GROUP_SIZE; k < c; ++k) at += clusterWork[k];  // earlier clusters of the group
    uint first = clusters[c].firstObject, count = clusters[c].objectCount;
    for (uint j = 0u; j < count; ++j) clusterWork[CLUSTER_WORK_LISTED(C) + at + j] = first + j;
}
