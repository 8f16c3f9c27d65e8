#version 460
// Shadow pass, mask stage, soft shadows (see shadow_mask.glsl).
#extension GL_GOOGLE_include_directive : require
#define SHADOW_MASK_SOFT
#include "shadow_mask.glsl"
