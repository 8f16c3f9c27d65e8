#version 460
// vedute-bench device probe, lit triangles: one dot(N, L), one colour.
layout(location = 0) in vec3 inNormal;
layout(location = 0) out vec4 outColor;
void main() {
    const vec3 light = normalize(vec3(0.3, 0.5, 0.8));
    const float lit = max(dot(normalize(inNormal), light), 0.0);
    outColor = vec4(vec3(0.2 + 0.8 * lit), 1.0);
}
