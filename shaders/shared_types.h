// Structs and constants shared by C++ and GLSL: one definition for both sides.
//
// Layout: every struct reads the same in C++, in std140 (the per-frame
// blocks) and in std430 (storage buffers, buffer references), because it keeps to rules
// under which the three agree without any implicit padding:
//  - vec4, uvec4, vec3, mat4 and array members start at a multiple of 16 bytes;
//  - a vec3 is always followed by a 4-byte scalar (it fills the vec3's 4th slot);
//  - a vec2 starts at a multiple of 8 bytes;
//  - scalars (uint, float) fill 16-byte rows; unused slots are named padN;
//  - arrays hold only vec4 / uvec4 (std140 pads every element to 16 bytes);
//  - the size is a multiple of 16 (alignas(16) in C++, the struct rule in GLSL).
// engine/render/gpu_layout.cpp checks every size, the offsets of the 16-byte
// rows and the enums copied from city/mesh.hpp with static_asserts;
// tests/render/test_gpu_layout.cpp checks on the GPU that GLSL reads every
// member where C++ writes it (shaders/layout_probe.comp).
//
// Sizes and offsets of the buffers the cull pass shares with its shaders are
// macros taking arguments (the same text in both languages): with 64-bit
// arguments the C++ side computes in 64 bits.
#ifndef VEDUTE_SHARED_TYPES_H
#define VEDUTE_SHARED_TYPES_H

#ifdef __cplusplus
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/ext/vector_uint2.hpp>
#include <glm/ext/vector_uint4.hpp>
#include <cstdint>
namespace vedute::gpu {
using mat4 = glm::mat4;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uint = uint32_t;
using uvec2 = glm::uvec2;
using uvec4 = glm::uvec4;
#define VEDUTE_STRUCT(name) struct alignas(16) name
#else
#define VEDUTE_STRUCT(name) struct name
#endif

// Surface classes (equal to vedute::city::SurfaceClass; checked in gpu_layout.cpp).
#define SURFACE_WALL 0
#define SURFACE_ROOF 1
#define SURFACE_GROUND 2
#define SURFACE_STREET 3
#define SURFACE_BLOCK 4
#define SURFACE_PARK 5
#define SURFACE_SQUARE 6
#define SURFACE_WINDOW 7  // a model's own window surfaces (CityJSON "Window")
#define SURFACE_DOOR 8    // and door surfaces (CityJSON "Door")
#define SURFACE_TREE 9    // tree crowns and trunks (depth cues of known size)
#define SURFACE_CLASS_COUNT 10
// Palette rows: the surface classes, then landmark walls and roofs.
#define PALETTE_LANDMARK_WALL 10
#define PALETTE_LANDMARK_ROOF 11
#define PALETTE_ROWS 12

// Vertex attribute "material": bits 0-3 surface class, bit 4 landmark,
// bits 8-31 building index (0xffffff for ground surfaces).
#define MATERIAL_CLASS_MASK 0xfu
#define MATERIAL_LANDMARK_BIT 0x10u
#define MATERIAL_BUILDING_SHIFT 8

// Colour hints of a scene (CityMesh::hintColors): HINT_TABLE_SIZE vec4
// entries (rgb linear, a unused) read by the tone pass through a buffer
// device address; entry 0 is "no hint", entries past the mesh's table are 0.
#define HINT_TABLE_SIZE 256

#define SHADOW_CASCADES_MAX 4

// Per-frame constants, one buffer per frame in flight. The per-frame blocks
// (FrameUniforms, EdgeUniforms, CullUniforms) are read-only std140 storage
// buffers, not uniform buffers: lavapipe folds uniform-buffer and
// push-constant values that steer branches and loops into the shader and
// compiles it again whenever they change, which a moving camera does every
// frame (~0.7 s a frame at 1k buildings with an empty shader cache).
#define FRAME_UNIFORMS_SIZE 1152
VEDUTE_STRUCT(FrameUniforms) {
    mat4 viewProj;
    vec3 eye;             // camera position
    float pad0;
    vec3 lightDir;        // unit vector toward the light
    float pad1;
    float darkBelow;      // dot(N, L) below this: the dark tone
    float lightAbove;     // above this: the light tone (between the two: mid, with three tones)
    uint toneLevels;      // 2 or 3
    float hintStrength;   // model colour hint strength 0..1 (Style::modelColors)
    vec4 sky;             // background colour (linear RGB), w unused
    vec4 fogColor;        // rgb fog colour (linear), w unused
    float fogStart;       // distance where fog begins (metres)
    float fogEnd;         // where it is full
    float fogStrength;    // 0..1 (0: off)
    float pad2;
    vec3 viewDir;         // unit view direction
    uint orthographic;    // 1 for orthographic, 0 for perspective
    vec2 viewportSize;    // target size in pixels
    float unitPixelSize;  // world size of one pixel at unit distance (perspective) or of one pixel (orthographic)
    float pad3;
    vec4 palette[PALETTE_ROWS * 3];  // [row * 3 + tone], tone 0 dark, 1 mid, 2 light; linear RGB
    // Shadow map (render/shadow_map_pass.hpp): faces of buildings another
    // object hides from the light take the dark tone. Cascade i (a layer of
    // the map) covers view depths up to cascadeFar[i].
    mat4 lightViewProj[SHADOW_CASCADES_MAX];  // world to cascade i's clip space
    vec4 cascadeFar;           // view depth (m, along viewDir) where cascade i ends
    vec4 cascadeBias;          // depth bias toward the light (map depth units)
    vec4 cascadeOffset;        // normal offset before the lookup (m)
    uint shadowCascades;       // cascades in use; 0: no shadow map
    float pad4;
    // The viewer's selection (render/pick_pass.hpp): the object whose faces
    // tone.frag tints and whose strokes the edge pass draws in the highlight.
    uint selectedObject;       // BuildingRange index; SELECTED_NONE: none
    uint selectionColor;       // the highlight, linear rgb as unorm4x8 (x in the low byte)
    // Procedural windows (paper section 8; tone.frag) and panoramic height
    // scaling (section 2; height_scale.glsl), from Style::windows and ::heightScale.
    vec4 windowShape;        // x: window width (fraction of a bay), y: height, z: sill (fractions of a floor), w: bay width (m)
    float windowFloorHeight; // floor height (m) of objects that do not know their own
    float windowsPx;         // on-screen floor height (px) from which single windows fade in
    float windowBandsPx;     // from which floor bands fade in; below: no windows
    float windowFadePx;      // width of both fade bands (px)
    uint windowsEnabled;     // 1: draw procedural windows
    float bodyScale;         // height factor of bodies (ground to eave)
    float roofScale;         // of roofs (above the eave)
    uint heightScaled;       // 1 when a factor is not 1 (else no position is touched)
    // The whole image a target is a window of (a poster's tile; render::ImageWindow):
    // its size and the target's top-left pixel in it. Equal to viewportSize and 0 for a whole frame.
    vec2 imageSize;
    vec2 imageOffset;
};
#define SELECTED_NONE 0xffffffffu  // FrameUniforms::selectedObject: nothing selected
// The frame descriptor set: FrameUniforms, and the shadow map (a depth
// image with a comparison sampler; a 1x1 "nothing shadowed" map when off).
#define FRAME_BINDING_UNIFORMS 0
#define FRAME_BINDING_SHADOW_MAP 1

// Edge classes (equal to vedute::city::EdgeClass; checked in gpu_layout.cpp).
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

// GpuEdge::classFlags: bits 0-7 class, bit 8 landmark.
#define EDGE_CLASS_MASK 0xffu
#define EDGE_LANDMARK_BIT 0x100u

// Vertices of one stroke quad (two triangles): edge = vertex / EDGE_QUAD_VERTICES.
#define EDGE_QUAD_VERTICES 6

// One feature edge, read by the edge pass through a buffer device address
// (vertex pulling; no vertex buffers, no 128 MiB range limit).
#define GPU_EDGE_SIZE 48
VEDUTE_STRUCT(GpuEdge) {
    vec3 p0;           // start
    float importance;  // 0..1 (city::edgeImportance)
    vec3 p1;           // end
    uint building;     // building index (city::kNoBuilding: none)
    uint n0;           // normal of one adjacent face, snorm8x4
    uint n1;           // of the other (zero: a boundary edge)
    uint classFlags;   // class | EDGE_LANDMARK_BIT
    uint seed;         // per-edge jitter seed
};

// Edge-pass flags (EdgeUniforms::flags).
#define EDGE_FLAG_WORLD_WIDTH 1u      // widths in metres, not pixels
#define EDGE_FLAG_FEATURES 2u         // select by crease angle / silhouette, not by class
#define EDGE_FLAG_RELATIVE_LENGTH 4u  // overshoot as a fraction of the edge's screen length
#define EDGE_FLAG_MIDDLE_ONLY 8u      // no start/end caps (the LOD tier "middle only")
#define EDGE_FLAG_KEEP_BACKFACING 16u // keep edges whose faces both face away (for hidden-edge drawing)
#define EDGE_FLAG_EDGE_TIERS 32u      // LOD tier per edge from its own projected length (EdgeUniforms::lod)

// Per-style edge constants, one buffer per frame in flight (see FrameUniforms).
#define EDGE_UNIFORMS_SIZE 416
VEDUTE_STRUCT(EdgeUniforms) {
    vec4 classColor[EDGE_CLASS_COUNT];  // rgb: colour x brightness (linear), a: alpha (0: class not drawn)
    vec4 classWidth[EDGE_CLASS_COUNT];  // x: width (px or m), yzw unused
    float overshootMean;     // px, or fractions of the length (EDGE_FLAG_RELATIVE_LENGTH)
    float overshootSpread;
    float tiltMean;          // radians
    float tiltSpread;
    float widthSpread;       // relative, 0..1
    float brightnessSpread;
    float alphaSpread;
    uint seed;               // the style's seed (below 2^24)
    float capLengthPx;       // start and end caps
    float periodPx;          // the middle texture repeats every this many pixels
    float firstLayer;        // first texture layer (start; +1 middle, +2 end)
    float pad0;
    float depthBias;         // constant depth bias (fraction of distance)
    float slopeBias;         // slope factor
    float maxSlope;
    float cosCrease;         // cos(crease angle)
    float hiddenAlpha;       // alpha multiplier for hidden edges
    float hiddenDashPx;      // dash period px (0: solid)
    uint flags;              // EDGE_FLAG_*
    float pad1;
    // Per-edge tiers (EDGE_FLAG_EDGE_TIERS, objects marked OBJECT_LOD_PER_EDGE):
    // x full px, y middle px, z fade px, w max distance (m; 0: no limit),
    // the cull pass's thresholds applied to each edge's projected length.
    vec4 lod;
};

// One drawable object (a building, or an object of a loaded model): its
// bounds for culling and its ranges in the index and edge buffers. Objects
// come first, one record each, in CityMesh::buildings order (vertex
// materials and edges name them by that index); an object larger than a
// cluster (render/object_clusters.hpp) is drawn by part records that follow
// them all, and its own record (OBJECT_FLAG_SPLIT) only names it.
#define GPU_OBJECT_SIZE 112
VEDUTE_STRUCT(GpuObject) {
    vec4 sphere;        // xyz centre, w radius
    vec3 boxMin;
    float floorHeight;  // storey height (m; 0: the style's default)
    vec3 boxMax;
    float eave;         // height of the wall tops (z, m): bodies below, roofs above (height scaling)
    uint firstIndex;
    uint indexCount;
    uint firstEdge;
    uint edgeCount;
    uint flags;         // OBJECT_FLAG_*
    uint patchIndex;    // its patch (city::kNoPatch: none)
    uint cluster;       // the GpuCluster it belongs to
    uint identity;      // the object it draws (its own index; a part's: its object's, OBJECT_FLAG_PART)
    vec3 patchCentre;   // centre of its patch (generalization distance)
    float ground;       // lowest z of its faces: where bodies and floors start
    // Geometry LOD (issue 14): the cheaper index range drawn when the object is
    // small on screen (CullUniforms::coarseBelowPx; render/geometry_lod.hpp);
    // the full range where it has no cheaper form.
    uint coarseFirstIndex;
    uint coarseIndexCount;
    float patchRadius;  // radius of its patch about patchCentre (generalization by projected size)
    uint tile;          // a tileset's tile it belongs to (GpuTile index; GPU_NO_TILE: none, always drawn)
};
// A cluster: a run of consecutive objects of one patch (at most
// CULL_GROUP_SIZE), culled as a whole before its objects are (hierarchical
// culling: patches first, then the buildings of the visible ones).
#define GPU_CLUSTER_SIZE 80
VEDUTE_STRUCT(GpuCluster) {
    vec3 boxMin;            // union of its objects' boxes and sphere boxes
    float maxObjectRadius;  // the largest radius of its objects
    vec3 boxMax;
    uint hasLandmark;       // 1 when it holds a landmark
    vec4 sphere;            // xyz centre, w radius (of the box)
    uint firstObject;
    uint objectCount;       // <= CULL_GROUP_SIZE
    float base;             // lowest base of its objects' shadows (a part's: its object's boxMin.z)
    uint splitObjects;      // of them, split objects (OBJECT_FLAG_SPLIT: never drawn, never counted)
    vec3 patchCentre;       // its patch's centre
    uint wholePatch;        // 1 when all its objects are buildings of that patch
                            // (generalization can replace the whole cluster), else 0
};
#define OBJECT_FLAG_LANDMARK 1u
#define OBJECT_FLAG_IN_PATCH 2u     // stands in a patch: may be generalized
#define OBJECT_FLAG_GENERALIZED 4u  // a patch's stand-in prism
#define OBJECT_FLAG_TREES 8u        // a patch's group of trees (city::BuildingRange::trees)
// A group of trees is as large as its patch but every tree in it is small:
// the cull pass measures it by one tree (TREE_LOD_SIZE metres, the largest
// crown's diameter) at the group's nearest point, both for its stroke tier
// and, with CULL_FLAG_EDGE_LOD, to leave it out (like generalization) below
// TREE_MIN_PX pixels.
#define TREE_LOD_SIZE 8.0
#define TREE_MIN_PX 1.5
// Each tree of a group has TREE_EDGES consecutive edges (city/tree_mesh.cpp):
// the first runs from the crown's top to its widest ring, the
// TREE_EDGE_BOTTOM-th starts at the crown's bottom (ground shadows read them).
#define TREE_EDGES 30u
#define TREE_EDGE_BOTTOM 5u
#define TREE_TRUNK_RADIUS 0.3  // metres (city::kTreeTrunkRadius)
#define OBJECT_FLAG_OWN_WINDOWS 16u  // has window surfaces of its own: no procedural windows
#define OBJECT_FLAG_SPLIT 32u  // drawn by its parts (OBJECT_FLAG_PART records), never itself
#define OBJECT_FLAG_PART 64u   // one cluster of a split object (identity): bounds and ranges its own,
                               // everything else (flags, ground, eave, patch) the object's

// Cull pass flags (CullUniforms::flags).
#define CULL_FLAG_FRUSTUM 1u   // test against the frustum (else everything is visible)
#define CULL_FLAG_EDGE_LOD 2u  // choose edge tiers by projected size (else all full)
#define CULL_FLAG_ORTHO 4u
#define CULL_FLAG_DETERMINISTIC 8u  // ordered compaction (prefix sums): bit-identical frames
#define CULL_FLAG_OCCLUSION 16u     // two-phase Hi-Z occlusion culling (CULL_PHASE_EARLY, then _LATE)
#define CULL_FLAG_HIERARCHICAL 32u  // clusters first; objects only of the visible clusters
#define CULL_FLAG_HEIGHT_SCALE 64u  // bounds follow the panoramic height scaling (bodyScale, roofScale)
#define CULL_FLAG_RECEIVERS 128u    // a shadow map cascade: only casters above receivers (SHADOW_RECEIVER_*)
#define CULL_FLAG_EDGE_TIERS 256u   // with CULL_FLAG_EDGE_LOD: tiers per edge (the edge shader), ranges culled by a bound

// Which dispatch of a frame (push constant of the cull shaders). SINGLE:
// frustum/LOD only (and records visibility for the next frame's early phase). With occlusion: EARLY draws the faces of the objects
// visible last frame (frustum-tested); the depth pyramid is built from them;
// LATE tests every object against it, draws the faces of those newly
// visible, writes every edge command, and records visibility for next frame.
#define CULL_PHASE_SINGLE 0u
#define CULL_PHASE_EARLY 1u
#define CULL_PHASE_LATE 2u
// A still frame (camera, scene and culling as last frame, whose visibility
// the late phase refined): like SINGLE, but only objects visible last frame
// are drawn (the others count as occluded); visibility is kept as it is.
#define CULL_PHASE_STILL 3u

// Edge LOD tiers (paper section 5).
#define TIER_FULL 0u     // start + middle + end textures
#define TIER_MIDDLE 1u   // middle texture only
#define TIER_CULLED 2u   // not drawn

#define CULL_UNIFORMS_SIZE 336
VEDUTE_STRUCT(CullUniforms) {
    vec4 planes[6];          // frustum planes: inside where dot(xyz, p) + w >= 0
    vec3 eye;
    float pixelsPerMetre;    // at unit distance (perspective), or per metre (orthographic)
    float lodFullPx;         // full tier from this projected size (px)
    float lodMiddlePx;       // middle tier from this one
    float lodFadePx;         // fade band (px)
    float maxEdgeDistance;   // no strokes beyond (m; 0: no limit)
    float landmarkMargin;    // frustum margin for landmarks (m)
    float strokeReachPx;     // stroke reach beyond an object (px)
    float sinMaxTilt;        // sin(max stroke tilt)
    float strokeReachM;      // stroke reach (m)
    float generalizeDistance;  // m (0: off)
    float pad0;
    float pad1;
    float pad2;
    uint objectCount;
    uint flags;              // CULL_FLAG_*
    uint workgroups;         // of the flat object dispatch (the deterministic scan's G)
    uint clusterCount;       // with CULL_FLAG_HIERARCHICAL
    mat4 viewProj;           // occlusion: bounds to the depth pyramid
    vec3 viewDir;            // unit view direction (orthographic depth slack)
    uint pyramidLevels;
    float depthSlack;        // fraction of the distance
    float depthSlackM;       // metres
    vec2 pyramidSize;        // base level size (texels)
    float bodyScale;         // panoramic height scaling (with CULL_FLAG_HEIGHT_SCALE)
    float roofScale;
    float pad3;
    float pad4;
    // Ground shadows (CULL_SHADOWS_ON): bounds grow by the shadow each
    // object casts, so one outside the view whose shadow falls inside stays.
    vec2 shadowOffsetPerMetre;     // ground offset of a point's shadow per metre of height above its object's base
    float shadowPenumbraPerMetre;  // soft shadows: penumbra width per metre of height
    uint shadows;                  // CULL_SHADOWS_ON or 0
    // Geometry LOD (issue 14; 0: off): coarse ranges for objects whose
    // projected size (lodPixels) is below coarseBelowPx, and prisms for
    // patches whose projected diameter is below generalizeBelowPx.
    float coarseBelowPx;
    float generalizeBelowPx;
    float pad5;
    float pad6;
    // Tileset level of detail (issue 15; GpuTile): a tile refines while its
    // screen-space error, measured from eye with pixelsPerMetre (the main
    // view's, in shadow map cascades too), exceeds maxScreenSpaceError px.
    float maxScreenSpaceError;
    uint tileCount;  // tiles of the scene (0: none, every object drawn)
    float pad7;
    float pad8;
};
#define CULL_SHADOWS_ON 1u
#define CULL_GROUP_SIZE 64
// Workgroups of CULL_GROUP_SIZE over n items.
#define CULL_GROUPS(n) (((n) + CULL_GROUP_SIZE - 1u) / CULL_GROUP_SIZE)
// objectLod word: bits 0-1 tier, bit 2 faces drawn in this dispatch's list,
// bit 3 faces drawn in the early phase, bits 16-31 fade (unorm16).
#define OBJECT_LOD_TIER_MASK 3u
#define OBJECT_LOD_FACES 4u
#define OBJECT_LOD_EARLY 8u
#define OBJECT_LOD_FADE_SHIFT 16
// Bit 4: the edge shader picks each edge's tier and fade (CULL_FLAG_EDGE_TIERS);
// the word's tier is then the best one the object's edges can reach.
#define OBJECT_LOD_PER_EDGE 16u

// The cull pass's descriptor set (cull_common.glsl).
#define CULL_BINDING_UNIFORMS 0
#define CULL_BINDING_OBJECTS 1
#define CULL_BINDING_FACE_COMMANDS 2
#define CULL_BINDING_EDGE_COMMANDS 3
#define CULL_BINDING_COUNTERS 4
#define CULL_BINDING_OBJECT_LOD 5
#define CULL_BINDING_GROUPS 6
#define CULL_BINDING_PYRAMID 7
#define CULL_BINDING_VISIBILITY 8
#define CULL_BINDING_CLUSTERS 9
#define CULL_BINDING_CLUSTER_WORK 10
#define CULL_BINDING_RECEIVERS 11  // with CULL_FLAG_RECEIVERS (SHADOW_RECEIVER_*)
#define CULL_BINDING_DRAW_RANGES 12  // per object: (firstIndex, indexCount, firstVertex, vertexCount) its commands drew
#define CULL_BINDING_TILES 13           // the scene's GpuTile table (read only)
#define CULL_BINDING_TILE_SELECTION 14  // per tile: 1 when selected this frame (cull_tiles.comp), else 0
#define CULL_STORAGE_BUFFERS 13  // every binding but the uniforms and the pyramid

// The indirect commands the cull pass writes, in 4-byte words:
// VkDrawIndexedIndirectCommand for faces, VkDrawIndirectCommand for edges.
#define FACE_COMMAND_WORDS 5
#define FACE_COMMAND_OBJECT 4  // firstInstance: the object
#define EDGE_COMMAND_WORDS 4
// Face commands: two lists of n commands (n: the object count, at least 1),
// the early (or single) phase's from command 0, the late phase's from
// CULL_LATE_FACE_FIRST(n). Edge commands: one list of n.
#define CULL_FACE_LISTS 2
#define CULL_LATE_FACE_FIRST(n) (n)

// Deterministic compaction's per-workgroup words (binding "groups", G object
// workgroups): face and edge command counts of workgroup g at
// CULL_GROUP_SUMS(g) and + 1, then their exclusive prefix sums (the
// workgroup's first command slots) at CULL_GROUP_BASES(G, g) and + 1.
#define CULL_GROUP_WORDS 8  // per workgroup (with CULL_GROUP_MERGE_*)
#define CULL_GROUP_SUMS(g) (2u * (g))
#define CULL_GROUP_BASES(G, g) (2u * (G) + 2u * (g))

// Hierarchical culling's work area (binding "clusterWork"; C clusters in
// CULL_GROUPS(C) groups, n objects): [0, C) the objects of each cluster
// listed in this phase (else 0; the early and still phases list only the
// clusters with an object visible last frame); from CLUSTER_WORK_SUMS(C) the listed objects per group;
// from CLUSTER_WORK_BASES(C) their exclusive prefix sums; from
// CLUSTER_WORK_LISTED(C) the objects of the visible clusters in object order
// (counters[CULL_COUNTER_LISTED] of them, at most n); from
// CLUSTER_WORK_EARLY(C, n) per cluster: 1 when an object of it was drawn in
// the early phase (cull.comp), 2 when the early cluster test kept it in the
// frustum without listing it (none seen last frame: the late phase lists
// it), else 0.
#define CLUSTER_WORK_SUMS(C) (C)
#define CLUSTER_WORK_BASES(C) ((C) + CULL_GROUPS(C))
#define CLUSTER_WORK_LISTED(C) ((C) + 2u * CULL_GROUPS(C))
#define CLUSTER_WORK_EARLY(C, n) (CLUSTER_WORK_LISTED(C) + (n))
#define CLUSTER_WORK_WORDS(C, n) (CLUSTER_WORK_EARLY(C, n) + (C))

// What the cull pass leaves for the passes and the stats (one per frame slot).
// counters: [0] face draws, [1] edge draws, [2] full-tier draws, [3] middle-tier
// draws, [4] edges drawn (sum), [5] objects culled by the frustum, [6]-[7] generalization,
// [8] face draws of the late phase (their commands start at CULL_LATE_FACE_FIRST), [9] occluded.
#define CULL_COUNTER_FACE_DRAWS 0
#define CULL_COUNTER_EDGE_DRAWS 1
#define CULL_COUNTER_FULL 2
#define CULL_COUNTER_MIDDLE 3
#define CULL_COUNTER_EDGES 4
#define CULL_COUNTER_FRUSTUM_CULLED 5
#define CULL_COUNTER_PRISMS 6        // generalized patches drawn
#define CULL_COUNTER_GENERALIZED 7   // objects left out by generalization (replaced buildings, unused prisms,
                                     // trees below TREE_MIN_PX)
#define CULL_COUNTER_FACE_DRAWS_LATE 8
#define CULL_COUNTER_OCCLUDED 9      // hidden by the depth pyramid, not drawn: objects in the frustum,
                                     // and every object of a cluster dropped whole (some of them may
                                     // lie outside the frustum or be generalized away)
#define CULL_COUNTER_CLUSTERS 10     // visible clusters (hierarchical)
#define CULL_COUNTER_LISTED 11       // objects of the listed clusters, tested one by one
#define CULL_COUNTER_DISPATCH 12     // [12..14]: indirect dispatch over the visible clusters
#define CULL_COUNTER_EDGES_FULL 15   // of CULL_COUNTER_EDGES, those of full-tier objects
#define CULL_COUNTER_CLUSTERS_OCCLUDED 16  // clusters dropped whole before the late phase
#define CULL_COUNTER_MERGED_FACE_DRAWS 17       // merged face draws of the single or early phase
#define CULL_COUNTER_MERGED_FACE_DRAWS_LATE 18  // ... of the late phase
#define CULL_COUNTER_MERGED_EDGE_DRAWS 19       // merged edge draws (single or late phase)
#define CULL_COUNTER_TILES_SELECTED 20          // tileset tiles selected by screen-space error (GpuTile)
#define CULL_COUNTERS 21

// Merged draws (cull_merge*.comp, issue 14): runs of consecutive drawn
// records of one object workgroup whose emitted ranges are contiguous become
// one draw. Faces: the face shaders take the object from the vertex, not
// firstInstance (the run's first record). Edges: the stroke shaders read the
// LOD word of firstInstance, so a run holds only records whose words draw
// alike (CULL_MERGE_EDGE_KEY). The face lists follow the per-record ones in
// the face command buffer (CULL_FACE_LISTS_MERGED lists of n), from
// CULL_MERGED_FACE_FIRST(n) and CULL_MERGED_LATE_FACE_FIRST(n); the edge list
// the per-record one, from CULL_MERGED_EDGE_FIRST(n) (CULL_EDGE_LISTS_MERGED
// lists of n). Deterministic placement: workgroup g's face and edge run counts
// at CULL_GROUP_MERGE_SUMS(G, g) and + 1, its first slots at
// CULL_GROUP_MERGE_BASES(G, g) and + 1 (binding "groups").
#define CULL_FACE_LISTS_MERGED 4
#define CULL_MERGED_FACE_FIRST(n) (2u * (n))
#define CULL_MERGED_LATE_FACE_FIRST(n) (3u * (n))
#define CULL_EDGE_LISTS_MERGED 2
#define CULL_MERGED_EDGE_FIRST(n) (n)
#define CULL_GROUP_MERGE_SUMS(G, g) (4u * (G) + 2u * (g))
#define CULL_GROUP_MERGE_BASES(G, g) (6u * (G) + 2u * (g))
// What the edge shaders make of an objectLod word: per-edge tiers (their own
// tier and fade), else the word's tier and fade.
#define CULL_MERGE_EDGE_KEY(lod) \
    (((lod) & OBJECT_LOD_PER_EDGE) != 0u ? OBJECT_LOD_PER_EDGE : ((lod) & (OBJECT_LOD_TIER_MASK | 0xffff0000u)))

// Depth pyramid (depth_pyramid_*.comp, read by the late cull phase): one
// dispatch for every level, workgroups of PYRAMID_GROUP_SIZE x
// PYRAMID_GROUP_SIZE threads, each a tile of PYRAMID_TILE base texels a
// side; at most PYRAMID_MAX_LEVELS levels (the shader's tile depth: 4x4
// texels a thread, then four halvings in shared memory).
#define PYRAMID_GROUP_SIZE 16
#define PYRAMID_TILE (4u * PYRAMID_GROUP_SIZE)
#define PYRAMID_MAX_LEVELS 7u
#define PYRAMID_PUSH_SIZE 16
VEDUTE_STRUCT(PyramidPush) {  // push constants
    uvec2 srcSize;  // texels of the level below (level 0: pixels of the depth buffer)
    uvec2 dstSize;  // texels of this level
};

// Ground shadows (paper section 7; render/shadow_pass.hpp): the types, and
// the pass's per-frame constants (a read-only std140 storage buffer, see FrameUniforms).
#define SHADOW_TYPE_NONE 0u
#define SHADOW_TYPE_HARD 1u
#define SHADOW_TYPE_SOFT 2u
#define SHADOW_TYPE_HATCHED 3u
// Shadow draws (indexed, SHADOW_QUAD_CORNERS vertices a quad, see
// shadow_caster.glsl): gl_VertexIndex / SHADOW_QUAD_CORNERS is an edge of
// the edge buffer whose GpuEdge::building is the object (EDGES), or an edge
// of the object firstInstance (OBJECT_EDGES), or a slot of the frame's
// caster list the command step wrote, an edge of the object
// GpuEdge::building (CASTERS).
#define SHADOW_SOURCE_EDGES 0u
#define SHADOW_SOURCE_OBJECT_EDGES 1u
#define SHADOW_SOURCE_CASTERS 2u
#define SHADOW_UNIFORMS_SIZE 80
VEDUTE_STRUCT(ShadowUniforms) {
    vec4 color;                // rgb: shadow colour (linear), a: opacity
    vec2 offsetPerMetre;       // ground offset of a point's shadow per metre of height (-L.xy / L.z)
    float penumbraPerMetre;    // soft: penumbra width per metre of height (0: hard edges)
    uint type;                 // SHADOW_TYPE_*
    vec2 hatchNormal;          // hatched: unit world xy direction across the lines
    float hatchSpacing;        // metres between line centres
    float hatchHalfWidth;      // metres
    uint hatchCross;           // 1: a second set of lines at right angles
    uint source;               // SHADOW_SOURCE_*: what a draw's vertices and instance are
    float depthPull;           // quads move toward the eye by this fraction of their distance (perspective)
    float depthPullM;          // or by this many metres (orthographic)
    float bodyScale;           // panoramic height scaling (height_scale.glsl), as the faces draw it
    float roofScale;
    uint heightScaled;         // 1 when a factor is not 1
    uint closedShells;         // 1: faces wind outward consistently (SceneBuffers::closedShells)
};

// Shadow map receivers (render/shadow_map_pass.hpp, shadow_receivers.comp):
// per cascade a grid over the light's view (its NDC xy square) whose cells
// hold, for the faces the main view draws there, how far from the light
// the farthest of them lies: floatBitsToUint(2 - z), z the light's NDC
// depth (reversed: 1 near the light), less a margin; 0 where none. The
// cascade's cull keeps a caster only where its nearest point is at least
// as near the light as that (z_caster >= 2 - cell). A coarse grid
// (SHADOW_RECEIVER_COARSE, each cell the max of 8 x 8 fine ones) follows
// the fine one; casters covering more than SHADOW_RECEIVER_FINE_MAX fine
// cells test the coarse cells.
#define SHADOW_RECEIVER_GRID 128u
#define SHADOW_RECEIVER_COARSE 16u
#define SHADOW_RECEIVER_WORDS (SHADOW_RECEIVER_GRID * SHADOW_RECEIVER_GRID + SHADOW_RECEIVER_COARSE * SHADOW_RECEIVER_COARSE)
#define SHADOW_RECEIVER_FINE_MAX 64
#define SHADOW_RECEIVER_GROUP 64

// The compute stroke path (render/compute_stroke_pass.hpp, stroke_*.comp):
// the screen in STROKE_TILE x STROKE_TILE pixel tiles, a workgroup each;
// its per-frame constants are words of a storage buffer (STROKE_PARAM_*),
// what it counts words of a control buffer (STROKE_COUNTER_*, the bin
// passes' indirect dispatch at STROKE_COUNTER_DISPATCH). A stroke record is
// STROKE_RECORD_VEC4 vec4s (stroke_common.glsl).
#define STROKE_TILE 16
#define STROKE_GROUP 64
#define STROKE_RECORD_VEC4 6
#define STROKE_PARAM_HOST_COMMANDS 0
#define STROKE_PARAM_INDIRECT_MAX 1
#define STROKE_PARAM_INDIRECT_FIRST 2
#define STROKE_PARAM_INDIRECT_COUNT_WORD 3
#define STROKE_PARAM_TILES_X 4
#define STROKE_PARAM_TILES_Y 5
#define STROKE_PARAM_STROKE_CAPACITY 6
#define STROKE_PARAM_LIST_CAPACITY 7
#define STROKE_PARAM_HIDDEN 8
#define STROKE_PARAM_WIDTH 9
#define STROKE_PARAM_HEIGHT 10
#define STROKE_PARAMS 12
#define STROKE_COUNTER_SUBMITTED 0
#define STROKE_COUNTER_DRAWN 1
#define STROKE_COUNTER_ENTRIES 2
#define STROKE_COUNTER_TILE_MAX 3
#define STROKE_COUNTER_DISPATCH 4
#define STROKE_COUNTER_COMMANDS 7
#define STROKE_COUNTERS 8

// Tileset level of detail (issue 15, render/tile_selection.hpp): one record
// per tile of a 3D Tiles tileset, in breadth-first order (a tile's children
// are consecutive), uploaded once; GpuObject::tile names an object's tile.
// Per frame cull_tiles.comp selects tiles by screen-space error
// sse = geometricError * pixelsPerMetre / distance (orthographic:
// geometricError * pixelsPerMetre): a tile refines when it has children,
// every child with content is resident, and its sse exceeds
// CullUniforms::maxScreenSpaceError (a tile without content always
// refines); it is selected when it has content, is resident, every
// ancestor refines, and it is ADD or does not refine itself (REPLACE).
// Streaming clears TILE_FLAG_RESIDENT while a tile's content is not loaded:
// its parent then stands in for it.
#define GPU_NO_TILE 0xffffffffu
#define TILE_FLAG_ADD 1u       // its content stays when its children are drawn (else REPLACE)
#define TILE_FLAG_CONTENT 2u   // it has content (objects)
#define TILE_FLAG_RESIDENT 4u  // its content is loaded (always, until streaming)
#define GPU_TILE_SIZE 48
VEDUTE_STRUCT(GpuTile) {
    vec4 sphere;           // bounding sphere in the scene's frame: xyz centre, w radius (m)
    float geometricError;  // m
    uint parent;           // GPU_NO_TILE at the root
    uint firstChild;       // its children: [firstChild, firstChild + childCount)
    uint childCount;
    uint flags;            // TILE_FLAG_*
    uint depth;            // 0 at the root
    uint firstObject;      // its objects (consecutive): [firstObject, firstObject + objectCount)
    uint objectCount;
};

#ifdef __cplusplus
}  // namespace vedute::gpu
#undef VEDUTE_STRUCT
#endif
#endif
