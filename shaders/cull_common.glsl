// Shared by the cull pass's shaders (cull.comp, cull_scan.comp,
// cull_scatter.comp, cull_cluster*.comp): bindings and the per-object decision.
#include "shared_types.h"
#include "height_scale.glsl"

layout(set = 0, binding = CULL_BINDING_UNIFORMS, std140) readonly buffer Cull { CullUniforms cull; };
layout(set = 0, binding = CULL_BINDING_OBJECTS, std430) readonly buffer Objects { GpuObject objects[]; };
// FACE_COMMAND_WORDS and EDGE_COMMAND_WORDS each (see CULL_LATE_FACE_FIRST).
layout(set = 0, binding = CULL_BINDING_FACE_COMMANDS, std430) buffer FaceCommands { uint faceCommands[]; };
layout(set = 0, binding = CULL_BINDING_EDGE_COMMANDS, std430) buffer EdgeCommands { uint edgeCommands[]; };
layout(set = 0, binding = CULL_BINDING_COUNTERS, std430) buffer Counters { uint counters[]; };
// See OBJECT_LOD_FACES.
layout(set = 0, binding = CULL_BINDING_OBJECT_LOD, std430) buffer ObjectLod { uint objectLod[]; };
// See CULL_GROUP_SUMS.
layout(set = 0, binding = CULL_BINDING_GROUPS, std430) buffer Groups { uint groups[]; };
// Farthest depth per texel (see depth_pyramid.hpp).
layout(set = 0, binding = CULL_BINDING_PYRAMID) uniform sampler2D depthPyramid;
// Per object, kept across frames; then per cluster (clusterSeen), 1 when an
// object of it was visible at the end of the last frame.
layout(set = 0, binding = CULL_BINDING_VISIBILITY, std430) buffer Visibility { uint visibleLastFrame[]; };
layout(push_constant) uniform CullPush { uint phase; } cullPush;  // CULL_PHASE_*

// Late-phase face commands follow the early ones in the same buffer.
uint faceCommandBase() { return cullPush.phase == CULL_PHASE_LATE ? CULL_LATE_FACE_FIRST(cull.objectCount) : 0u; }
uint faceCounter() { return cullPush.phase == CULL_PHASE_LATE ? CULL_COUNTER_FACE_DRAWS_LATE : CULL_COUNTER_FACE_DRAWS; }

layout(set = 0, binding = CULL_BINDING_CLUSTERS, std430) readonly buffer Clusters { GpuCluster clusters[]; };
// Hierarchical culling's work area: see CLUSTER_WORK_SUMS.
layout(set = 0, binding = CULL_BINDING_CLUSTER_WORK, std430) buffer ClusterWork { uint clusterWork[]; };

// With CULL_FLAG_RECEIVERS (a shadow map cascade): see SHADOW_RECEIVER_GRID.
layout(set = 0, binding = CULL_BINDING_RECEIVERS, std430) readonly buffer Receivers { uint receivers[]; };
// See CULL_BINDING_DRAW_RANGES: what the merge step (cull_merge.glsl) joins.
layout(set = 0, binding = CULL_BINDING_DRAW_RANGES, std430) buffer DrawRanges { uvec4 drawRanges[]; };

// Tileset level of detail (GpuTile, render/tile_selection.hpp): the table,
// and per tile whether cull_tiles.comp selected it this frame.
layout(set = 0, binding = CULL_BINDING_TILES, std430) readonly buffer Tiles { GpuTile tiles[]; };
layout(set = 0, binding = CULL_BINDING_TILE_SELECTION, std430) buffer TileSelection { uint tileSelected[]; };
// Whether object o is drawn as far as its tile goes: objects of no tile always are.
bool tileDrawn(GpuObject o) { return cull.tileCount == 0u || o.tile >= cull.tileCount || tileSelected[o.tile] != 0u; }

bool hierarchical() { return (cull.flags & CULL_FLAG_HIERARCHICAL) != 0u; }
uint clusterGroups() { return CULL_GROUPS(cull.clusterCount); }
uint groupIndex() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

