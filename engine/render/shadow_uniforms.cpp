#include "render/shadow_uniforms.hpp"

#include "render/camera.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace vedute::render {

namespace {
// The light's elevation (radians), clamped to kMinShadowElevationDeg.
float shadowElevation(glm::vec3 l) {
    const float el = std::asin(std::clamp(l.z / std::max(glm::length(l), 1e-12f), -1.0f, 1.0f));
    return std::max(el, glm::radians(kMinShadowElevationDeg));
}
}  // namespace

glm::vec2 shadowOffsetPerMetre(glm::vec3 towardLight) {
    const glm::vec2 flat(towardLight.x, towardLight.y);
    const float len = glm::length(flat);
    if (len < 1e-6f) return glm::vec2(0.0f);  // light overhead: no offset
    // Away from the light, 1 / tan(elevation) metres per metre of height.
    return -flat / len / std::tan(shadowElevation(towardLight));
}

float shadowPenumbraPerMetre(const ShadowStyle& s, glm::vec3 towardLight) {
    if (s.type != ShadowType::Soft) return 0.0f;
    // A point h above the ground is h / sin(elevation) from its shadow along the ray.
    return glm::radians(s.softnessDeg) / std::sin(shadowElevation(towardLight));
}

gpu::ShadowUniforms shadowUniforms(const ShadowStyle& s, glm::vec3 towardLight, const Camera& cam, uint32_t source) {
    gpu::ShadowUniforms u{};
    u.color = glm::vec4(s.color, s.opacity);
    u.offsetPerMetre = shadowOffsetPerMetre(towardLight);
    u.penumbraPerMetre = shadowPenumbraPerMetre(s, towardLight);
    switch (s.type) {
        case ShadowType::None: u.type = SHADOW_TYPE_NONE; break;
        case ShadowType::Hard: u.type = SHADOW_TYPE_HARD; break;
        case ShadowType::Soft: u.type = SHADOW_TYPE_SOFT; break;
        case ShadowType::Hatched: u.type = SHADOW_TYPE_HATCHED; break;
    }
    const float a = glm::radians(s.hatch.angleDeg);
    u.hatchNormal = glm::vec2(-std::sin(a), std::cos(a));  // across lines running at angleDeg
    u.hatchSpacing = s.hatch.spacing;
    u.hatchHalfWidth = 0.5f * s.hatch.width;
    u.hatchCross = s.hatch.cross ? 1u : 0u;
    u.source = source;
    // The quads lie on the ground faces: pulled toward the eye just enough to
    // win the depth test against them (D32F, reversed Z: ~2^-24 relative),
    // far too little to show in front of a wall.
    u.depthPull = 2e-5f;
    u.depthPullM = 4e-6f * std::max(cam.farPlane - cam.nearPlane, 1.0f);
    return u;
}

void setShadowReach(gpu::CullUniforms& u, const ShadowStyle& s, glm::vec3 towardLight) {
    if (s.type == ShadowType::None) return;
    u.shadowOffsetPerMetre = shadowOffsetPerMetre(towardLight);
    u.shadowPenumbraPerMetre = shadowPenumbraPerMetre(s, towardLight);
    u.shadows = CULL_SHADOWS_ON;
}

}  // namespace vedute::render
