#version 460
// Merged draws: the runs' commands (see cull_merge.glsl).
#extension GL_GOOGLE_include_directive : require
#include "cull_merge.glsl"