// The object of this invocation (>= cull.objectCount: none). Flat: one thread
// per object. Hierarchical: one thread per listed object (those of the
// visible clusters), densely packed.
uint objectAt(uint k) {
    if (!hierarchical()) return k;
    return k < counters[CULL_COUNTER_LISTED] ? clusterWork[CLUSTER_WORK_LISTED(cull.clusterCount) + k] : 0xffffffffu;
}
uint objectIndex() { return objectAt(gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x + gl_GlobalInvocationID.x); }
// visibleLastFrame[clusterSeenBase() + c]: cluster c had a visible object at the end of the last frame.
uint clusterSeenBase() { return cull.objectCount; }
// [clusterEarlyBase() + c]: 1 when an object of cluster c was drawn in the early phase,
// 2 when the early phase kept it (in the frustum) without listing its objects.
uint clusterEarlyBase() { return CLUSTER_WORK_EARLY(cull.clusterCount, cull.objectCount); }
// Workgroups of the object dispatches (the deterministic scan's G).
uint objectGroups() {
    return hierarchical() ? CULL_GROUPS(counters[CULL_COUNTER_LISTED]) : cull.workgroups;
}

// The projected size (px) the LOD measures an object by, at distance `dist`
// of its centre (1 when orthographic): its bounding sphere's diameter; a
// group of trees one tree's size at the group's nearest point.
float lodPixels(GpuObject o, float dist, bool ortho) {
    if ((o.flags & OBJECT_FLAG_TREES) != 0u)
        return TREE_LOD_SIZE * cull.pixelsPerMetre / (ortho ? 1.0 : max(dist - o.sphere.w, 1.0));
    return 2.0 * o.sphere.w * cull.pixelsPerMetre / dist;
}

// The longest projected length (px) an edge inside o's sphere can have: the
// major axis of the sphere's projected ellipse (2 f r sqrt(l^2 - r^2) /
// (z^2 - r^2), l its centre's distance, z its depth: larger than the
// diameter at the nearest distance off the view axis); unbounded when the
// sphere reaches the eye plane.
float edgePixelsBound(GpuObject o, bool ortho) {
    float r = o.sphere.w;
    if (ortho) return 2.0 * r * cull.pixelsPerMetre;
    float z = (cull.viewProj * vec4(o.sphere.xyz, 1.0)).w;  // depth along the view axis
    float l = length(o.sphere.xyz - cull.eye);
    if (z <= r * 1.001 + 1e-3) return 1e30;
    return 2.0 * cull.pixelsPerMetre * r * sqrt(max(l * l - r * r, 0.0)) / (z * z - r * r);
}

// Edge LOD of a drawn object that is no landmark (CULL_FLAG_EDGE_LOD, paper
// section 5): its tier and fade from its projected size and distance.
// With CULL_FLAG_EDGE_TIERS the edge shader picks each edge's own tier
// (returns OBJECT_LOD_PER_EDGE); the tier here is then the best one an edge
// can reach, from edgePixelsBound() and the sphere's nearest point, so the
// range is culled only when no edge of it could be drawn.
uint edgeLod(GpuObject o, out uint tier, out float fade) {
    bool ortho = (cull.flags & CULL_FLAG_ORTHO) != 0u;
    bool perEdge = (cull.flags & CULL_FLAG_EDGE_TIERS) != 0u;
    float dist = ortho ? 1.0 : max(length(o.sphere.xyz - cull.eye), 1e-3);
    float px = perEdge ? edgePixelsBound(o, ortho) : lodPixels(o, dist, ortho);  // projected diameter
    if (perEdge && !ortho) dist = max(dist - o.sphere.w, 1e-3);
    if (cull.maxEdgeDistance > 0.0 && !ortho && dist > cull.maxEdgeDistance) tier = TIER_CULLED;
    else if (px >= cull.lodFullPx) tier = TIER_FULL;
    else if (px >= cull.lodMiddlePx) tier = TIER_MIDDLE;
    else tier = TIER_CULLED;
    fade = clamp((px - cull.lodMiddlePx) / max(cull.lodFadePx, 1e-3), 0.0, 1.0);
    return perEdge && tier != TIER_CULLED ? OBJECT_LOD_PER_EDGE : 0u;
}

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

