#version 460
// Merged draws, deterministic mode, step 1: each object workgroup's
// face and edge run counts (see cull_merge.glsl).
#extension GL_GOOGLE_include_directive : require
#define MERGE_COUNT 1
#include "cull_merge.glsl"
