#version 460
// For tests/render/test_edge_lod.cpp only: the tier the edge pass gives each
// edge (edge_expand.glsl's strokeQuad(): the cull pass's word for its
// object, and with OBJECT_LOD_PER_EDGE edge_tier.glsl's edgeTier()), one
// thread per edge, written out for comparison with the CPU reference.
// Without height scaling (the test's cameras do not scale).
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std140) readonly buffer Frame { FrameUniforms frame; };
layout(set = 0, binding = 1, std140) readonly buffer Edges { EdgeUniforms style; };
layout(set = 0, binding = 2, std430) readonly buffer EdgeList { GpuEdge edges[]; };
layout(set = 0, binding = 3, std430) readonly buffer EdgeObject { uint edgeObject[]; };  // the object drawing edge i
layout(set = 0, binding = 4, std430) readonly buffer Lod { uint lodWords[]; };          // the cull pass's words
layout(set = 0, binding = 5, std430) writeonly buffer Tiers { uint tiers[]; };          // TIER_*

#include "edge_tier.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= edges.length()) return;
    uint word = lodWords[edgeObject[i]];
    uint tier = word & OBJECT_LOD_TIER_MASK;
    if (tier != TIER_CULLED && (style.flags & EDGE_FLAG_EDGE_TIERS) != 0u && (word & OBJECT_LOD_PER_EDGE) != 0u) {
        float fade;
        tier = edgeTier(edges[i].p0, edges[i].p1, fade);
    }
    tiers[i] = tier;
}
