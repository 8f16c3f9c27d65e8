#version 460
// Tone-shading pass, vertex stage: positions, flat normals and a packed
// material word per vertex (faces are flat, so vertices are per face), and
// the face's colour hint: the 4th byte of the normal (attribute 3 reads the
// same bytes unsigned), looked up in the scene's hint table.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"

layout(location = 0) in vec3 inPos;
layout(location = 1) in vec4 inNormal;   // snorm8x4 (w: not a normal component)
layout(location = 2) in uint inMaterial;
layout(location = 3) in uvec4 inNormalBytes;  // the normal's bytes; w: colour hint index (0 none)

layout(set = 0, binding = 0, std140) readonly buffer Frame { FrameUniforms frame; };

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer HintTable { vec4 colors[HINT_TABLE_SIZE]; };

layout(push_constant) uniform Push {
    uvec2 hintAddress;  // device address of the scene's HINT_TABLE_SIZE vec4 hint colours
} pc;

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec3 outWorld;
layout(location = 2) flat out uint outMaterial;
layout(location = 3) flat out vec4 outHint;  // rgb: hint colour (linear); a: 1 with a hint, 0 without

void main() {
    gl_Position = frame.viewProj * vec4(inPos, 1.0);
    outNormal = inNormal.xyz;
    outWorld = inPos;
    outMaterial = inMaterial;
    uint hint = inNormalBytes.w;
    outHint = vec4(0.0);
    if (hint != 0u && frame.hintStrength > 0.0) outHint = vec4(HintTable(pc.hintAddress).colors[hint].rgb, 1.0);
}
