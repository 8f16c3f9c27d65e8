#version 460
// Shadow pass, after the command step (GPU-driven frames): the frame's
// casters as indexed draws of at most SHADOW_DRAW_QUADS quads each (the
// index buffer holds that many; each draw's vertexOffset moves it along
// the caster list), and their count, for one vkCmdDrawIndexedIndirectCount.
// One workgroup.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

#define SHADOW_DRAW_QUADS 65536u  // render/shadow_pass.cpp: kDrawQuads

layout(local_size_x = CULL_GROUP_SIZE) in;

// casterCount (the command step's), drawCount, two words of padding, then
// VkDrawIndexedIndirectCommands (5 words each).
layout(set = 0, binding = 3, std430) buffer ShadowDraw {
    uint casterCount, drawCount, pad0, pad1;
    uint commands[];
} draw;
layout(set = 0, binding = 5, std430) readonly buffer Casters { uint casters[]; };  // its length: the most casters

void main() {
    uint n = min(draw.casterCount, uint(casters.length()));
    uint draws = (n + SHADOW_DRAW_QUADS - 1u) / SHADOW_DRAW_QUADS;
    for (uint k = gl_LocalInvocationID.x; k < draws; k += CULL_GROUP_SIZE) {
        uint first = k * SHADOW_DRAW_QUADS, b = k * 5u;
        draw.commands[b + 0u] = min(SHADOW_DRAW_QUADS, n - first) * 6u;  // indexCount (SHADOW_QUAD_INDICES a quad)
        draw.commands[b + 1u] = 1u;                                      // instanceCount
        draw.commands[b + 2u] = 0u;                                      // firstIndex
        draw.commands[b + 3u] = first * 4u;  // vertexOffset (SHADOW_QUAD_CORNERS a quad): slot = gl_VertexIndex / 4
        draw.commands[b + 4u] = 0u;          // firstInstance
    }
    if (gl_LocalInvocationID.x == 0u) draw.drawCount = draws;
}
