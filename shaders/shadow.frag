#version 460
// Shadow pass, mask stage, hard and hatched shadows (see shadow_mask.glsl).
#extension GL_GOOGLE_include_directive : require
#include "shadow_mask.glsl"
