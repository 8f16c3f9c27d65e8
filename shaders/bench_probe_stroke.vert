#version 460
// vedute-bench device probe (apps/bench/device_probes.cpp), stroke quads:
// the least a stroke pass does per quad: its two endpoints (in pixels)
// pulled from a storage buffer (quad = gl_VertexIndex / 6, corner =
// gl_VertexIndex % 6), expanded across the segment by half the width in
// screen space. Benchmark code, no engine pass uses it. The push constants
// never change during a run.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ProbeStrokes { vec4 ends[]; };  // xy, zw: endpoints
layout(push_constant) uniform Push {
    uvec2 strokes;
    vec2 pixelToNdc;  // 2 / viewport size
    float halfWidth;  // pixels
} pc;

void main() {
    const uint alongEnd[6] = uint[6](0u, 0u, 1u, 0u, 1u, 1u);
    const float side[6] = float[6](-1.0, 1.0, 1.0, -1.0, 1.0, -1.0);
    const uint corner = uint(gl_VertexIndex) % 6u;
    const vec4 e = ProbeStrokes(pc.strokes).ends[uint(gl_VertexIndex) / 6u];
    const vec2 along = normalize(e.zw - e.xy);
    const vec2 across = vec2(-along.y, along.x) * pc.halfWidth;
    const vec2 p = (alongEnd[corner] == 1u ? e.zw : e.xy) + across * side[corner];
    gl_Position = vec4(p * pc.pixelToNdc - 1.0, 0.5, 1.0);
}
