#version 460
// Screen-space edges, composite: blends the detected edge colour (written
// by screen_edges.comp) over the tone-shaded pixels.
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D edgeImage;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 e = imageLoad(edgeImage, ivec2(gl_FragCoord.xy));
    if (e.a <= 0.0) discard;
    outColor = e;
}
