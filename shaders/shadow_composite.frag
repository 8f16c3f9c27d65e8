#version 460
// Shadow pass, composite, single-sampled target (see shadow_composite.glsl).
#extension GL_GOOGLE_include_directive : require
#include "shadow_composite.glsl"
