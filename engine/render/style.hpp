// A rendering style: palette, tones, light, fog. Styles are data: JSON files
// in styles/ (loaded by io/style_loader), never code.
#pragma once

#include "shared_types.h"

#include <glm/vec3.hpp>

#include <array>
#include <string>

namespace vedute::render {

struct Camera;

enum class LightSpace { World, Camera };

struct LightStyle {
    // Where the light comes from: azimuth clockwise from north (World) or
    // from the view direction projected on the ground (Camera; 270-315 is
    // the upper left of the image), and elevation above the horizon.
    float azimuthDeg = 290.0f;
    float elevationDeg = 40.0f;
    LightSpace space = LightSpace::Camera;
};

struct ToneStyle {
    int levels = 3;           // 2 or 3
    float darkBelow = 0.1f;   // dot(N, L) below this: dark tone
    float lightAbove = 0.5f;  // dot(N, L) at or above this: light tone (3 levels)
};

struct FogStyle {
    bool enabled = false;
    glm::vec3 color{0.8f};  // linear
    // Start and end distances as multiples of the eye-to-target distance.
    float start = 1.0f, end = 2.5f;
    float strength = 0.6f;
};

// Palette rows (see shared_types.h): surface classes, then landmarks.
enum class PaletteRow : int {
    Wall = SURFACE_WALL, Roof = SURFACE_ROOF, Ground = SURFACE_GROUND, Street = SURFACE_STREET,
    Block = SURFACE_BLOCK, Park = SURFACE_PARK, Square = SURFACE_SQUARE,
    LandmarkWall = PALETTE_LANDMARK_WALL, LandmarkRoof = PALETTE_LANDMARK_ROOF,
};
inline constexpr int kPaletteRows = PALETTE_ROWS;
// JSON key of each palette row, in row order.
extern const std::array<const char*, kPaletteRows> kPaletteRowNames;

struct Style {
    std::string name = "default";
    glm::vec3 sky{0.6f, 0.7f, 0.8f};  // linear RGB
    LightStyle light;
    ToneStyle tone;
    FogStyle fog;
    // [row][tone]: dark, mid, light, linear RGB.
    std::array<std::array<glm::vec3, 3>, kPaletteRows> palette{};
};

// The unit vector toward the light for a camera.
glm::vec3 lightDirection(const LightStyle& l, const Camera& cam);

// Fills the per-frame uniforms from a style and camera.
gpu::FrameUniforms frameUniforms(const Style& s, const Camera& cam, float aspect);

}  // namespace vedute::render
