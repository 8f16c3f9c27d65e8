#version 460
// Merged face draws, deterministic mode, step 1: each object workgroup's
// run count (see cull_merge.glsl).
#extension GL_GOOGLE_include_directive : require
#define MERGE_COUNT 1
#include "cull_merge.glsl"
