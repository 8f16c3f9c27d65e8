// A rendering style: palette, tones, light, fog. Styles are data: JSON files
// in styles/ (loaded by render/style_file), never code.
#pragma once

#include "shared_types.h"

#include <glm/vec3.hpp>

#include <array>
#include <string>

namespace vedute::render {

struct Camera;
struct ImageWindow;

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

// A loaded model's own colours (glTF baseColorFactor, CityMesh::hintColors)
// as a hint inside the style's tones: tone.frag moves each palette tone
// toward the hint's chroma at the tone's own luminance (see tone.frag),
// by `strength` (0: palette only, 1: the hint's hue fully). Faces without a
// hint (the synthetic city, CityJSON, OSM) are unaffected.
struct ModelColorStyle {
    float strength = 0.5f;  // 0..1
};

// Palette rows (see shared_types.h): surface classes, then landmarks.
enum class PaletteRow : int {
    Wall = SURFACE_WALL, Roof = SURFACE_ROOF, Ground = SURFACE_GROUND, Street = SURFACE_STREET,
    Block = SURFACE_BLOCK, Park = SURFACE_PARK, Square = SURFACE_SQUARE,
    Window = SURFACE_WINDOW, Door = SURFACE_DOOR, Tree = SURFACE_TREE,
    LandmarkWall = PALETTE_LANDMARK_WALL, LandmarkRoof = PALETTE_LANDMARK_ROOF,
};
inline constexpr int kPaletteRows = PALETTE_ROWS;
// JSON key of each palette row, in row order.
extern const std::array<const char*, kPaletteRows> kPaletteRowNames;

// Expressive edges (paper section 5): textured strokes along feature edges.
struct EdgeClassStyle {
    bool enabled = true;
    float width = 1.0f;           // px or m (EdgeStyle::worldUnits)
    glm::vec3 color{0.1f};        // linear
    float brightness = 1.0f;      // multiplies the colour
    float alpha = 1.0f;           // transparency: 0 invisible .. 1 opaque
};

struct Jitter {
    float mean = 0.0f, spread = 0.0f;  // value = mean + spread * r, r uniform in [-1, 1] per edge
};

// Edge LOD (paper section 5), applied by the cull pass per object.
struct EdgeLodStyle {
    bool enabled = true;
    float fullPx = 60.0f;    // projected object diameter from which edges get start/middle/end
    float middlePx = 14.0f;  // from which they get the middle texture only; below: not drawn
    float fadePx = 10.0f;    // band above middlePx over which strokes fade in
    float maxDistance = 0.0f;  // metres; beyond it no edges (0: no limit)
    float landmarkMargin = 50.0f;  // landmarks stay while within this many metres of the frustum
    float generalizeDistance = 0.0f;  // metres; patches farther away are drawn as one prism (0: off)
    // Two-phase Hi-Z occlusion culling (GPU-driven frames). Never used while
    // hidden edges are drawn: those need the occluded objects.
    bool occlusionCulling = true;
    // "tier_by": "edge" (the paper's way; the panorama preset): each edge's
    // tier and fade from its own projected length and distance, chosen in the
    // edge shader; "object" (the default): every edge of an object gets the
    // tier of its bounding sphere's size.
    bool tierByEdge = false;
};

struct EdgeStyle {
    bool enabled = false;
    // Stroke textures: a procedural set ("ink", "pencil", "brush", "dashed",
    // "charcoal") or three image files.
    std::string procedural = "ink";
    std::string startImage, middleImage, endImage;  // all three set: use these files
    bool worldUnits = false;      // widths in metres instead of pixels
    float capLengthPx = 10.0f;    // length of the start and end textures along the stroke
    float periodPx = 40.0f;       // length over which the middle texture repeats once
    Jitter overshoot{2.0f, 1.5f}; // px (or fractions of the edge length with relativeLength); < 0 stops short
    bool relativeLength = false;
    Jitter tiltDeg{0.0f, 1.0f};   // rotation of the stroke about its midpoint, degrees
    float widthSpread = 0.0f, brightnessSpread = 0.0f, alphaSpread = 0.0f;  // relative per-edge jitter
    uint32_t seed = 1;            // jitter seed: same seed, same strokes
    bool selectFeatures = false;  // select by crease angle and silhouette instead of by class
    float creaseAngleDeg = 30.0f;
    float depthBias = 0.0005f;    // constant view-space pull toward the eye, fraction of distance
    float slopeBias = 1.0f;       // scales the slope-dependent pull (see edge_pass.cpp)
    bool hiddenEnabled = false;   // draw hidden edges faint (and dashed) instead of removing them
    float hiddenAlpha = 0.25f;
    float hiddenDashPx = 6.0f;    // 0: solid
    std::array<EdgeClassStyle, 10> classes{};  // by city::EdgeClass
    EdgeLodStyle lod;
};

// Buildings shadow each other's faces (beyond the paper): a depth map from
// the light over the visible part of the city; a lit face another object
// hides from the light takes its palette's dark tone (no realistic
// darkening), strokes stay as they are. Ground shadows are separate.
struct ShadowMapStyle {
    bool enabled = false;
    uint32_t resolution = 2048;  // texels per side
    float distance = 0.0f;       // covers the view up to this far (m; 0: its far plane or the scene's end)
    int cascades = 3;            // maps, each for a farther slice of the view (1..SHADOW_CASCADES_MAX)
    float bias = 0.3f;           // depth bias toward the light (m), against self-shadowing
};

// Procedural windows on walls (paper section 8, figure 9), drawn by the
// face shader from each object's floor height and each wall's width: rows
// of single windows near, one band per floor farther, nothing far; chosen
// by the on-screen height of one floor and cross-faded over `fadePx`.
struct WindowStyle {
    bool enabled = false;
    float floorHeight = 3.0f;  // m, for objects that do not know theirs (loaded models)
    float bayWidth = 3.0f;     // m: a wall of width w has round(w / bayWidth) columns
    float width = 0.45f;       // window width, fraction of a bay
    float height = 0.5f;       // window height, fraction of a floor
    float sill = 0.25f;        // window bottom above its floor, fraction of a floor
    float windowsPx = 12.0f;   // single windows from this floor height on screen (px)
    float bandsPx = 4.0f;      // floor bands from this one; below it none
    float fadePx = 4.0f;       // each level fades in over this many px above its threshold
};

// Panoramic height scaling (paper section 2): bodies (ground to eave) and
// roofs (above the eave) scaled in height by separate factors, on the GPU.
struct HeightScaleStyle {
    float body = 1.0f;
    float roof = 1.0f;
};

// Ground shadows (paper section 7): the region each building shadows on the
// ground along the light, darkened in the shadow colour (render/shadow_pass.hpp).
enum class ShadowType { None, Hard, Soft, Hatched };

struct HatchStyle {
    float angleDeg = 45.0f;  // of the lines, counter-clockwise from the world x axis (east)
    float spacing = 2.0f;    // metres between line centres
    float width = 0.4f;      // metres
    bool cross = false;      // a second set at right angles
};

struct ShadowStyle {
    ShadowType type = ShadowType::None;
    glm::vec3 color{0.1f};  // linear
    float opacity = 0.35f;  // 0..1: how far the ground moves toward the colour
    // Soft: the light's angular diameter (degrees). The penumbra grows with
    // the distance from the caster: softness x distance along the light ray.
    float softnessDeg = 2.0f;
    HatchStyle hatch;
};

// Geometry LOD for the far field (issue 14; render/geometry_lod.hpp): 0 turns each off.
struct GeometryLodStyle {
    float coarseBelowPx = 0.0f;      // objects smaller on screen (lodPixels) draw their coarse range; landmarks never
    float generalizeBelowPx = 0.0f;  // patches of a projected diameter below this draw their prism
};

struct Style {
    std::string name = "default";
    glm::vec3 sky{0.6f, 0.7f, 0.8f};  // linear RGB
    LightStyle light;
    ToneStyle tone;
    FogStyle fog;
    // [row][tone]: dark, mid, light, linear RGB.
    std::array<std::array<glm::vec3, 3>, kPaletteRows> palette{};
    ModelColorStyle modelColors;
    EdgeStyle edges;
    ShadowMapStyle shadowMap;
    WindowStyle windows;
    HeightScaleStyle heightScale;
    ShadowStyle shadows;
    GeometryLodStyle geometryLod;
};

// The unit vector toward the light for a camera.
glm::vec3 lightDirection(const LightStyle& l, const Camera& cam);

// Fills the per-frame uniforms from a style and camera for a target size.
gpu::FrameUniforms frameUniforms(const Style& s, const Camera& cam, uint32_t width, uint32_t height);
// The same for a window of a larger image (a poster's tile): the whole
// image's pixel scale and aspect, the window's cropped projection and size.
gpu::FrameUniforms frameUniforms(const Style& s, const Camera& cam, const ImageWindow& window);
// Fills the edge pass's uniforms (the stroke atlas holds one set: layers 0-2).
gpu::EdgeUniforms edgeUniforms(const EdgeStyle& e);

}  // namespace vedute::render
