// Shared by the compute stroke path's shaders (stroke_commands.comp,
// stroke_bin_count.comp, stroke_bin_scatter.comp, stroke_tiles.comp,
// stroke_raster.comp): the edge pass's bindings (edge_common.glsl: frame,
// style, push constants) and the path's own buffers in set 1.
//
// The path: the frame's edge draw commands (the host's, then the cull
// pass's) prefix-summed into stroke numbers s in draw order; per stroke its
// quad (strokeQuad(), as the quad path computes it) and the tiles it
// overlaps counted; the tiles' counts prefix-summed; stroke numbers
// scattered into per-tile lists; a thread per tile sorts its list (so
// strokes blend in draw order, whatever order the atomics gave); a
// workgroup per tile blends them over its pixels. No step has a barrier
// in a many-workgroup dispatch nor shared memory (a shared-memory raster
// with barriers was measured no faster on lavapipe: BENCHMARKS.md).
#include "edge_common.glsl"

layout(set = 1, binding = 2, std430) readonly buffer Params { uint params[STROKE_PARAMS]; };
// The draw commands (VkDrawIndirectCommand: vertexCount, instanceCount, firstVertex, firstInstance).
layout(set = 1, binding = 3, std430) readonly buffer HostCommands { uvec4 hostCommands[]; };
layout(set = 1, binding = 4, std430) readonly buffer IndirectCommands { uvec4 indirectCommands[]; };
layout(set = 1, binding = 5, std430) readonly buffer IndirectCount { uint indirectCount[]; };
layout(set = 1, binding = 6, std430) buffer Control { uint control[STROKE_COUNTERS]; };
layout(set = 1, binding = 7, std430) buffer CommandStarts { uint commandStart[]; };  // first stroke number of each command
layout(set = 1, binding = 8, std430) buffer Records { vec4 records[]; };  // STROKE_RECORD_VEC4 per stroke number
// Per tile: its count [0, T), the scatter's cursor [T, 2T), its list's start [2T, 3T).
layout(set = 1, binding = 9, std430) buffer Tiles { uint tiles[]; };
layout(set = 1, binding = 10, std430) buffer TileLists { uint list[]; };

uint tileCount() { return params[STROKE_PARAM_TILES_X] * params[STROKE_PARAM_TILES_Y]; }

// A stroke's record (STROKE_RECORD_VEC4 vec4s), its quad set up for
// rasterizing: the corners start-, end- (STROKE_RECORD_MINUS) and start+,
// end+ (STROKE_RECORD_PLUS), so its triangles (start-, end-, start+) and
// (start+, end-, end+) as emitCorner() makes them; for each triangle the
// matrix from screen to its (u, v) (a mat2 by columns); its total length,
// start and end depth, STROKE_FLAG_* bits; its colour (a < 0: none drawn).
#define STROKE_RECORD_MINUS 0u
#define STROKE_RECORD_PLUS 1u
#define STROKE_RECORD_INVERSE0 2u
#define STROKE_RECORD_INVERSE1 3u
#define STROKE_RECORD_ATTR 4u
#define STROKE_RECORD_COLOR 5u
#define STROKE_FLAG_MIDDLE_ONLY 1u
#define STROKE_FLAG_TRIANGLE0 2u  // a triangle of non-zero area (the rasterizer draws no other)
#define STROKE_FLAG_TRIANGLE1 4u
