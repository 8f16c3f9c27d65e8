#version 460
// Cull pass (GPU-driven frames, paper sections 3 and 5): one thread per
// object tests its bounds against the view frustum, picks the edge LOD tier
// from its projected size, and appends indirect draw commands for its faces
// and edges, with counts, for vkCmdDraw*IndirectCount. The CPU does no
// per-object work per frame.
//
// Fast mode appends with atomics (draw order varies run to run). The
// deterministic mode only classifies here and sums per workgroup;
// cull_scan.comp and cull_scatter.comp then place the commands in object
// order, so frames are bit-identical (blending is order-dependent).
//
// With occlusion culling the shader runs twice a frame (CULL_PHASE_EARLY,
// then CULL_PHASE_LATE after the depth pyramid of the early faces is
// built; see shared_types.h). Edge commands are written only by the late
// (or single) dispatch, for every object drawn in either phase, so strokes
// stay in object order whatever the phases. A still frame
// (CULL_PHASE_STILL) runs once, from the last frame's visibility.
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

void main() {
    const uint flags = cull.flags;
    const uint phase = cullPush.phase;
    const bool deterministic = (flags & CULL_FLAG_DETERMINISTIC) != 0u;

    uint i = objectIndex();
    bool exists = i < cull.objectCount;
    bool faces = false, edges = false;
    uint tier = TIER_CULLED;
    float fade = 0.0;
    uint perEdge = 0u;  // OBJECT_LOD_PER_EDGE: the edge shader picks each edge's tier
    GpuObject o;
    // The early phase counts nothing: the late one sees every object.
    const bool count = phase != CULL_PHASE_EARLY;
    if (exists) {
        o = loadObject(i);
        // A split object is drawn by its parts; a part is measured (edge
        // LOD) and casts its shadow as its object.
        const bool split = (o.flags & OBJECT_FLAG_SPLIT) != 0u;
        const GpuObject whole = (o.flags & OBJECT_FLAG_PART) != 0u ? loadObject(o.identity) : o;
        bool landmark = (o.flags & OBJECT_FLAG_LANDMARK) != 0u;
        bool inside = phase != CULL_PHASE_EARLY || visibleLastFrame[i] != 0u;
        // Generalization (paper sections 2 and 3): beyond a distance, or below
        // a projected size, a patch's buildings give way to its prism;
        // landmarks are never generalized.
        bool kept = !split;
        if (generalizing() && (o.flags & OBJECT_FLAG_IN_PATCH) != 0u) {
            bool far = patchFar(o);
            bool prism = (o.flags & OBJECT_FLAG_GENERALIZED) != 0u;
            if (prism ? !far : (far && !landmark)) kept = false;
        } else if ((o.flags & OBJECT_FLAG_GENERALIZED) != 0u) {
            kept = false;  // generalization off: prisms are never drawn
        }
        // With LOD on, trees too small to see are left out the same way
        // (depth cues, not landmarks).
        if (kept && (o.flags & OBJECT_FLAG_TREES) != 0u && (flags & CULL_FLAG_EDGE_LOD) != 0u) {
            bool ortho = (flags & CULL_FLAG_ORTHO) != 0u;
            float dist = ortho ? 1.0 : max(length(o.sphere.xyz - cull.eye), 1e-3);
            kept = lodPixels(o, dist, ortho) >= TREE_MIN_PX;
        }
        if (!kept && count && !split) atomicAdd(counters[CULL_COUNTER_GENERALIZED], 1u);
        // A tileset's objects: only those of the tiles selected by screen-space error.
        inside = inside && kept && tileDrawn(o);
        float reach = 0.0;
        // With ground shadows the bounds hold the object's shadow: a building
        // outside the view whose shadow falls inside stays, and so does an
        // occluded one whose shadow is visible.
        vec3 lo = o.boxMin, hi = o.boxMax;
        vec4 sphere = o.sphere;
        if (shadowsOn()) {
            growByShadow(lo, hi, whole.boxMin.z);
            sphere = sphereOfBox(lo, hi);
        }
        if (inside && (flags & CULL_FLAG_FRUSTUM) != 0u) {
            // Strokes reach past an object's bounds on screen (width, overshoot,
            // tilt): grow the bounds by that reach so culling never cuts a stroke.
            float dist = (flags & CULL_FLAG_ORTHO) != 0u ? 1.0 : max(length(o.sphere.xyz - cull.eye), 1e-3);
            reach = cull.strokeReachPx * dist / cull.pixelsPerMetre + o.sphere.w * cull.sinMaxTilt + cull.strokeReachM;
            // Landmarks stay while within a margin of the frustum: no popping at the border.
            inside = landmark ? sphereInside(sphere.xyz, sphere.w + reach + cull.landmarkMargin)
                              : sphereInside(sphere.xyz, sphere.w + reach) &&
                                    boxInside(lo - vec3(reach), hi + vec3(reach));
            if (!inside && count) atomicAdd(counters[CULL_COUNTER_FRUSTUM_CULLED], 1u);
            // A shadow map cascade: no caster whose shadow falls on nothing drawn.
            if (inside && !castsOnReceivers(lo, hi)) {
                inside = false;
                if (count) atomicAdd(counters[CULL_COUNTER_OCCLUDED], 1u);
            }
        }
        bool drawnEarly = false;
        if (phase == CULL_PHASE_LATE) {
            drawnEarly = (objectLod[i] & OBJECT_LOD_EARLY) != 0u;
            bool visible = inside && !occluded(lo - vec3(reach), hi + vec3(reach));
            if (inside && !visible && !drawnEarly) atomicAdd(counters[CULL_COUNTER_OCCLUDED], 1u);
            visibleLastFrame[i] = visible ? 1u : 0u;
            if (visible && hierarchical()) visibleLastFrame[clusterSeenBase() + o.cluster] = 1u;
            // Drawn early but now hidden: its faces were drawn, its strokes
            // still come (they are depth-tested); next frame it waits for the late test.
            inside = visible || drawnEarly;
        } else if (phase == CULL_PHASE_STILL) {
            // Nothing moved since the late test left it out: still hidden.
            if (inside && visibleLastFrame[i] == 0u) {
                inside = false;
                atomicAdd(counters[CULL_COUNTER_OCCLUDED], 1u);
            }
        } else if (phase == CULL_PHASE_SINGLE) {
            // The next frame's early phase starts from what this one drew: a
            // frame without that history needs no early phase (one face pass).
            visibleLastFrame[i] = inside ? 1u : 0u;
            if (inside && hierarchical()) visibleLastFrame[clusterSeenBase() + o.cluster] = 1u;
        }
        if (inside && (o.flags & OBJECT_FLAG_GENERALIZED) != 0u && count) atomicAdd(counters[CULL_COUNTER_PRISMS], 1u);
        if (inside) {
            faces = o.indexCount > 0u && !drawnEarly;
            if (o.edgeCount > 0u && phase != CULL_PHASE_EARLY) {
                tier = TIER_FULL;
                fade = 1.0;
                // Per-object tiers measure a part as its object; per-edge tiers
                // are bounded by the part's own sphere (its edges lie inside it).
                if ((flags & CULL_FLAG_EDGE_LOD) != 0u && !landmark)
                    perEdge = edgeLod((flags & CULL_FLAG_EDGE_TIERS) != 0u ? o : whole, tier, fade);
                edges = tier != TIER_CULLED;
            }
        }
        bool early = phase == CULL_PHASE_EARLY && faces;
        if (early && hierarchical()) clusterWork[clusterEarlyBase() + o.cluster] = 1u;  // keep its cluster in the late phase
        objectLod[i] = tier | perEdge | (faces ? OBJECT_LOD_FACES : 0u) | (early ? OBJECT_LOD_EARLY : 0u) |
                       (uint(fade * 65535.0) << OBJECT_LOD_FADE_SHIFT);
        if (edges) {
            atomicAdd(counters[tier == TIER_FULL ? CULL_COUNTER_FULL : CULL_COUNTER_MIDDLE], 1u);
            atomicAdd(counters[CULL_COUNTER_EDGES], o.edgeCount);
            if (tier == TIER_FULL) atomicAdd(counters[CULL_COUNTER_EDGES_FULL], o.edgeCount);
        }
    }

    if (deterministic) {
        // Per-workgroup sums (zeroed before the dispatch) with global atomics,
        // not shared memory: no barrier, which llvmpipe runs far slower.
        // Sums are order-independent; the placement happens in cull_scatter.comp.
        uint g = groupIndex();
        if (faces) atomicAdd(groups[CULL_GROUP_SUMS(g)], 1u);
        if (edges) atomicAdd(groups[CULL_GROUP_SUMS(g) + 1u], 1u);
        return;
    }
    if (faces) writeFaceCommand(faceCommandBase() + atomicAdd(counters[faceCounter()], 1u), o, i);
    if (edges) writeEdgeCommand(atomicAdd(counters[CULL_COUNTER_EDGE_DRAWS], 1u), o, i);
}