// Ground shadows (CULL_SHADOWS_ON): the box grown by the shadow an object
// standing on its base casts: its height along the light's ground offset,
// and the penumbra around that. Heights count from `base`, the object's
// box bottom, as the shadow pass measures them (a part's: its object's).
bool shadowsOn() { return cull.shadows == CULL_SHADOWS_ON; }
void growByShadow(inout vec3 lo, inout vec3 hi, float base) {
    float h = max(hi.z - min(base, lo.z), 0.0);
    vec2 d = cull.shadowOffsetPerMetre * h;
    float p = cull.shadowPenumbraPerMetre * h;
    lo.xy += min(d, vec2(0.0)) - vec2(p);
    hi.xy += max(d, vec2(0.0)) + vec2(p);
}
// A cluster's box, grown so it holds every grown object box, and for a
// landmark (tested by the sphere of its grown box) that sphere's box too:
// all round by the longest shadow and 1.5 penumbras (the sphere's centre
// moves by half the offset, its radius grows by at most half the offset
// and sqrt(2) penumbras).
void growClusterByShadow(inout vec3 lo, inout vec3 hi, float base, bool landmark) {
    if (!landmark) {
        growByShadow(lo, hi, base);
        return;
    }
    float h = max(hi.z - min(base, lo.z), 0.0);
    float grow = (length(cull.shadowOffsetPerMetre) + 1.5 * cull.shadowPenumbraPerMetre) * h;
    lo -= vec3(grow);
    hi += vec3(grow);
}
vec4 sphereOfBox(vec3 lo, vec3 hi) {
    vec3 c = 0.5 * (lo + hi);
    return vec4(c, length(hi - c));
}

GpuObject loadObject(uint i);

// Geometry LOD (issue 14): the index range (first, count) record i draws:
// its coarse range while its whole object (a part's: its object's, as
// edge LOD measures it; bounds as drawn) is smaller on screen than
// cull.coarseBelowPx; landmarks always the full one.
uvec2 faceRange(uint i) {
    const GpuObject o = objects[i];
    uvec2 full = uvec2(o.firstIndex, o.indexCount);
    if (cull.coarseBelowPx <= 0.0 || (o.flags & OBJECT_FLAG_LANDMARK) != 0u) return full;
    const GpuObject whole = loadObject((o.flags & OBJECT_FLAG_PART) != 0u ? o.identity : i);
    bool ortho = (cull.flags & CULL_FLAG_ORTHO) != 0u;
    // Coarse forms leave out faces looking down at the object's ground: not from below it.
    if (!ortho && cull.eye.z <= whole.ground) return full;
    float dist = ortho ? 1.0 : max(length(whole.sphere.xyz - cull.eye), 1e-3);
    return lodPixels(whole, dist, ortho) < cull.coarseBelowPx ? uvec2(o.coarseFirstIndex, o.coarseIndexCount) : full;
}

// Generalization (paper sections 2 and 3): whether o's patch is far enough
// for its prism, beyond cull.generalizeDistance or, by projected size, with
// a diameter below cull.generalizeBelowPx (either set; 0 turns it off).
bool generalizing() { return cull.generalizeDistance > 0.0 || cull.generalizeBelowPx > 0.0; }
bool patchFar(GpuObject o) {
    float d = length(o.patchCentre - cull.eye);
    if (cull.generalizeDistance > 0.0 && d > cull.generalizeDistance) return true;
    if (cull.generalizeBelowPx <= 0.0) return false;
    bool ortho = (cull.flags & CULL_FLAG_ORTHO) != 0u;
    return 2.0 * o.patchRadius * cull.pixelsPerMetre / (ortho ? 1.0 : max(d, 1e-3)) < cull.generalizeBelowPx;
}

