#version 460
// Depth pyramid (every level) from a multisampled depth buffer: level 0 takes the farthest sample.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
layout(set = 0, binding = 0) uniform sampler2DMS depthImage;
float fetchFarthest(ivec2 p) {
    float d = 1.0;
    for (int s = 0; s < textureSamples(depthImage); ++s) d = min(d, texelFetch(depthImage, p, s).r);
    return d;
}
#include "depth_pyramid_base.glsl"
