#version 460
// Benchmark baseline for the edge pass: the same stroke quads, but every
// edge's data stored six times in a vertex buffer (one copy per quad
// corner) instead of pulled from the edge buffer. Reported next to the
// vertex-pulled pass in BENCHMARKS.md.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "edge_common.glsl"

layout(location = 0) in vec4 inP0;    // GpuEdge::p0, importance
layout(location = 1) in vec4 inP1;    // GpuEdge::p1, building (its bits)
layout(location = 2) in uvec4 inInfo; // GpuEdge::n0, n1, classFlags, seed

#include "edge_expand.glsl"

void main() {
    GpuEdge e;
    e.p0 = inP0.xyz;
    e.importance = inP0.w;
    e.p1 = inP1.xyz;
    e.building = floatBitsToUint(inP1.w);
    e.n0 = inInfo.x;
    e.n1 = inInfo.y;
    e.classFlags = inInfo.z;
    e.seed = inInfo.w;
    expandEdge(e, uint(gl_InstanceIndex), uint(gl_VertexIndex) % EDGE_QUAD_VERTICES);
}
