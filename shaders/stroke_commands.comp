#version 460
// Compute stroke path, step 1 (one workgroup): the frame's edge draw
// commands (the host's, then the cull pass's indirect ones) prefix-summed
// to the first stroke number of each, and the bin passes' dispatch size.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
#include "stroke_common.glsl"

layout(local_size_x = 256) in;

shared uint partial[256];

uvec4 command(uint c) {
    uint host = params[STROKE_PARAM_HOST_COMMANDS];
    return c < host ? hostCommands[c] : indirectCommands[params[STROKE_PARAM_INDIRECT_FIRST] + c - host];
}

uint commandStrokes(uint c) {
    uvec4 cmd = command(c);
    return cmd.y == 0u ? 0u : cmd.x / EDGE_QUAD_VERTICES;
}

void main() {
    uint indirect = params[STROKE_PARAM_INDIRECT_MAX] == 0u ? 0u
        : min(indirectCount[params[STROKE_PARAM_INDIRECT_COUNT_WORD]], params[STROKE_PARAM_INDIRECT_MAX]);
    uint commands = params[STROKE_PARAM_HOST_COMMANDS] + indirect;
    uint t = gl_LocalInvocationID.x;
    uint chunk = (commands + 255u) / 256u;
    uint first = min(t * chunk, commands), last = min(first + chunk, commands);
    uint sum = 0u;
    for (uint c = first; c < last; ++c) sum += commandStrokes(c);
    partial[t] = sum;
    barrier();
    if (t == 0u) {
        uint run = 0u;
        for (uint i = 0u; i < 256u; ++i) { uint v = partial[i]; partial[i] = run; run += v; }
        commandStart[commands] = run;
        control[STROKE_COUNTER_SUBMITTED] = run;
        control[STROKE_COUNTER_COMMANDS] = commands;
        uint strokes = min(run, params[STROKE_PARAM_STROKE_CAPACITY]);
        uint groups = (strokes + STROKE_GROUP - 1u) / STROKE_GROUP;
        // Two dimensions: at most 32768 workgroups a row.
        control[STROKE_COUNTER_DISPATCH + 0u] = min(groups, 32768u);
        control[STROKE_COUNTER_DISPATCH + 1u] = (groups + 32767u) / 32768u;
        control[STROKE_COUNTER_DISPATCH + 2u] = 1u;
    }
    barrier();
    uint run = partial[t];
    for (uint c = first; c < last; ++c) {
        commandStart[c] = run;
        run += commandStrokes(c);
    }
}
