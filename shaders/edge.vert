#version 460
// Edge pass, vertex stage (paper sections 3 and 5): every feature edge
// becomes one stroke quad, expanded here from the edge buffer by vertex
// pulling (edge = gl_VertexIndex / 6, corner = gl_VertexIndex % 6). The quad
// lies along the projected edge and faces the camera (a cylindrical
// billboard, built in screen space so widths can be screen-constant); its
// endpoints get per-edge, frame-stable jitter: overshoot/length and tilt.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "edge_common.glsl"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EdgeList { GpuEdge edges[]; };

#include "edge_expand.glsl"

void main() {
    uint edgeIndex = pc.firstEdge + uint(gl_VertexIndex) / EDGE_QUAD_VERTICES;
    uint corner = uint(gl_VertexIndex) % EDGE_QUAD_VERTICES;
    expandEdge(EdgeList(pc.edgeAddress).edges[edgeIndex], uint(gl_InstanceIndex), corner);
}
