#version 460
// Screen-space edge detection on single-sample depth (see screen_edges.glsl).
#extension GL_GOOGLE_include_directive : require
#include "screen_edges.glsl"
