#include "render/style.hpp"

#include "render/camera.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace vedute::render {

const std::array<const char*, kPaletteRows> kPaletteRowNames = {
    "wall", "roof", "ground", "street", "block", "park", "square", "landmark_wall", "landmark_roof"};

glm::vec3 lightDirection(const LightStyle& l, const Camera& cam) {
    float az = glm::radians(l.azimuthDeg);
    if (l.space == LightSpace::Camera) {
        glm::vec3 f = cam.forward();
        if (std::abs(f.x) + std::abs(f.y) < 1e-4f) f = cam.up;  // looking straight down: screen up
        az += std::atan2(f.x, f.y);  // the view's own azimuth, clockwise from north
    }
    float el = glm::radians(l.elevationDeg);
    return glm::normalize(glm::vec3(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)));
}

gpu::FrameUniforms frameUniforms(const Style& s, const Camera& cam, float aspect) {
    gpu::FrameUniforms u{};
    u.viewProj = cam.viewProjection(aspect);
    u.eye = glm::vec4(cam.eye, 1.0f);
    u.lightDir = glm::vec4(lightDirection(s.light, cam), 0.0f);
    u.toneThresholds = glm::vec4(s.tone.darkBelow, s.tone.lightAbove, float(s.tone.levels), 0.0f);
    u.sky = glm::vec4(s.sky, 1.0f);
    float d = glm::length(cam.target - cam.eye);
    u.fogColor = glm::vec4(s.fog.color, 1.0f);
    // Fog is aerial perspective: meaningless in a plan (orthographic) view.
    u.fogRange = s.fog.enabled && !cam.orthographic ? glm::vec4(s.fog.start * d, s.fog.end * d, s.fog.strength, 0.0f) : glm::vec4(0.0f);
    for (int r = 0; r < kPaletteRows; ++r)
        for (int t = 0; t < 3; ++t) u.palette[r * 3 + t] = glm::vec4(s.palette[r][t], 1.0f);
    return u;
}

}  // namespace vedute::render
