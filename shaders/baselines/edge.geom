#version 460
// Geometry-shader baseline of the edge pass (BENCHMARKS.md, issue 6): one
// invocation per edge (see edge_gs.vert) pulls the edge through its device
// address and emits its stroke quad as a 4-vertex triangle strip, with the
// same per-edge code as the vertex-pulled path (edge_expand.glsl): the
// same two triangles, the same outputs for edge.frag.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "edge_common.glsl"

layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 4) out;

layout(location = 0) flat in uint inEdge[];
layout(location = 1) flat in uint inObject[];

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EdgeList { GpuEdge edges[]; };

#include "edge_expand.glsl"

void main() {
    StrokeQuad q;
    if (!strokeQuad(EdgeList(pc.edgeAddress).edges[pc.firstEdge + inEdge[0]], inObject[0], q)) return;
    // Corners start-, end-, start+, end+: triangles (0,1,2) and (1,2,5),
    // the pulled path's (0,1,2) and (3,4,5) with one vertex order swapped.
    emitCorner(q, 0u);
    EmitVertex();
    emitCorner(q, 1u);
    EmitVertex();
    emitCorner(q, 2u);
    EmitVertex();
    emitCorner(q, 5u);
    EmitVertex();
    EndPrimitive();
}
