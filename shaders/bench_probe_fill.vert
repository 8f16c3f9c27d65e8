#version 460
// vedute-bench device probe (apps/bench/device_probes.cpp), fill: every
// three vertices are one triangle that covers the whole screen, made from
// gl_VertexIndex alone (no vertex buffer, no transform). Benchmark code, no
// engine pass uses it.
void main() {
    const vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    gl_Position = vec4(corners[gl_VertexIndex % 3], 0.5, 1.0);
}
