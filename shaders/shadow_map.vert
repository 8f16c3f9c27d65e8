#version 460
// Shadow map pass: face positions seen from the light (depth only), for one
// cascade; heights scaled as the tone pass scales them (height_scale.glsl),
// so shadows on faces match the buildings drawn.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"
#include "height_scale.glsl"

layout(location = 0) in vec3 inPos;
layout(location = 1) in uint inMaterial;

layout(set = 0, binding = FRAME_BINDING_UNIFORMS, std140) readonly buffer Frame { FrameUniforms frame; };

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ObjectList { GpuObject objects[]; };

layout(push_constant) uniform Push {
    uvec2 objectAddress;  // the scene's GpuObject records
    uint objectCount;
    uint cascade;         // which cascade's view
} pc;

void main() {
    vec3 pos = inPos;
    uint object = inMaterial >> MATERIAL_BUILDING_SHIFT;
    if (frame.heightScaled != 0u && object < pc.objectCount) {
        GpuObject o = ObjectList(pc.objectAddress).objects[object];
        pos = scalePoint(inPos, o.ground, o.eave, frame.bodyScale, frame.roofScale);
    }
    gl_Position = frame.lightViewProj[pc.cascade] * vec4(pos, 1.0);
}
