// Shared by the edge pass's shaders (edge.vert, edge_expanded.vert, edge.geom, edge.frag): its bindings.
#include "shared_types.h"
#include "height_scale.glsl"

layout(set = 0, binding = 0, std140) readonly buffer Frame { FrameUniforms frame; };
layout(set = 1, binding = 0, std140) readonly buffer Edges { EdgeUniforms style; };

layout(push_constant) uniform Push {
    uvec2 edgeAddress;  // device address of the GpuEdge array
    uvec2 lodAddress;   // device address of the cull pass's per-object LOD words
    uint firstEdge;
    uint hiddenPass;    // 1: drawing the hidden parts (depth test inverted)
    uint useLod;        // 1: drawn from the cull pass's commands (gl_InstanceIndex = object)
    uint objectCount;   // of the scene's object records
    uvec2 objectAddress;  // device address of its GpuObject records (height scaling)
} pc;
