#version 460
// Edge pass, fragment stage: three stroke textures along the stroke — the
// start cap, the middle repeated every `period` pixels (never stretched),
// the end cap — from one texture array (no descriptor indexing on lavapipe).
#extension GL_GOOGLE_include_directive : require
#include "edge_common.glsl"

layout(set = 1, binding = 1) uniform sampler2DArray strokes;

layout(location = 0) noperspective in float inAlong;
layout(location = 1) noperspective in float inAcross;
layout(location = 2) flat in float inLength;
layout(location = 3) flat in vec4 inColor;
layout(location = 4) flat in uint inMiddleOnly;

layout(location = 0) out vec4 outColor;

void main() {
    float L = inLength;
    float s = clamp(inAlong, 0.0, L);
    float texel = 1.0 / float(textureSize(strokes, 0).x);
    bool middleOnly = inMiddleOnly != 0u;
    float cap = middleOnly ? 0.0 : min(style.capLengthPx, 0.5 * L);
    float base = style.firstLayer;
    vec3 tc;
    if (s < cap) {
        tc = vec3(clamp(s / cap, 0.5 * texel, 1.0 - 0.5 * texel), inAcross, base);
    } else if (s > L - cap) {
        tc = vec3(clamp((s - (L - cap)) / cap, 0.5 * texel, 1.0 - 0.5 * texel), inAcross, base + 2.0);
    } else {
        tc = vec3((s - cap) / max(style.periodPx, 1.0), inAcross, base + 1.0);  // repeats (sampler wraps u)
    }
    vec4 t = textureLod(strokes, tc, 0.0);
    float a = t.a * inColor.a;
    if (pc.hiddenPass != 0u) {
        a *= style.hiddenAlpha;
        if (style.hiddenDashPx > 0.0 && fract(inAlong / style.hiddenDashPx) > 0.5) discard;
    }
    if (a < 0.004) discard;
    outColor = vec4(inColor.rgb * t.rgb, a);
}