void writeFaceCommand(uint slot, GpuObject o, uint i) {
    uint b = slot * FACE_COMMAND_WORDS;
    uvec2 range = faceRange(i);
    faceCommands[b + 0u] = range.y;
    faceCommands[b + 1u] = 1u;           // instanceCount
    faceCommands[b + 2u] = range.x;
    faceCommands[b + 3u] = 0u;           // vertexOffset
    faceCommands[b + FACE_COMMAND_OBJECT] = i;  // firstInstance: the object
    drawRanges[i].xy = range;  // as emitted (first, count), for the merge step
}

void writeEdgeCommand(uint slot, GpuObject o, uint i) {
    uint b = slot * EDGE_COMMAND_WORDS;
    const uvec2 range = uvec2(o.firstEdge, o.edgeCount) * EDGE_QUAD_VERTICES;  // (first, count) vertices
    edgeCommands[b + 0u] = range.y;  // vertexCount
    edgeCommands[b + 1u] = 1u;
    edgeCommands[b + 2u] = range.x;  // firstVertex: edge = gl_VertexIndex / EDGE_QUAD_VERTICES
    edgeCommands[b + 3u] = i;        // firstInstance: the object
    drawRanges[i].zw = range;        // as emitted, for the merge step
}

// Hi-Z test: true when the box is certainly behind what the pyramid holds.
// The box is first pulled toward the eye by the strokes' depth bias (their
// endpoints move that far), so an occluded object never has visible strokes.
bool occluded(vec3 lo, vec3 hi) {
    bool ortho = (cull.flags & CULL_FLAG_ORTHO) != 0u;
    vec2 uvMin = vec2(1.0), uvMax = vec2(0.0);
    float nearest = 0.0;  // reversed Z: the largest depth is the nearest
    for (int k = 0; k < 8; ++k) {
        vec3 c = vec3((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y, (k & 4) != 0 ? hi.z : lo.z);
        if (ortho) {
            c -= cull.viewDir * cull.depthSlackM;
        } else {
            float d = max(length(c - cull.eye), 1e-3);
            c = cull.eye + (c - cull.eye) * max(1.0 - cull.depthSlack - cull.depthSlackM / d, 0.0);
        }
        vec4 clip = cull.viewProj * vec4(c, 1.0);
        if (clip.w <= 1e-6) return false;  // crosses the eye plane: never occluded
        vec3 ndc = clip.xyz / clip.w;
        if (ndc.z >= 1.0) return false;    // reaches the near plane
        uvMin = min(uvMin, ndc.xy * 0.5 + 0.5);
        uvMax = max(uvMax, ndc.xy * 0.5 + 0.5);
        nearest = max(nearest, ndc.z);
    }
    uvMin = clamp(uvMin, 0.0, 1.0);
    uvMax = clamp(uvMax, 0.0, 1.0);
    vec2 base = cull.pyramidSize;
    vec2 size = (uvMax - uvMin) * base;
    // The level where the footprint spans at most 2x2 texels. The pyramid
    // stops at PYRAMID_MAX_LEVELS (depth_pyramid.hpp): a box that would
    // need a level past its deepest is tested there while it spans at
    // most 3x3 texels, and beyond that not at all (a box that large on
    // screen is rarely hidden whole, and never wrongly culled).
    int level = int(ceil(log2(max(max(size.x, size.y), 1.0))));
    if (level > int(cull.pyramidLevels)) return false;
    level = clamp(level, 0, int(cull.pyramidLevels) - 1);
    // Level size from the base, not textureSize(): llvmpipe (Mesa 22.3)
    // answers textureSize(sampler, lod) with the base size for every lod.
    ivec2 dim = max(ivec2(base) >> level, ivec2(1));
    ivec2 a = clamp(ivec2(floor(uvMin * vec2(dim))), ivec2(0), dim - 1);
    ivec2 b = clamp(ivec2(floor(uvMax * vec2(dim))), ivec2(0), dim - 1);
    float farthest = 1.0;
    for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) farthest = min(farthest, texelFetch(depthPyramid, ivec2(x, y), level).r);
    return nearest < farthest;
}

