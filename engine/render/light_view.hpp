// The light's view for the shadow map: an orthographic camera looking along
// the light that sees every point of the scene the main view can see (its
// frustum, cut at a distance, inside the scene's box) and every object
// between those points and the light.
#pragma once

#include "render/camera.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace vedute::render {

struct LightView {
    Camera camera;     // orthographic, looking along -towardLight
    float aspect = 1.0f;
    glm::mat4 viewProj{1.0f};
    float depthRange = 1.0f;  // far - near (m): map depth units per metre are 1 / depthRange
};

// view/aspect: the main camera; towardLight: unit vector toward the light;
// boxMin/boxMax: the scene's bounds; maxDistance: cut the view frustum this
// far from its eye (0: at its far plane).
LightView fitLightView(const Camera& view, float aspect, glm::vec3 towardLight, glm::vec3 boxMin, glm::vec3 boxMax,
                       float maxDistance);

}  // namespace vedute::render
