#version 460
// The viewer's UI (engine/ui/ui_pass.hpp), vertex stage: Dear ImGui's
// vertices pulled from a storage buffer (ImDrawVert: pos.xy, uv.xy, rgba8
// as five words), placed by the display's scale and offset. The one vec4 of
// per-frame constants is the pass's own (a read-only std140 storage buffer,
// as FrameUniforms: lavapipe recompiles for changed uniform values).
layout(set = 0, binding = 0, std140) readonly buffer UiFrame {
    vec4 scaleOffset;  // xy: points to clip scale; zw: offset
};
layout(set = 0, binding = 1, std430) readonly buffer UiVertices {
    uint words[];
};

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec4 outColor;

vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

void main() {
    const uint base = uint(gl_VertexIndex) * 5u;
    const vec2 pos = vec2(uintBitsToFloat(words[base]), uintBitsToFloat(words[base + 1u]));
    outUv = vec2(uintBitsToFloat(words[base + 2u]), uintBitsToFloat(words[base + 3u]));
    const vec4 c = unpackUnorm4x8(words[base + 4u]);
    // ImGui's colours are sRGB; the target is linear.
    outColor = vec4(srgbToLinear(c.rgb), c.a);
    gl_Position = vec4(pos * scaleOffset.xy + scaleOffset.zw, 0.0, 1.0);
}
