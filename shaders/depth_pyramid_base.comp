#version 460
// Depth pyramid (every level) from a single-sample depth buffer.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
layout(set = 0, binding = 0) uniform sampler2D depthImage;
float fetchFarthest(ivec2 p) { return texelFetch(depthImage, p, 0).r; }
#include "depth_pyramid_base.glsl"