// Panoramic height scaling (CULL_FLAG_HEIGHT_SCALE): object i's bounds as
// drawn. Heights map monotonically, so the box's z range maps to the scaled
// range; the sphere is the scaled box's (as objectRecords makes it).
GpuObject loadObject(uint i) {
    GpuObject o = objects[i];
    if ((cull.flags & CULL_FLAG_HEIGHT_SCALE) == 0u) return o;
    o.boxMin.z = scaleHeight(o.boxMin.z, o.ground, o.eave, cull.bodyScale, cull.roofScale);
    o.boxMax.z = scaleHeight(o.boxMax.z, o.ground, o.eave, cull.bodyScale, cull.roofScale);
    vec3 c = 0.5 * (o.boxMin + o.boxMax);
    o.sphere = vec4(c, length(o.boxMax - c));
    return o;
}

// A cluster's bounds grown to hold its objects' scaled boxes and spheres:
// with m = max(body, roof, 1) a scaled sphere of radius r lies within
// 2 m r of the unscaled sphere's box (its centre moves by at most
// (m - 1) r, its radius grows to at most m r, and shrinking may lower
// the bottom of a sphere by up to r).
GpuCluster loadCluster(uint c) {
    GpuCluster k = clusters[c];
    if ((cull.flags & CULL_FLAG_HEIGHT_SCALE) == 0u) return k;
    float m = max(max(cull.bodyScale, cull.roofScale), 1.0);
    float grow = 2.0 * m * k.maxObjectRadius;
    k.boxMin -= vec3(grow);
    k.boxMax += vec3(grow);
    // A part scales about its object's ground, which may lie far below the
    // part (k.base is below every member's ground): a point at height z
    // rises by at most (m - 1)(z - base) and sinks by at most the larger of
    // (1 - the smaller factor)(z - base) and (body - 1)(z - base).
    float lift = max(k.boxMax.z - k.base, 0.0);
    float low = max(1.0 - min(min(cull.bodyScale, cull.roofScale), 1.0), max(cull.bodyScale, 1.0) - 1.0);
    k.boxMax.z += (m - 1.0) * lift;
    k.boxMin.z -= low * lift;
    k.sphere = sphereOfBox(k.boxMin, k.boxMax);
    k.maxObjectRadius *= m;
    return k;
}

// A shadow map cascade (CULL_FLAG_RECEIVERS): whether some face the main
// view draws lies below the box as the light sees it (the same grid cell,
// at most as near the light), i.e. whether its shadow can fall on one.
bool castsOnReceivers(vec3 lo, vec3 hi) {
    if ((cull.flags & CULL_FLAG_RECEIVERS) == 0u) return true;
    vec2 a = vec2(1e30), b = vec2(-1e30);
    float nearest = -1e30;  // reversed Z: the largest depth is the nearest to the light
    for (int k = 0; k < 8; ++k) {
        vec3 c = vec3((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y, (k & 4) != 0 ? hi.z : lo.z);
        vec4 q = cull.viewProj * vec4(c, 1.0);
        a = min(a, q.xy / q.w);
        b = max(b, q.xy / q.w);
        nearest = max(nearest, q.z / q.w);
    }
    const float need = 2.0 - nearest;  // a cell's value must reach this
    const int G = int(SHADOW_RECEIVER_GRID);
    ivec2 ca = clamp(ivec2(floor((a * 0.5 + 0.5) * float(G))), ivec2(0), ivec2(G - 1));
    ivec2 cb = clamp(ivec2(floor((b * 0.5 + 0.5) * float(G))), ivec2(0), ivec2(G - 1));
    int base = 0, stride = G;
    if ((cb.x - ca.x + 1) * (cb.y - ca.y + 1) > SHADOW_RECEIVER_FINE_MAX) {
        const int step = G / int(SHADOW_RECEIVER_COARSE);
        ca /= step;
        cb /= step;
        base = G * G;
        stride = int(SHADOW_RECEIVER_COARSE);
    }
    for (int y = ca.y; y <= cb.y; ++y)
        for (int x = ca.x; x <= cb.x; ++x)
            if (uintBitsToFloat(receivers[base + y * stride + x]) >= need) return true;
    return false;
}
