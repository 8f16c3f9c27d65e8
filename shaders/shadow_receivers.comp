#version 460
// Shadow map receivers (render/shadow_map_pass.hpp): one thread per object.
// An object whose faces the main view draws in this phase (its cull's
// OBJECT_LOD_FACES) marks, in every cascade its view depths reach, the
// cells of the receiver grid its box covers as the light sees it, grown by
// the lookup's reach (its normal offset and 2x2 filter), with how far
// from the light it reaches (SHADOW_RECEIVER_GRID). The cascades' culls
// then draw only casters above those cells: at street level, where the
// main view draws a few hundred objects, not every one in the light's box.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"
#include "height_scale.glsl"

layout(local_size_x = SHADOW_RECEIVER_GROUP) in;

layout(set = 0, binding = FRAME_BINDING_UNIFORMS, std140) readonly buffer Frame { FrameUniforms frame; };
layout(set = 1, binding = 0, std430) buffer Receivers { uint receivers[]; };  // SHADOW_RECEIVER_WORDS a cascade

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ObjectList { GpuObject objects[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer LodWords { uint words[]; };

layout(push_constant) uniform Push {
    uvec2 objectAddress;  // the scene's GpuObject records
    uvec2 lodAddress;     // the main view's cull: per-object LOD words of this phase
    uint objectCount;
    uint resolution;      // map texels per side
} pc;

vec3 corner(vec3 lo, vec3 hi, int k) {
    return vec3((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y, (k & 4) != 0 ? hi.z : lo.z);
}

void mark(uint cascade, vec3 lo, vec3 hi) {
    const mat4 m = frame.lightViewProj[cascade];
    vec2 a = vec2(1e30), b = vec2(-1e30);
    float farthest = 1e30;  // reversed Z: the smallest depth is the farthest from the light
    for (int k = 0; k < 8; ++k) {
        vec4 q = m * vec4(corner(lo, hi, k), 1.0);
        a = min(a, q.xy / q.w);
        b = max(b, q.xy / q.w);
        farthest = min(farthest, q.z / q.w);
    }
    // The lookup moves cascadeOffset metres along the normal (NDC per metre:
    // the rows of m; the texels need not be square) and filters 2x2 (a
    // texel each way: 2 / resolution).
    const float offset = frame.cascadeOffset[cascade];
    const vec2 grow = offset * vec2(length(vec3(m[0][0], m[1][0], m[2][0])), length(vec3(m[0][1], m[1][1], m[2][1]))) +
                      vec2(2.0 / float(pc.resolution) + 1e-4);
    a -= grow;
    b += grow;
    if (any(greaterThan(a, vec2(1.0))) || any(lessThan(b, vec2(-1.0)))) return;  // off the map: lit
    // Its depth likewise: the bias, the normal offset and a metre (NDC depth per metre: the z row).
    const float perMetre = length(vec3(m[0][2], m[1][2], m[2][2]));
    farthest -= frame.cascadeBias[cascade] + (offset + 1.0) * perMetre;
    const uint value = floatBitsToUint(max(2.0 - farthest, 0.0));  // ordered as uints only when not negative
    const int G = int(SHADOW_RECEIVER_GRID);
    const ivec2 ca = clamp(ivec2(floor((a * 0.5 + 0.5) * float(G))), ivec2(0), ivec2(G - 1));
    const ivec2 cb = clamp(ivec2(floor((b * 0.5 + 0.5) * float(G))), ivec2(0), ivec2(G - 1));
    const uint base = cascade * SHADOW_RECEIVER_WORDS;
    for (int y = ca.y; y <= cb.y; ++y)
        for (int x = ca.x; x <= cb.x; ++x) atomicMax(receivers[base + uint(y * G + x)], value);
    const int step = G / int(SHADOW_RECEIVER_COARSE), C = int(SHADOW_RECEIVER_COARSE);
    for (int y = ca.y / step; y <= cb.y / step; ++y)
        for (int x = ca.x / step; x <= cb.x / step; ++x) atomicMax(receivers[base + uint(G * G + y * C + x)], value);
}

void main() {
    const uint i = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * SHADOW_RECEIVER_GROUP + gl_GlobalInvocationID.x;
    if (i >= pc.objectCount || (LodWords(pc.lodAddress).words[i] & OBJECT_LOD_FACES) == 0u) return;
    GpuObject o = ObjectList(pc.objectAddress).objects[i];
    vec3 lo = o.boxMin, hi = o.boxMax;
    if (frame.heightScaled != 0u) {
        lo.z = scaleHeight(lo.z, o.ground, o.eave, frame.bodyScale, frame.roofScale);
        hi.z = scaleHeight(hi.z, o.ground, o.eave, frame.bodyScale, frame.roofScale);
    }
    // Its view depths, measured as tone.frag picks the cascade.
    float near = 1e30, far = -1e30;
    for (int k = 0; k < 8; ++k) {
        float d = dot(corner(lo, hi, k) - frame.eye, frame.viewDir);
        near = min(near, d);
        far = max(far, d);
    }
    const uint n = frame.shadowCascades;
    for (uint c = 0u; c < n; ++c) {
        bool beyondStart = c == 0u || far >= frame.cascadeFar[c - 1u] * 0.999;
        bool beforeEnd = c + 1u == n || near <= frame.cascadeFar[c] * 1.001;
        if (beyondStart && beforeEnd) mark(c, lo, hi);
    }
}
