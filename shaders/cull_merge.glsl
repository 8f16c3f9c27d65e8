// Merged face draws (issue 14; included by cull_merge_count.comp, which
// defines MERGE_COUNT, and cull_merge.comp). On lavapipe every indirect draw
// costs a fixed few microseconds, so one draw per small object made the
// GPU-driven face pass slower than one direct draw of the same triangles.
// One thread per object workgroup of this phase's dispatch (CULL_GROUP_SIZE
// records, in object order): it walks the records drawn this phase and
// joins each to the run before it when its emitted index range starts where
// the run's ends. Runs never cross a workgroup: bounded work per thread, at
// most CULL_GROUP_SIZE times fewer draws. Triangles keep their order (a run
// draws its records' ranges one after the other), so the image is the
// unmerged one's.
//
// Deterministic mode: cull_merge_count.comp writes each workgroup's run
// count, cull_merge_scan.comp their prefix sums, cull_merge.comp the runs
// at their workgroup's first slot, in order. Fast mode: cull_merge.comp
// alone, slots from an atomic counter.
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

uint mergedFaceBase() {
    uint n = max(cull.objectCount, 1u);
    return cullPush.phase == CULL_PHASE_LATE ? CULL_MERGED_LATE_FACE_FIRST(n) : CULL_MERGED_FACE_FIRST(n);
}
uint mergedFaceCounter() {
    return cullPush.phase == CULL_PHASE_LATE ? CULL_COUNTER_MERGED_FACE_DRAWS_LATE : CULL_COUNTER_MERGED_FACE_DRAWS;
}

void emitRun(uint runs, uint base, uvec2 range, uint record) {
#ifndef MERGE_COUNT
    bool deterministic = (cull.flags & CULL_FLAG_DETERMINISTIC) != 0u;
    uint slot = deterministic ? base + runs : atomicAdd(counters[mergedFaceCounter()], 1u);
    uint b = (mergedFaceBase() + slot) * FACE_COMMAND_WORDS;
    faceCommands[b + 0u] = range.y;  // indexCount
    faceCommands[b + 1u] = 1u;
    faceCommands[b + 2u] = range.x;  // firstIndex
    faceCommands[b + 3u] = 0u;
    faceCommands[b + FACE_COMMAND_OBJECT] = record;  // the run's first record (the face shaders do not read it)
#endif
}

void main() {
    const uint g = gl_GlobalInvocationID.x;  // the object workgroup
    const uint G = objectGroups();
    if (g >= G) return;
    uint base = 0u;
#ifndef MERGE_COUNT
    if ((cull.flags & CULL_FLAG_DETERMINISTIC) != 0u) base = groups[CULL_GROUP_MERGE_BASES(G, g)];
#endif
    uint runs = 0u, record = 0u;
    uvec2 run = uvec2(0u);  // (firstIndex, indexCount) of the open run; count 0: none
    for (uint t = 0u; t < CULL_GROUP_SIZE; ++t) {
        const uint i = objectAt(g * CULL_GROUP_SIZE + t);
        if (i >= cull.objectCount || (objectLod[i] & OBJECT_LOD_FACES) == 0u) continue;
        const uvec2 r = faceRanges[i];
        if (run.y > 0u && run.x + run.y == r.x) {
            run.y += r.y;
            continue;
        }
        if (run.y > 0u) emitRun(runs++, base, run, record);
        run = r;
        record = i;
    }
    if (run.y > 0u) emitRun(runs++, base, run, record);
#ifdef MERGE_COUNT
    groups[CULL_GROUP_MERGE_SUMS(G, g)] = runs;  // one thread a workgroup: no atomics
#endif
}
