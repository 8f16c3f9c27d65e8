#version 460
// Depth pyramid level k from level k - 1: the farthest (minimum, reversed Z)
// of the 2x2 texels below; levels halve exactly (power-of-two base), and a
// dimension already at 1 texel stays 1.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(local_size_x = PYRAMID_GROUP_SIZE, local_size_y = PYRAMID_GROUP_SIZE) in;
layout(set = 0, binding = 0) uniform sampler2D src;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D dst;
layout(push_constant) uniform Push { PyramidPush push; };

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= push.dstSize.x || p.y >= push.dstSize.y) return;
    ivec2 maxSrc = ivec2(push.srcSize) - 1;
    ivec2 s = ivec2(p * 2u);
    float d = min(min(texelFetch(src, min(s, maxSrc), 0).r, texelFetch(src, min(s + ivec2(1, 0), maxSrc), 0).r),
                  min(texelFetch(src, min(s + ivec2(0, 1), maxSrc), 0).r, texelFetch(src, min(s + ivec2(1, 1), maxSrc), 0).r));
    imageStore(dst, ivec2(p), vec4(d));
}
