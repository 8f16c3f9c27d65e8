// Shared by the shadow pass's graphics shaders (shadow.vert, shadow.frag,
// shadow_composite*.frag): its bindings. See render/shadow_pass.hpp.
#include "shared_types.h"

layout(set = 0, binding = 0, std140) readonly buffer Frame { FrameUniforms frame; };
layout(set = 1, binding = 0, std140) readonly buffer Shadow { ShadowUniforms shadow; };
layout(set = 1, binding = 1, std430) readonly buffer Objects { GpuObject objects[]; };
// The command step's caster lists (SHADOW_SOURCE_CASTERS): edge indices.
layout(set = 1, binding = 3, std430) readonly buffer Casters { uint casters[]; };

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }
