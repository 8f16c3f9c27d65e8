// Structs shared by C++ and GLSL: one definition, std140/std430-compatible
// layout (vec4-aligned members only, so both sides agree without padding rules).
#ifndef VEDUTE_SHARED_TYPES_H
#define VEDUTE_SHARED_TYPES_H

#ifdef __cplusplus
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <glm/ext/vector_uint4.hpp>
#include <cstdint>
namespace vedute::gpu {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
using uint = uint32_t;
using uvec4 = glm::uvec4;
#define VEDUTE_STRUCT(name) struct alignas(16) name
#else
#define VEDUTE_STRUCT(name) struct name
#endif

// Surface classes (must match vedute::city::SurfaceClass).
#define SURFACE_WALL 0
#define SURFACE_ROOF 1
#define SURFACE_GROUND 2
#define SURFACE_STREET 3
#define SURFACE_BLOCK 4
#define SURFACE_PARK 5
#define SURFACE_SQUARE 6
#define SURFACE_CLASS_COUNT 7
// Palette rows: the surface classes, then landmark walls and roofs.
#define PALETTE_LANDMARK_WALL 7
#define PALETTE_LANDMARK_ROOF 8
#define PALETTE_ROWS 9

// Vertex attribute "material": bits 0-3 surface class, bit 4 landmark,
// bits 8-31 building index (0xffffff for ground surfaces).
#define MATERIAL_CLASS_MASK 0xfu
#define MATERIAL_LANDMARK_BIT 0x10u
#define MATERIAL_BUILDING_SHIFT 8

// Colour hints of a scene (CityMesh::hintColors): HINT_TABLE_SIZE vec4
// entries (rgb linear, a unused) read by the tone pass through a buffer
// device address; entry 0 is "no hint", entries past the mesh's table are 0.
#define HINT_TABLE_SIZE 256

// Per-frame constants, one uniform buffer per frame in flight.
VEDUTE_STRUCT(FrameUniforms) {
    mat4 viewProj;
    vec4 eye;          // xyz camera position, w unused
    vec4 lightDir;     // xyz unit vector toward the light, w unused
    vec4 toneThresholds;  // x: dark/mid threshold, y: mid/light threshold, z: tone levels (2 or 3),
                          // w: model colour hint strength 0..1 (Style::modelColors)
    vec4 sky;          // background colour (linear RGB), w unused
    vec4 fogColor;     // rgb fog colour (linear)
    vec4 fogRange;     // x: start distance, y: end distance (metres), z: strength 0..1 (0 = off)
    vec4 viewDir;      // xyz unit view direction; w: 1 for orthographic, 0 for perspective
    vec4 viewport;     // x, y: target size in pixels; z: world size of one pixel at unit
                       // distance (perspective) or of one pixel (orthographic); w unused
    vec4 palette[PALETTE_ROWS * 3];  // [row * 3 + tone], tone 0 dark, 1 mid, 2 light; linear RGB
};

// Edge classes (must match vedute::city::EdgeClass).
#define EDGE_GROUND_OUTLINE 0
#define EDGE_VERTICAL_CORNER 1
#define EDGE_EAVE 2
#define EDGE_RIDGE 3
#define EDGE_HIP 4
#define EDGE_RAKE 5
#define EDGE_ROOF_OUTLINE 6
#define EDGE_CREASE 7
#define EDGE_SMOOTH 8
#define EDGE_BOUNDARY 9
#define EDGE_CLASS_COUNT 10

// info.z of an edge: bits 0-7 class, bit 8 landmark.
#define EDGE_CLASS_MASK 0xffu
#define EDGE_LANDMARK_BIT 0x100u

// One feature edge, 48 bytes, read by the edge pass through a buffer
// device address (vertex pulling; no vertex buffers, no 128 MiB range limit).
VEDUTE_STRUCT(GpuEdge) {
    vec4 p0;     // xyz start; w: importance 0..1
    vec4 p1;     // xyz end; w: building index (as float bits)
    uvec4 info;  // x: n0 as snorm8x4, y: n1 as snorm8x4 (zero: boundary), z: class | flags, w: per-edge seed
};

// Edge-pass flags (EdgeUniforms.flags.x).
#define EDGE_FLAG_WORLD_WIDTH 1u      // widths in metres, not pixels
#define EDGE_FLAG_FEATURES 2u         // select by crease angle / silhouette, not by class
#define EDGE_FLAG_RELATIVE_LENGTH 4u  // overshoot as a fraction of the edge's screen length
#define EDGE_FLAG_MIDDLE_ONLY 8u      // no start/end caps (the LOD tier "middle only")
#define EDGE_FLAG_KEEP_BACKFACING 16u // keep edges whose faces both face away (for hidden-edge drawing)

// Per-style edge constants, one uniform buffer per frame in flight.
VEDUTE_STRUCT(EdgeUniforms) {
    vec4 classColor[EDGE_CLASS_COUNT];   // rgb: colour x brightness (linear), a: alpha (0: class not drawn)
    vec4 classWidth[EDGE_CLASS_COUNT];   // x: width (px or m), yzw unused
    vec4 overshoot;   // x: mean, y: spread (px, or fractions of the length), z: tilt mean, w: tilt spread (radians)
    vec4 jitter;      // x: width spread, y: brightness spread, z: alpha spread (relative, 0..1), w: seed
    vec4 stroke;      // x: cap length px, y: middle period px, z: first texture layer (start; +1 middle, +2 end), w: unused
    vec4 depth;       // x: constant bias (fraction of distance), y: slope factor, z: max slope, w: cos(crease angle)
    vec4 hidden;      // x: alpha multiplier for hidden edges, y: dash period px (0: solid), zw unused
    uvec4 flags;      // x: EDGE_FLAG_*, yzw unused
};

// One drawable object (a building, or an object of a loaded model): its
// bounds for culling and its ranges in the index and edge buffers.
VEDUTE_STRUCT(GpuObject) {
    vec4 sphere;   // xyz centre, w radius
    vec4 boxMin;   // xyz; w unused
    vec4 boxMax;   // xyz; w unused
    uvec4 ranges;  // x: firstIndex, y: indexCount, z: firstEdge, w: edgeCount
    uvec4 info;    // x: OBJECT_FLAG_*, y: patch, z: cluster, w unused
    vec4 patchCentre;  // xyz: centre of its patch (generalization distance), w unused
};
// A cluster: a run of consecutive objects of one patch (at most
// CULL_GROUP_SIZE), culled as a whole before its objects are (hierarchical
// culling: patches first, then the buildings of the visible ones).
VEDUTE_STRUCT(GpuCluster) {
    vec4 boxMin;   // xyz: union of its objects' boxes and sphere boxes; w: largest object radius
    vec4 boxMax;   // xyz; w: 1 when it holds a landmark
    vec4 sphere;   // xyz centre, w radius (of the box)
    uvec4 range;   // x: first object, y: object count (<= CULL_GROUP_SIZE), zw unused
    vec4 patchCentre;  // xyz: its patch's centre; w: 1 when all its objects are buildings of that
                       // patch (generalization can replace the whole cluster), else 0
};
#define OBJECT_FLAG_LANDMARK 1u
#define OBJECT_FLAG_IN_PATCH 2u     // stands in a patch: may be generalized
#define OBJECT_FLAG_GENERALIZED 4u  // a patch's stand-in prism

// Cull pass flags (CullUniforms.counts.y).
#define CULL_FLAG_FRUSTUM 1u   // test against the frustum (else everything is visible)
#define CULL_FLAG_EDGE_LOD 2u  // choose edge tiers by projected size (else all full)
#define CULL_FLAG_ORTHO 4u
#define CULL_FLAG_DETERMINISTIC 8u  // ordered compaction (prefix sums): bit-identical frames
#define CULL_FLAG_OCCLUSION 16u     // two-phase Hi-Z occlusion culling (CULL_PHASE_EARLY, then _LATE)
#define CULL_FLAG_HIERARCHICAL 32u  // clusters first; objects only of the visible clusters

// Which dispatch of a frame (push constant of the cull shaders). SINGLE:
// frustum/LOD only (and records visibility for the next frame's early phase). With occlusion: EARLY draws the faces of the objects
// visible last frame (frustum-tested); the depth pyramid is built from them;
// LATE tests every object against it, draws the faces of those newly
// visible, writes every edge command, and records visibility for next frame.
#define CULL_PHASE_SINGLE 0u
#define CULL_PHASE_EARLY 1u
#define CULL_PHASE_LATE 2u

// Edge LOD tiers (paper section 5).
#define TIER_FULL 0u     // start + middle + end textures
#define TIER_MIDDLE 1u   // middle texture only
#define TIER_CULLED 2u   // not drawn

VEDUTE_STRUCT(CullUniforms) {
    vec4 planes[6];  // frustum planes: inside where dot(xyz, p) + w >= 0
    vec4 eye;        // xyz eye; w: pixels per metre at unit distance (perspective) or per metre (ortho)
    vec4 lod;        // x: full tier from this projected size (px), y: middle tier from, z: fade band (px), w: max edge distance (0: none)
    vec4 landmark;   // x: frustum margin for landmarks (metres); y: stroke reach beyond an object (px); z: sin(max stroke tilt); w: stroke reach (m)
    vec4 general;    // x: generalization distance (m; 0: off), yzw unused
    uvec4 counts;    // x: object count, y: CULL_FLAG_*, z: workgroups (deterministic mode), w: cluster count
    mat4 viewProj;   // occlusion: bounds to the depth pyramid
    vec4 viewDir;    // xyz: unit view direction (orthographic depth slack); w: pyramid levels
    vec4 occlusion;  // x: depth slack (fraction of distance), y: depth slack (m), zw: pyramid base size (texels)
};
#define CULL_GROUP_SIZE 64
// objectLod word: bits 0-1 tier, bit 2 faces drawn in this dispatch's list,
// bit 3 faces drawn in the early phase, bits 16-31 fade (unorm16).
#define OBJECT_LOD_FACES 4u
#define OBJECT_LOD_EARLY 8u

// What the cull pass leaves for the passes and the stats (one per frame slot).
// counters: [0] face draws, [1] edge draws, [2] full-tier draws, [3] middle-tier
// draws, [4] edges drawn (sum), [5] objects culled by the frustum, [6]-[7] generalization,
// [8] face draws of the late phase (their commands start at object count), [9] occluded.
#define CULL_COUNTER_FACE_DRAWS 0
#define CULL_COUNTER_EDGE_DRAWS 1
#define CULL_COUNTER_FULL 2
#define CULL_COUNTER_MIDDLE 3
#define CULL_COUNTER_EDGES 4
#define CULL_COUNTER_FRUSTUM_CULLED 5
#define CULL_COUNTER_PRISMS 6        // generalized patches drawn
#define CULL_COUNTER_GENERALIZED 7   // objects left out by generalization (replaced buildings, unused prisms)
#define CULL_COUNTER_FACE_DRAWS_LATE 8
#define CULL_COUNTER_OCCLUDED 9      // hidden by the depth pyramid, not drawn: objects in the frustum,
                                     // and every object of a cluster dropped whole (some of them may
                                     // lie outside the frustum or be generalized away)
#define CULL_COUNTER_CLUSTERS 10     // visible clusters (hierarchical)
#define CULL_COUNTER_LISTED 11       // objects of the visible clusters, tested one by one
#define CULL_COUNTER_DISPATCH 12     // [12..14]: indirect dispatch over the visible clusters
#define CULL_COUNTER_EDGES_FULL 15   // of CULL_COUNTER_EDGES, those of full-tier objects
#define CULL_COUNTER_CLUSTERS_OCCLUDED 16  // clusters dropped whole before the late phase
#define CULL_COUNTERS 20

#ifdef __cplusplus
}  // namespace vedute::gpu
#undef VEDUTE_STRUCT
#endif
#endif
