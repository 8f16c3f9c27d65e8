// Structs shared by C++ and GLSL: one definition, std140/std430-compatible
// layout (vec4-aligned members only, so both sides agree without padding rules).
#ifndef VEDUTE_SHARED_TYPES_H
#define VEDUTE_SHARED_TYPES_H

#ifdef __cplusplus
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <cstdint>
namespace vedute::gpu {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
using uint = uint32_t;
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

// Per-frame constants, one uniform buffer per frame in flight.
VEDUTE_STRUCT(FrameUniforms) {
    mat4 viewProj;
    vec4 eye;          // xyz camera position, w unused
    vec4 lightDir;     // xyz unit vector toward the light, w unused
    vec4 toneThresholds;  // x: dark/mid threshold, y: mid/light threshold, z: tone levels (2 or 3)
    vec4 sky;          // background colour (linear RGB), w unused
    vec4 fogColor;     // rgb fog colour (linear)
    vec4 fogRange;     // x: start distance, y: end distance (metres), z: strength 0..1 (0 = off)
    vec4 palette[PALETTE_ROWS * 3];  // [row * 3 + tone], tone 0 dark, 1 mid, 2 light; linear RGB
};

#ifdef __cplusplus
}  // namespace vedute::gpu
#undef VEDUTE_STRUCT
#endif
#endif
