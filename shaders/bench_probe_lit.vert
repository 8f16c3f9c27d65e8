#version 460
// vedute-bench device probe (apps/bench/device_probes.cpp), lit triangles:
// the least a face pass does per vertex: position and normal from a vertex
// buffer, one matrix (read from a buffer, so lavapipe cannot fold it into
// the shader) and the normal passed on. Benchmark code, no engine pass uses it.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ProbeTransform { mat4 viewProj; };
layout(push_constant) uniform Push { uvec2 transform; } pc;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 outNormal;

void main() {
    gl_Position = ProbeTransform(pc.transform).viewProj * vec4(inPosition, 1.0);
    outNormal = inNormal;
}
