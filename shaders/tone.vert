#version 460
// Tone-shading pass, vertex stage: positions, flat normals and a packed
// material word per vertex (faces are flat, so vertices are per face).
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(location = 0) in vec3 inPos;
layout(location = 1) in vec4 inNormal;   // snorm8x4
layout(location = 2) in uint inMaterial;

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec3 outWorld;
layout(location = 2) flat out uint outMaterial;

void main() {
    gl_Position = frame.viewProj * vec4(inPos, 1.0);
    outNormal = inNormal.xyz;
    outWorld = inPos;
    outMaterial = inMaterial;
}
