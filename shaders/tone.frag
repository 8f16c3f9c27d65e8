#version 460
// Tone-shading pass, fragment stage: two- or three-tone shading by
// dot(N, L), the tone colours picked from a palette by semantic class
// (paper section 4: a few flat tones read better than smooth Lambert),
// tinted toward a loaded model's own colour where the face has one, with
// procedural windows on walls where the style asks for them.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
#include "tone_features.glsl"

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec3 inWorld;
layout(location = 2) flat in uint inMaterial;
layout(location = 3) flat in vec4 inHint;  // rgb: hint colour; a: 1 with a hint
layout(location = 4) flat in vec4 inWall;  // floors (0: no windows), floor px at unit depth, 1 / fade px
layout(location = 5) in vec3 inWallPos;    // bays along the wall, floors above the ground, view depth

layout(set = 0, binding = FRAME_BINDING_UNIFORMS, std140) readonly buffer Frame { FrameUniforms frame; };
layout(set = 0, binding = FRAME_BINDING_SHADOW_MAP) uniform sampler2DArrayShadow shadowMap;

layout(location = 0) out vec4 outColor;

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }  // Rec. 709, linear

// Model colour hint: the tone colour c keeps its luminance L and takes the
// hint's chroma, h * L / luminance(h) (neutral grey for a black hint);
// where that leaves [0, 1] it is desaturated toward grey L just enough to
// fit (luminance still L). The result is mixed with c by the strength s:
//   c' = mix(c, fit(h * L / max(luminance(h), eps)), s).
// Dark, mid and light tones keep their distinct luminances (at s = 1 the
// tones differ in L exactly as the palette's do), and fog applies after.
vec3 applyHint(vec3 c, vec3 h, float s) {
    float L = luminance(c);
    float lh = luminance(h);
    vec3 t = lh > 1e-4 ? h * (L / lh) : vec3(L);
    float m = max(t.r, max(t.g, t.b));
    if (m > 1.0) t = vec3(L) + (t - vec3(L)) * ((1.0 - L) / max(m - L, 1e-6));
    return mix(c, clamp(t, 0.0, 1.0), s);
}

// Shadow map (frame.shadowCascades > 0): whether another object hides this
// point from the light, in the first cascade whose slice of the view holds
// it. The point moves along its normal first (by a texel and a half of that
// cascade) and the depth is biased toward the light, so a face never
// shadows itself; the comparison sampler averages a 2x2 footprint.
bool hiddenFromLight(vec3 world, vec3 n) {
    float depth = dot(world - frame.eye, frame.viewDir);
    uint k = 0u;
    while (k + 1u < frame.shadowCascades && depth > frame.cascadeFar[k]) ++k;
    vec4 c = frame.lightViewProj[k] * vec4(world + n * frame.cascadeOffset[k], 1.0);
    vec3 p = c.xyz / c.w;
    vec2 uv = p.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return false;
    return texture(shadowMap, vec4(uv, float(k), p.z + frame.cascadeBias[k])) < 0.5;
}

bool receivesMapShadow(uint cls) { return cls == SURFACE_WALL || cls == SURFACE_ROOF || cls == SURFACE_WINDOW || cls == SURFACE_DOOR || cls == SURFACE_TREE; }

// The share of a pixel's footprint [x - w/2, x + w/2] inside [a, b] (a box filter).
float boxCover(float x, float w, float a, float b) {
    w = max(w, 1e-4);
    return clamp((min(x + 0.5 * w, b) - max(x - 0.5 * w, a)) / w, 0.0, 1.0);
}

// How much of this fragment is window (paper section 8, figure 9): rows of
// single windows (one per bay and floor), floor bands (each floor's row
// merged: the windows' average across the wall), or none, by the on-screen
// height of one floor. Each level fades in over windowFadePx above its
// threshold, and windows and bands cover the same share of a wall, so the
// look changes gradually as the camera moves. p: position in wall cells;
// fw: the pixel's footprint in cells (fwidth); where it nears a cell, the
// window's coverage turns into its average, so far walls do not alias.
float windowCover(vec3 p, vec2 fw, vec4 wall) {
    if (p.y < 0.0 || p.y >= wall.x) return 0.0;
    float floorPx = wall.y / max(p.z, 1e-6);
    float band = clamp((floorPx - frame.windowBandsPx) * wall.z, 0.0, 1.0);
    if (band <= 0.0) return 0.0;
    float single = clamp((floorPx - frame.windowsPx) * wall.z, 0.0, 1.0);
    vec3 shape = frame.windowShape.xyz;  // width (of a bay), height, sill (of a floor)
    float rows = boxCover(fract(p.y), fw.y, shape.z, shape.z + shape.y);
    rows = mix(rows, shape.y, clamp(2.0 * fw.y - 1.0, 0.0, 1.0));
    float columns = boxCover(fract(p.x), fw.x, 0.5 - 0.5 * shape.x, 0.5 + 0.5 * shape.x);
    columns = mix(columns, shape.x, clamp(2.0 * fw.x - 1.0, 0.0, 1.0));
    return rows * mix(shape.x * band, columns, single);
}

void main() {
    vec2 wallFootprint = vec2(0.0);
    if (kWindowCode) wallFootprint = fwidth(inWallPos.xy);  // in uniform control flow
    vec3 n = normalize(inNormal);
    float d = dot(n, frame.lightDir);
    uint tone;
    if (frame.toneLevels < 3u) {
        tone = d < frame.darkBelow ? 0u : 2u;   // two tones: dark and light
    } else {
        tone = d < frame.darkBelow ? 0u : (d < frame.lightAbove ? 1u : 2u);
    }
    uint cls = inMaterial & MATERIAL_CLASS_MASK;
    // Buildings shadow each other's faces: the dark tone, no realistic darkening.
    if (kShadowMapCode && tone > 0u && frame.shadowCascades > 0u && receivesMapShadow(cls) && hiddenFromLight(inWorld, n)) tone = 0u;
    uint row = cls;
    if ((inMaterial & MATERIAL_LANDMARK_BIT) != 0u) {
        if (cls == SURFACE_WALL) row = PALETTE_LANDMARK_WALL;
        else if (cls == SURFACE_ROOF) row = PALETTE_LANDMARK_ROOF;
    }
    vec3 c = frame.palette[row * 3u + tone].rgb;
    // inHint.a is 0 without a hint or at strength 0 (tone.vert): c unchanged.
    if (kHintCode && inHint.a > 0.0) c = applyHint(c, inHint.rgb, frame.hintStrength);
    if (kWindowCode && inWall.x > 0.0) {
        // Windows take the palette's "window" row in the wall's own tone.
        float cover = windowCover(inWallPos, wallFootprint, inWall);
        if (cover > 0.0) c = mix(c, frame.palette[SURFACE_WINDOW * 3u + tone].rgb, cover);
    }
    if (kFogCode && frame.fogStrength > 0.0) {
        // Linear aerial perspective: far things fade toward the fog colour.
        float dist = length(inWorld - frame.eye);
        float f = clamp((dist - frame.fogStart) / max(frame.fogEnd - frame.fogStart, 1e-3), 0.0, 1.0);
        c = mix(c, frame.fogColor.rgb, f * frame.fogStrength);
    }
    // The viewer's selection: its faces lean toward the highlight colour.
    if (frame.selectedObject != SELECTED_NONE && (inMaterial >> MATERIAL_BUILDING_SHIFT) == frame.selectedObject)
        c = mix(c, unpackUnorm4x8(frame.selectionColor).rgb, 0.55);
    outColor = vec4(c, 1.0);
}
