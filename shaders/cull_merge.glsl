// Merged draws (issue 14; included by cull_merge_count.comp, which defines
// MERGE_COUNT, and cull_merge.comp). On lavapipe every indirect draw costs
// a fixed few microseconds, so one draw per small object made the
// GPU-driven face pass slower than one direct draw of the same triangles.
// One thread per object workgroup of this phase's dispatch (CULL_GROUP_SIZE
// records, in object order): it walks the records drawn this phase and
// joins each to the run before it when its emitted range starts where the
// run's ends (edges: and its LOD word draws alike, CULL_MERGE_EDGE_KEY).
// Runs never cross a workgroup: bounded work per thread, at most
// CULL_GROUP_SIZE times fewer draws. Primitives keep their order (a run
// draws its records' ranges one after the other), so faces and blended
// strokes come out as unmerged.
//
// Deterministic mode: cull_merge_count.comp writes each workgroup's run
// counts, cull_merge_scan.comp their prefix sums, cull_merge.comp the runs
// at their workgroup's first slots, in order. Fast mode: cull_merge.comp
// alone, slots from atomic counters.
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

const uint MERGE_FACES = 0u, MERGE_EDGES = 1u;

// Which commands, where the merged ones go and their counter.
uint mergedBase(uint kind) {
    uint n = max(cull.objectCount, 1u);
    if (kind == MERGE_EDGES) return CULL_MERGED_EDGE_FIRST(n);
    return cullPush.phase == CULL_PHASE_LATE ? CULL_MERGED_LATE_FACE_FIRST(n) : CULL_MERGED_FACE_FIRST(n);
}
uint mergedCounter(uint kind) {
    if (kind == MERGE_EDGES) return CULL_COUNTER_MERGED_EDGE_DRAWS;
    return cullPush.phase == CULL_PHASE_LATE ? CULL_COUNTER_MERGED_FACE_DRAWS_LATE : CULL_COUNTER_MERGED_FACE_DRAWS;
}

void emitRun(uint kind, uint slot, uvec2 range, uint record) {
#ifndef MERGE_COUNT
    if ((cull.flags & CULL_FLAG_DETERMINISTIC) == 0u) slot = atomicAdd(counters[mergedCounter(kind)], 1u);
    if (kind == MERGE_FACES) {
        uint b = (mergedBase(kind) + slot) * FACE_COMMAND_WORDS;
        faceCommands[b + 0u] = range.y;  // indexCount
        faceCommands[b + 1u] = 1u;
        faceCommands[b + 2u] = range.x;  // firstIndex
        faceCommands[b + 3u] = 0u;
        faceCommands[b + FACE_COMMAND_OBJECT] = record;  // the run's first record (the face shaders do not read it)
    } else {
        uint b = (mergedBase(kind) + slot) * EDGE_COMMAND_WORDS;
        edgeCommands[b + 0u] = range.y;  // vertexCount
        edgeCommands[b + 1u] = 1u;
        edgeCommands[b + 2u] = range.x;  // firstVertex
        edgeCommands[b + 3u] = record;   // its LOD word stands for the run's
    }
#endif
}

// The runs of workgroup g's records of this kind, from slot `base` on
// (deterministic); returns how many.
uint mergeRuns(uint kind, uint g, uint base) {
    uint runs = 0u, record = 0u, key = 0u;
    uvec2 run = uvec2(0u);  // (first, count) of the open run; count 0: none
    for (uint t = 0u; t < CULL_GROUP_SIZE; ++t) {
        const uint i = objectAt(g * CULL_GROUP_SIZE + t);
        if (i >= cull.objectCount) continue;
        const uint lod = objectLod[i];
        const bool drawn = kind == MERGE_FACES ? (lod & OBJECT_LOD_FACES) != 0u
                                               : (lod & OBJECT_LOD_TIER_MASK) != TIER_CULLED;
        if (!drawn) continue;
        const uvec4 ranges = drawRanges[i];
        const uvec2 r = kind == MERGE_FACES ? ranges.xy : ranges.zw;
        const uint k = kind == MERGE_FACES ? 0u : CULL_MERGE_EDGE_KEY(lod);
        if (run.y > 0u && run.x + run.y == r.x && k == key) {
            run.y += r.y;
            continue;
        }
        if (run.y > 0u) emitRun(kind, base + runs++, run, record);
        run = r;
        record = i;
        key = k;
    }
    if (run.y > 0u) emitRun(kind, base + runs++, run, record);
    return runs;
}

void main() {
    const uint g = gl_GlobalInvocationID.x;  // the object workgroup
    const uint G = objectGroups();
    if (g >= G) return;
    const bool edges = cullPush.phase != CULL_PHASE_EARLY;  // edge commands come from the single or late phase
    uvec2 base = uvec2(0u);
#ifndef MERGE_COUNT
    if ((cull.flags & CULL_FLAG_DETERMINISTIC) != 0u)
        base = uvec2(groups[CULL_GROUP_MERGE_BASES(G, g)], groups[CULL_GROUP_MERGE_BASES(G, g) + 1u]);
#endif
    const uint faceRuns = mergeRuns(MERGE_FACES, g, base.x);
    const uint edgeRuns = edges ? mergeRuns(MERGE_EDGES, g, base.y) : 0u;
#ifdef MERGE_COUNT
    groups[CULL_GROUP_MERGE_SUMS(G, g)] = faceRuns;  // one thread a workgroup: no atomics
    groups[CULL_GROUP_MERGE_SUMS(G, g) + 1u] = edgeRuns;
#endif
}
