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
#extension GL_GOOGLE_include_directive : require
#include "cull_common.glsl"

layout(local_size_x = CULL_GROUP_SIZE) in;

shared uint groupFaces, groupEdges;

bool sphereInside(vec3 c, float r) {
    for (int i = 0; i < 6; ++i)
        if (dot(cull.planes[i].xyz, c) + cull.planes[i].w < -r) return false;
    return true;
}

bool boxInside(vec3 lo, vec3 hi) {
    for (int i = 0; i < 6; ++i) {
        vec3 n = cull.planes[i].xyz;
        vec3 p = vec3(n.x >= 0.0 ? hi.x : lo.x, n.y >= 0.0 ? hi.y : lo.y, n.z >= 0.0 ? hi.z : lo.z);
        if (dot(n, p) + cull.planes[i].w < 0.0) return false;
    }
    return true;
}

void main() {
    const uint flags = cull.counts.y;
    const bool deterministic = (flags & CULL_FLAG_DETERMINISTIC) != 0u;
    if (deterministic && gl_LocalInvocationIndex == 0u) { groupFaces = 0u; groupEdges = 0u; }
    if (deterministic) barrier();

    uint i = objectIndex();
    bool exists = i < cull.counts.x;
    bool faces = false, edges = false;
    uint tier = TIER_CULLED;
    float fade = 0.0;
    GpuObject o;
    if (exists) {
        o = objects[i];
        bool landmark = (o.info.x & OBJECT_FLAG_LANDMARK) != 0u;
        bool inside = true;
        // Generalization (paper sections 2 and 3): beyond a distance a patch's
        // buildings give way to its prism; landmarks are never generalized.
        if (cull.general.x > 0.0 && (o.info.x & OBJECT_FLAG_IN_PATCH) != 0u) {
            bool far = length(o.patchCentre.xyz - cull.eye.xyz) > cull.general.x;
            bool prism = (o.info.x & OBJECT_FLAG_GENERALIZED) != 0u;
            if (prism ? !far : (far && !landmark)) inside = false;
        } else if ((o.info.x & OBJECT_FLAG_GENERALIZED) != 0u) {
            inside = false;  // generalization off: prisms are never drawn
        }
        if (!inside) atomicAdd(counters[CULL_COUNTER_GENERALIZED], 1u);
        if (inside && (flags & CULL_FLAG_FRUSTUM) != 0u) {
            // Strokes reach past an object's bounds on screen (width, overshoot,
            // tilt): grow the bounds by that reach so culling never cuts a stroke.
            float dist = (flags & CULL_FLAG_ORTHO) != 0u ? 1.0 : max(length(o.sphere.xyz - cull.eye.xyz), 1e-3);
            float reach = cull.landmark.y * dist / cull.eye.w + o.sphere.w * cull.landmark.z + cull.landmark.w;
            // Landmarks stay while within a margin of the frustum: no popping at the border.
            inside = landmark ? sphereInside(o.sphere.xyz, o.sphere.w + reach + cull.landmark.x)
                              : sphereInside(o.sphere.xyz, o.sphere.w + reach) &&
                                    boxInside(o.boxMin.xyz - vec3(reach), o.boxMax.xyz + vec3(reach));
            if (!inside) atomicAdd(counters[CULL_COUNTER_FRUSTUM_CULLED], 1u);
        }
        if (inside && (o.info.x & OBJECT_FLAG_GENERALIZED) != 0u) atomicAdd(counters[CULL_COUNTER_PRISMS], 1u);
        if (inside) {
            faces = o.ranges.y > 0u;
            if (o.ranges.w > 0u) {
                tier = TIER_FULL;
                fade = 1.0;
                if ((flags & CULL_FLAG_EDGE_LOD) != 0u && !landmark) {
                    bool ortho = (flags & CULL_FLAG_ORTHO) != 0u;
                    float dist = ortho ? 1.0 : max(length(o.sphere.xyz - cull.eye.xyz), 1e-3);
                    float px = 2.0 * o.sphere.w * cull.eye.w / dist;  // projected diameter
                    if (cull.lod.w > 0.0 && !ortho && dist > cull.lod.w) tier = TIER_CULLED;
                    else if (px >= cull.lod.x) tier = TIER_FULL;
                    else if (px >= cull.lod.y) tier = TIER_MIDDLE;
                    else tier = TIER_CULLED;
                    fade = clamp((px - cull.lod.y) / max(cull.lod.z, 1e-3), 0.0, 1.0);
                }
                edges = tier != TIER_CULLED;
            }
        }
        objectLod[i] = tier | (faces ? OBJECT_LOD_FACES : 0u) | (uint(fade * 65535.0) << 16);
        if (edges) {
            atomicAdd(counters[tier == TIER_FULL ? CULL_COUNTER_FULL : CULL_COUNTER_MIDDLE], 1u);
            atomicAdd(counters[CULL_COUNTER_EDGES], o.ranges.w);
        }
    }

    if (deterministic) {
        // Sums are order-independent; the placement happens in cull_scatter.comp.
        if (faces) atomicAdd(groupFaces, 1u);
        if (edges) atomicAdd(groupEdges, 1u);
        barrier();
        if (gl_LocalInvocationIndex == 0u) {
            uint g = groupIndex();
            groups[2u * g] = groupFaces;
            groups[2u * g + 1u] = groupEdges;
        }
        return;
    }
    if (faces) writeFaceCommand(atomicAdd(counters[CULL_COUNTER_FACE_DRAWS], 1u), o, i);
    if (edges) writeEdgeCommand(atomicAdd(counters[CULL_COUNTER_EDGE_DRAWS], 1u), o, i);
}
