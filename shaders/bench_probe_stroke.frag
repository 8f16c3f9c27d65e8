#version 460
// vedute-bench device probe, stroke quads: one constant ink, blended.
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(0.1, 0.1, 0.12, 0.6); }
