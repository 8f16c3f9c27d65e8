#version 460
// Hierarchical culling, step 1: one thread per cluster (a patch's run of
// buildings) drops it when generalization replaces all of it, else tests
// its bounds against the frustum, grown by the largest
// stroke reach of any of its objects (and the landmark margin when it holds
// a landmark), so it never rejects a cluster with a visible object. The
// object dispatches then run over the objects of visible clusters only.
// With occlusion culling it runs again before the late phase and drops the
// clusters hidden behind the depth pyramid; the early phase lists only the
// clusters with an object visible last frame (the only ones it can draw).
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

void main() {
    const uint C = cull.clusterCount;
    const uint c = groupIndex() * CULL_GROUP_SIZE + gl_LocalInvocationIndex;
    if (c >= C) return;
    const uint flags = cull.flags;
    // Whether an object of it was visible at the end of the last frame. The
    // early and still phases draw only from that visibility; the late and
    // single ones record this frame's afresh (cull.comp sets the word).
    const bool seen = visibleLastFrame[clusterSeenBase() + c] != 0u;
    const bool reuses = cullPush.phase == CULL_PHASE_EARLY || cullPush.phase == CULL_PHASE_STILL;
    if (!reuses) visibleLastFrame[clusterSeenBase() + c] = 0u;
    GpuCluster k = loadCluster(c);  // height-scaled bounds
    vec3 lo = k.boxMin, hi = k.boxMax;  // with ground shadows: grown by its objects' shadows
    if (shadowsOn()) growClusterByShadow(lo, hi, k.base, k.hasLandmark != 0u);
    if (cullPush.phase == CULL_PHASE_LATE) {
        // Late phase (occlusion): of the clusters the early pass kept, drop
        // those hidden behind the depth pyramid whole, unless one of their
        // objects was drawn early (its strokes still come from the late pass).
        uint n = clusterWork[c];
        const uint early = clusterWork[clusterEarlyBase() + c];
        if (early == 2u) n = k.objectCount;  // in the frustum, its objects left to this phase
        if (n == 0u) return;
        if (early != 1u) {
            float dist = (flags & CULL_FLAG_ORTHO) != 0u ? 1.0 : length(k.sphere.xyz - cull.eye) + k.sphere.w;
            float reach = (cull.strokeReachPx * dist / cull.pixelsPerMetre + k.maxObjectRadius * cull.sinMaxTilt +
                           cull.strokeReachM) * 1.001 + 0.01;
            if (occluded(lo - vec3(reach), hi + vec3(reach))) {
                clusterWork[c] = 0u;
                atomicAdd(counters[CULL_COUNTER_OCCLUDED], n - k.splitObjects);
                atomicAdd(counters[CULL_COUNTER_CLUSTERS_OCCLUDED], 1u);
                return;
            }
        }
        clusterWork[c] = n;
        atomicAdd(clusterWork[CLUSTER_WORK_SUMS(C) + c / CULL_GROUP_SIZE], n);  // zeroed before the dispatch
        return;
    }
    // A far patch's buildings all give way to its prism (the same test as
    // cull.comp's, on the same patch centre): skip them wholesale. Not with
    // a landmark among them: landmarks are never generalized.
    if (cull.generalizeDistance > 0.0 && k.wholePatch != 0u && k.hasLandmark == 0u &&
        length(k.patchCentre - cull.eye) > cull.generalizeDistance) {
        clusterWork[c] = 0u;
        atomicAdd(counters[CULL_COUNTER_GENERALIZED], k.objectCount - k.splitObjects);
        return;
    }
    bool visible = true;
    if ((flags & CULL_FLAG_FRUSTUM) != 0u) {
        // The farthest object centre bounds each object's pixel-based reach.
        float dist = (flags & CULL_FLAG_ORTHO) != 0u ? 1.0 : length(k.sphere.xyz - cull.eye) + k.sphere.w;
        float reach = cull.strokeReachPx * dist / cull.pixelsPerMetre + k.maxObjectRadius * cull.sinMaxTilt +
                      cull.strokeReachM;
        if (k.hasLandmark != 0u) reach += cull.landmarkMargin;
        reach = reach * 1.001 + 0.01;  // float rounding must not make it stricter than the object test
        visible = boxInside(lo - vec3(reach), hi + vec3(reach));
        // A shadow map cascade: a cluster none of whose shadows reach a receiver.
        visible = visible && castsOnReceivers(lo, hi);
    }
    // The early (and still) phase draws only objects visible last frame: a
    // cluster with none of them is not listed; the late phase takes it up
    // (early), or its objects stay hidden (still: nothing moved).
    const bool listed = visible && (seen || !reuses);
    clusterWork[c] = listed ? k.objectCount : 0u;
    if (visible && !listed && cullPush.phase == CULL_PHASE_EARLY) clusterWork[clusterEarlyBase() + c] = 2u;
    if (visible && !listed && cullPush.phase == CULL_PHASE_STILL)
        atomicAdd(counters[CULL_COUNTER_OCCLUDED], k.objectCount - k.splitObjects);
    if (listed) atomicAdd(clusterWork[CLUSTER_WORK_SUMS(C) + c / CULL_GROUP_SIZE], k.objectCount);  // zeroed before
    if (visible) atomicAdd(counters[CULL_COUNTER_CLUSTERS], 1u);
    else atomicAdd(counters[CULL_COUNTER_FRUSTUM_CULLED], k.objectCount - k.splitObjects);
}
