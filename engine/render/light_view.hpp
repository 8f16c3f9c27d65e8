// The light's view for the shadow map: an orthographic camera looking along
// the light that sees every point of the scene the main view can see (its
// frustum, cut at a distance, inside the scene's box) and every object
// between those points and the light.
#pragma once

#include "render/camera.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace vedute::render {

struct LightView {
    Camera camera;     // orthographic, looking along -towardLight
    float aspect = 1.0f;
    glm::mat4 viewProj{1.0f};
    float depthRange = 1.0f;  // far - near (m): map depth units per metre are 1 / depthRange
};

// view/aspect: the main camera; towardLight: unit vector toward the light;
// boxMin/boxMax: the scene's bounds; the part of the view frustum between
// the view depths sliceNear and sliceFar (0: its near / far plane).
LightView fitLightView(const Camera& view, float aspect, glm::vec3 towardLight, glm::vec3 boxMin, glm::vec3 boxMax,
                       float sliceNear, float sliceFar);

// Where each of `count` cascades ends, in view depth: between the nearest
// point of the scene box (at least the near plane) and the nearer of
// maxDistance (0: none), the far plane and the farthest corner of the box,
// mostly logarithmic with a uniform share (the "practical" split: fine
// texels near the eye, no cascade wasted far away).
// Orthographic views get one cascade (their texels need no grading).
std::vector<float> cascadeEnds(const Camera& view, glm::vec3 boxMin, glm::vec3 boxMax, float maxDistance, int count);

// How many cascades (1..maxCount) the view needs: the fewest whose map
// texels (resolution per side) are at most about one pixel of an
// imageHeight-pixel image where each cascade begins (its nearest view
// depth); maxCount where no fewer are. A bird's-eye view of a city (depth
// range of a few times) needs one; a street view (centimetres to
// kilometres) all of them.
int cascadesNeeded(const Camera& view, float aspect, uint32_t imageHeight, glm::vec3 towardLight, glm::vec3 boxMin,
                   glm::vec3 boxMax, float maxDistance, uint32_t resolution, int maxCount);

}  // namespace vedute::render
