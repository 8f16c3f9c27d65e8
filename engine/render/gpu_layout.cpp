// Compile-time checks of what C++ shares with the shaders (shared_types.h):
// struct sizes, the offsets of every 16-byte-aligned member (the layout
// rules of shared_types.h: where C++ and std140/std430 could part), the
// indirect-command sizes, and the enums copied from city/mesh.hpp. Here, not
// in city/, because the city layer knows nothing of the GPU. The GPU side is
// checked by tests/render/test_gpu_layout.cpp. No code: only static_asserts.
#include "city/mesh.hpp"
#include "city/trees.hpp"
#include "render/style.hpp"
#include "shared_types.h"

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <tuple>

namespace vedute::render {

namespace {

using namespace gpu;

#define AT(S, member, offset) static_assert(offsetof(S, member) == (offset), #S "::" #member " moved")

static_assert(sizeof(FrameUniforms) == FRAME_UNIFORMS_SIZE);
AT(FrameUniforms, viewProj, 0);
AT(FrameUniforms, eye, 64);
AT(FrameUniforms, lightDir, 80);
AT(FrameUniforms, darkBelow, 96);
AT(FrameUniforms, sky, 112);
AT(FrameUniforms, fogColor, 128);
AT(FrameUniforms, fogStart, 144);
AT(FrameUniforms, viewDir, 160);
AT(FrameUniforms, orthographic, 172);
AT(FrameUniforms, viewportSize, 176);
AT(FrameUniforms, palette, 192);
AT(FrameUniforms, lightViewProj, 192 + PALETTE_ROWS * 3 * 16);
AT(FrameUniforms, cascadeFar, 192 + PALETTE_ROWS * 3 * 16 + SHADOW_CASCADES_MAX * 64);
AT(FrameUniforms, shadowCascades, 192 + PALETTE_ROWS * 3 * 16 + SHADOW_CASCADES_MAX * 64 + 48);
AT(FrameUniforms, selectedObject, 192 + PALETTE_ROWS * 3 * 16 + SHADOW_CASCADES_MAX * 64 + 56);
AT(FrameUniforms, selectionColor, 192 + PALETTE_ROWS * 3 * 16 + SHADOW_CASCADES_MAX * 64 + 60);
AT(FrameUniforms, windowShape, 1088);
AT(FrameUniforms, windowFloorHeight, 1104);
AT(FrameUniforms, windowsEnabled, 1120);
AT(FrameUniforms, imageSize, 1136);
AT(FrameUniforms, imageOffset, 1144);

static_assert(sizeof(EdgeUniforms) == EDGE_UNIFORMS_SIZE);
AT(EdgeUniforms, classColor, 0);
AT(EdgeUniforms, classWidth, 16 * EDGE_CLASS_COUNT);
AT(EdgeUniforms, overshootMean, 32 * EDGE_CLASS_COUNT);
AT(EdgeUniforms, widthSpread, 32 * EDGE_CLASS_COUNT + 16);
AT(EdgeUniforms, capLengthPx, 32 * EDGE_CLASS_COUNT + 32);
AT(EdgeUniforms, depthBias, 32 * EDGE_CLASS_COUNT + 48);
AT(EdgeUniforms, hiddenAlpha, 32 * EDGE_CLASS_COUNT + 64);
AT(EdgeUniforms, flags, 32 * EDGE_CLASS_COUNT + 72);
AT(EdgeUniforms, lod, 32 * EDGE_CLASS_COUNT + 80);

static_assert(sizeof(GpuEdge) == GPU_EDGE_SIZE);
AT(GpuEdge, p0, 0);
AT(GpuEdge, importance, 12);
AT(GpuEdge, p1, 16);
AT(GpuEdge, building, 28);
AT(GpuEdge, n0, 32);

static_assert(sizeof(GpuObject) == GPU_OBJECT_SIZE);
AT(GpuObject, sphere, 0);
AT(GpuObject, boxMin, 16);
AT(GpuObject, boxMax, 32);
AT(GpuObject, firstIndex, 48);
AT(GpuObject, flags, 64);
AT(GpuObject, patchCentre, 80);
AT(GpuObject, ground, 92);
AT(GpuObject, coarseFirstIndex, 96);
AT(GpuObject, coarseIndexCount, 100);
AT(GpuObject, patchRadius, 104);
AT(GpuObject, tile, 108);

static_assert(sizeof(GpuCluster) == GPU_CLUSTER_SIZE);
AT(GpuCluster, boxMin, 0);
AT(GpuCluster, maxObjectRadius, 12);
AT(GpuCluster, boxMax, 16);
AT(GpuCluster, hasLandmark, 28);
AT(GpuCluster, sphere, 32);
AT(GpuCluster, firstObject, 48);
AT(GpuCluster, patchCentre, 64);
AT(GpuCluster, wholePatch, 76);

static_assert(sizeof(PyramidPush) == PYRAMID_PUSH_SIZE);
AT(PyramidPush, dstSize, 8);

static_assert(sizeof(CullUniforms) == CULL_UNIFORMS_SIZE);
AT(CullUniforms, planes, 0);
AT(CullUniforms, eye, 96);
AT(CullUniforms, pixelsPerMetre, 108);
AT(CullUniforms, lodFullPx, 112);
AT(CullUniforms, landmarkMargin, 128);
AT(CullUniforms, generalizeDistance, 144);
AT(CullUniforms, objectCount, 160);
AT(CullUniforms, flags, 164);
AT(CullUniforms, workgroups, 168);
AT(CullUniforms, clusterCount, 172);
AT(CullUniforms, viewProj, 176);
AT(CullUniforms, viewDir, 240);
AT(CullUniforms, pyramidLevels, 252);
AT(CullUniforms, depthSlack, 256);
AT(CullUniforms, pyramidSize, 264);
AT(CullUniforms, bodyScale, 272);
AT(CullUniforms, shadowOffsetPerMetre, 288);
AT(CullUniforms, shadows, 300);
AT(CullUniforms, coarseBelowPx, 304);
AT(CullUniforms, generalizeBelowPx, 308);
AT(CullUniforms, maxScreenSpaceError, 320);
AT(CullUniforms, tileCount, 324);

static_assert(sizeof(GpuTile) == GPU_TILE_SIZE);
AT(GpuTile, sphere, 0);
AT(GpuTile, geometricError, 16);
AT(GpuTile, childCount, 28);
AT(GpuTile, flags, 32);
AT(GpuTile, objectCount, 44);

static_assert(sizeof(ShadowUniforms) == SHADOW_UNIFORMS_SIZE);
AT(ShadowUniforms, color, 0);
AT(ShadowUniforms, offsetPerMetre, 16);
AT(ShadowUniforms, type, 28);
AT(ShadowUniforms, hatchNormal, 32);
AT(ShadowUniforms, hatchCross, 48);
AT(ShadowUniforms, depthPullM, 60);
AT(ShadowUniforms, bodyScale, 64);

#undef AT

// The commands the cull shaders write are the ones vkCmdDraw*Indirect* reads.
static_assert(sizeof(VkDrawIndexedIndirectCommand) == 4 * FACE_COMMAND_WORDS);
static_assert(offsetof(VkDrawIndexedIndirectCommand, firstInstance) == 4 * FACE_COMMAND_OBJECT);
static_assert(sizeof(VkDrawIndirectCommand) == 4 * EDGE_COMMAND_WORDS);
// The indirect dispatch over the visible clusters (three words) and every counter fit the counters.
static_assert(CULL_COUNTER_DISPATCH + 3 <= CULL_COUNTERS && CULL_COUNTER_CLUSTERS_OCCLUDED < CULL_COUNTERS);
static_assert(CULL_BINDING_TILE_SELECTION + 1 == CULL_STORAGE_BUFFERS + 2);  // + the uniforms and the pyramid
// The tiers fit their mask, below the flag bits and the fade.
static_assert(TIER_CULLED <= OBJECT_LOD_TIER_MASK && OBJECT_LOD_TIER_MASK < OBJECT_LOD_FACES &&
              OBJECT_LOD_EARLY < (1u << OBJECT_LOD_FADE_SHIFT));
// The per-edge mark is a bit of its own, below the fade.
static_assert(OBJECT_LOD_PER_EDGE > OBJECT_LOD_EARLY && OBJECT_LOD_PER_EDGE < (1u << OBJECT_LOD_FADE_SHIFT));

// Enums copied from city/mesh.hpp, value by value.
static_assert(uint32_t(city::SurfaceClass::Wall) == SURFACE_WALL);
static_assert(uint32_t(city::SurfaceClass::Roof) == SURFACE_ROOF);
static_assert(uint32_t(city::SurfaceClass::Ground) == SURFACE_GROUND);
static_assert(uint32_t(city::SurfaceClass::Street) == SURFACE_STREET);
static_assert(uint32_t(city::SurfaceClass::Block) == SURFACE_BLOCK);
static_assert(uint32_t(city::SurfaceClass::Park) == SURFACE_PARK);
static_assert(uint32_t(city::SurfaceClass::Square) == SURFACE_SQUARE);
static_assert(uint32_t(city::SurfaceClass::Window) == SURFACE_WINDOW);
static_assert(uint32_t(city::SurfaceClass::Door) == SURFACE_DOOR);
static_assert(uint32_t(city::SurfaceClass::Tree) == SURFACE_TREE);
static_assert(TREE_LOD_SIZE == 2.0 * double(city::kTreeMaxCrown));  // the cull pass measures trees by the largest crown
static_assert(TREE_EDGES == city::kTreeEdges);
static_assert(float(TREE_TRUNK_RADIUS) == city::kTreeTrunkRadius);  // the ground shadows read a tree's edges by position (tree_mesh.cpp)
static_assert(city::kSurfaceClassCount == SURFACE_CLASS_COUNT);
static_assert(SURFACE_CLASS_COUNT - 1 <= int(MATERIAL_CLASS_MASK));
static_assert(PALETTE_LANDMARK_WALL == SURFACE_CLASS_COUNT && PALETTE_LANDMARK_ROOF == SURFACE_CLASS_COUNT + 1 &&
              PALETTE_ROWS == SURFACE_CLASS_COUNT + 2 && kPaletteRows == PALETTE_ROWS);

static_assert(uint32_t(city::EdgeClass::GroundOutline) == EDGE_GROUND_OUTLINE);
static_assert(uint32_t(city::EdgeClass::VerticalCorner) == EDGE_VERTICAL_CORNER);
static_assert(uint32_t(city::EdgeClass::Eave) == EDGE_EAVE);
static_assert(uint32_t(city::EdgeClass::Ridge) == EDGE_RIDGE);
static_assert(uint32_t(city::EdgeClass::Hip) == EDGE_HIP);
static_assert(uint32_t(city::EdgeClass::Rake) == EDGE_RAKE);
static_assert(uint32_t(city::EdgeClass::RoofOutline) == EDGE_ROOF_OUTLINE);
static_assert(uint32_t(city::EdgeClass::Crease) == EDGE_CREASE);
static_assert(uint32_t(city::EdgeClass::Smooth) == EDGE_SMOOTH);
static_assert(uint32_t(city::EdgeClass::Boundary) == EDGE_BOUNDARY);
static_assert(city::kEdgeClassCount == EDGE_CLASS_COUNT);
static_assert(EDGE_CLASS_COUNT - 1 <= int(EDGE_CLASS_MASK));
static_assert(std::tuple_size_v<decltype(EdgeStyle::classes)> == EDGE_CLASS_COUNT);  // EdgeUniforms::classColor

}  // namespace

}  // namespace vedute::render
