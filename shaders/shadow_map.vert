#version 460
// Shadow map pass: face positions seen from the light (depth only), for one cascade.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(location = 0) in vec3 inPos;

layout(set = 0, binding = FRAME_BINDING_UNIFORMS, std140) readonly buffer Frame { FrameUniforms frame; };
layout(push_constant) uniform Push { uint cascade; } pc;

void main() { gl_Position = frame.lightViewProj[pc.cascade] * vec4(inPos, 1.0); }
