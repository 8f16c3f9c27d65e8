// The exact point under the cursor for the camera's orbit, pan and zoom:
// the newest pick answer's point (the pick pass reads its pixel's depth
// back), used while the cursor is on its pixel and the shown camera's ray
// through the cursor still passes through it (a zoom toward it keeps it
// there; an orbit or pan moves it off). Until an answer arrives (frames in
// flight: two frames after the request) the viewer falls back to the ray
// cast against the objects' boxes (render/scene_ray.hpp).
#pragma once

#include "render/pick_pass.hpp"
#include "render/scene_ray.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace vedute::view {

class PickPivot {
public:
    // The ray may miss the point by this fraction of the distance along it
    // (3 pixels of a 720-pixel-high 30 degree view).
    static constexpr double kTolerance = 2e-3;

    // A pick answer; `origin`: the world position of the scene's local origin.
    void update(const render::PickHit& hit, glm::dvec3 origin);
    // The point (world) for the cursor at target pixel `pixel`, whose ray
    // (world) is `ray`; nullopt when there is none or it is stale.
    // `minScale`: metres the tolerance is at least relative to (the
    // orthographic view's height; 0 in perspective).
    std::optional<glm::dvec3> at(glm::uvec2 pixel, const render::Ray& ray, double minScale = 0.0) const;

private:
    struct Point {
        glm::uvec2 pixel;
        glm::dvec3 world;
    };
    std::optional<Point> last_;
};

}  // namespace vedute::view
