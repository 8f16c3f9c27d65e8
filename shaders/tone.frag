#version 460
// Tone-shading pass, fragment stage: two- or three-tone shading by
// dot(N, L), the tone colours picked from a palette by semantic class
// (paper section 4: a few flat tones read better than smooth Lambert).
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec3 inWorld;
layout(location = 2) flat in uint inMaterial;

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };

layout(location = 0) out vec4 outColor;

void main() {
    vec3 n = normalize(inNormal);
    float d = dot(n, frame.lightDir.xyz);
    uint tone;
    if (frame.toneThresholds.z < 2.5) {
        tone = d < frame.toneThresholds.x ? 0u : 2u;   // two tones: dark and light
    } else {
        tone = d < frame.toneThresholds.x ? 0u : (d < frame.toneThresholds.y ? 1u : 2u);
    }
    uint cls = inMaterial & MATERIAL_CLASS_MASK;
    uint row = cls;
    if ((inMaterial & MATERIAL_LANDMARK_BIT) != 0u) {
        if (cls == SURFACE_WALL) row = PALETTE_LANDMARK_WALL;
        else if (cls == SURFACE_ROOF) row = PALETTE_LANDMARK_ROOF;
    }
    vec3 c = frame.palette[row * 3u + tone].rgb;
    if (frame.fogRange.z > 0.0) {
        // Linear aerial perspective: far things fade toward the fog colour.
        float dist = length(inWorld - frame.eye.xyz);
        float f = clamp((dist - frame.fogRange.x) / max(frame.fogRange.y - frame.fogRange.x, 1e-3), 0.0, 1.0);
        c = mix(c, frame.fogColor.rgb, f * frame.fogRange.z);
    }
    outColor = vec4(c, 1.0);
}
