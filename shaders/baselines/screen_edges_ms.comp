#version 460
// Screen-space edge detection on sample 0 of multisampled depth (see screen_edges.glsl).
#extension GL_GOOGLE_include_directive : require
#define MULTISAMPLED 1
#include "screen_edges.glsl"
