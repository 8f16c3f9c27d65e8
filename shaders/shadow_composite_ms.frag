#version 460
// Shadow pass, composite, multisampled target (see shadow_composite.glsl).
#extension GL_GOOGLE_include_directive : require
#define MULTISAMPLED
#include "shadow_composite.glsl"
