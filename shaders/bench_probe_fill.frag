#version 460
// vedute-bench device probe, fill: one constant colour.
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(0.55, 0.6, 0.65, 1.0); }
