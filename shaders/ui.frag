#version 460
// The viewer's UI, fragment stage: the vertex colour times the font atlas
// (white glyphs with coverage in alpha), alpha-blended over the frame.
layout(set = 0, binding = 2) uniform sampler2D fontAtlas;

layout(location = 0) in vec2 inUv;
layout(location = 1) in vec4 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = inColor * texture(fontAtlas, inUv);
}
