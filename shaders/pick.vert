#version 460
// Pick pass (render/pick_pass.hpp), vertex stage: the tone pass's positions
// (heights scaled as tone.vert scales them), then the projection stretched
// so that the picked pixel of the target is the whole 1 x 1 viewport: the
// rasterizer's one sample lands where the target's pixel centre is.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"
#include "height_scale.glsl"

layout(location = 0) in vec3 inPos;
layout(location = 1) in uint inMaterial;

layout(set = 0, binding = FRAME_BINDING_UNIFORMS, std140) readonly buffer Frame { FrameUniforms frame; };

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ObjectList { GpuObject objects[]; };
// xy: the target's size in pixels; zw: the picked pixel's centre (NDC).
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer PickWindow { vec4 window; };

layout(push_constant) uniform Push {
    uvec2 objectAddress;  // the scene's GpuObject records
    uint objectCount;
    uint pad;
    uvec2 windowAddress;  // this frame slot's PickWindow
} pc;

layout(location = 0) flat out uint outObject;

void main() {
    vec3 pos = inPos;
    uint object = inMaterial >> MATERIAL_BUILDING_SHIFT;
    if (frame.heightScaled != 0u && object < pc.objectCount) {
        GpuObject o = ObjectList(pc.objectAddress).objects[object];
        pos = scalePoint(inPos, o.ground, o.eave, frame.bodyScale, frame.roofScale);
    }
    vec4 c = frame.viewProj * vec4(pos, 1.0);
    vec4 w = PickWindow(pc.windowAddress).window;
    gl_Position = vec4((c.xy - w.zw * c.w) * w.xy, c.z, c.w);
    outObject = object;
}
