#version 460
// Geometry-shader baseline of the edge pass, vertex stage: a pass-through.
// Draws use the vertex-pulled path's commands unchanged (6 vertices per
// edge, firstVertex = firstEdge * 6, firstInstance = object) with the
// topology "triangle list with adjacency", whose primitives are exactly 6
// vertices: one primitive per edge, so edge.geom runs once per edge and
// reads the edge index from its first vertex. The 6 vertices per edge cost
// only this trivial shader; the GpuEdge is pulled once, in edge.geom.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(location = 0) flat out uint outEdge;
layout(location = 1) flat out uint outObject;

void main() {
    outEdge = uint(gl_VertexIndex) / EDGE_QUAD_VERTICES;
    outObject = uint(gl_InstanceIndex);
}
