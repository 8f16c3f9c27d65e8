#version 460
// Shadow pass, command step (GPU-driven frames): the cull pass's face
// commands say which objects are drawn this frame (firstInstance = the
// object); each one's casting edges (a tree: one per tree) are appended to
// ONE caster list, counted (shadow_draws.comp then writes its indexed
// draws, a few for the whole frame: lavapipe pays for every draw),
// whose order does not matter (the mask blends with MAX). A bounded grid
// of threads strides over the counted commands of the face lists
// (shadow_pass.cpp); each tests only its object's candidates
// (shadow_candidates.comp, listed once per scene), not all of its edges.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"

layout(local_size_x = CULL_GROUP_SIZE) in;

layout(set = 0, binding = 0, std430) readonly buffer FaceCommands { uint faceCommands[]; };
layout(set = 0, binding = 1, std430) readonly buffer Counters { uint counters[]; };
layout(set = 0, binding = 2, std430) readonly buffer Objects { GpuObject objects[]; };
// The frame's caster count (zeroed before; shadow_draws.comp reads it).
layout(set = 0, binding = 3, std430) buffer ShadowDraw { uint casterCount; } draw;
layout(set = 0, binding = 4, std140) readonly buffer Shadow { ShadowUniforms shadow; };
// The casters: edge indices (the object is the edge's building).
layout(set = 0, binding = 5, std430) writeonly buffer Casters { uint casters[]; };
// Each object's candidates: edges candidates[firstEdge + i], i < candidateCounts[object].
layout(set = 0, binding = 6, std430) readonly buffer Candidates { uint candidates[]; };
layout(set = 0, binding = 7, std430) readonly buffer CandidateCounts { uint candidateCounts[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EdgeList { GpuEdge edges[]; };

layout(push_constant) uniform Push {
    uint lists;         // 1: the single (or early) phase's list; 2: and the late phase's
    uint listSize;      // command slots per list (CULL_LATE_FACE_FIRST of the object count)
    uvec2 edgeAddress;  // the edge buffer
} pc;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }
#include "height_scale.glsl"
#include "shadow_caster.glsl"

void append(uint edge) {
    uint slot = atomicAdd(draw.casterCount, 1u);
    if (slot < uint(casters.length())) casters[slot] = edge;  // never more than the edges (one list per object)
}

// The object of one face command: its casting edges to the caster list.
void listCasters(uint command) {
    uint object = faceCommands[command * FACE_COMMAND_WORDS + FACE_COMMAND_OBJECT];
    GpuObject o = objects[object];
    o.boxMin.z = objects[o.identity].boxMin.z;  // a part's heights count from its object's base
    // Only the casting edges: the others would be degenerate triangles, and
    // vertices are lavapipe's dearest work here. An object is in one list at
    // most, so no edge is appended twice.
    EdgeList edges = EdgeList(pc.edgeAddress);
    uint n = candidateCounts[object];
    if (isTreeEdge(o)) {  // shadow_caster.glsl: its candidates are its trees' first edges
        for (uint i = 0u; i < n; ++i) append(candidates[o.firstEdge + i]);
        return;
    }
    for (uint i = 0u; i < n; ++i) {
        uint e = candidates[o.firstEdge + i];
        CasterEdge c;
        if (castsShadow(edges.edges[e], o, c)) append(e);
    }
}

// A fixed grid of threads strides over the commands the cull wrote (its
// counts), not over every slot: a street view of a million objects draws a
// few hundred, and empty invocations are what lavapipe would spend here.
void main() {
    uint t = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * CULL_GROUP_SIZE + gl_GlobalInvocationID.x;
    uint stride = gl_NumWorkGroups.x * gl_NumWorkGroups.y * CULL_GROUP_SIZE;
    for (uint list = 0u; list < pc.lists; ++list) {
        uint count = min(counters[list == 0u ? CULL_COUNTER_FACE_DRAWS : CULL_COUNTER_FACE_DRAWS_LATE], pc.listSize);
        for (uint j = t; j < count; j += stride) listCasters(list * pc.listSize + j);
    }
}
