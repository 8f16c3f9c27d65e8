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

gpu::FrameUniforms frameUniforms(const Style& s, const Camera& cam, uint32_t width, uint32_t height) {
    const float aspect = float(width) / float(height);
    gpu::FrameUniforms u{};
    u.viewProj = cam.viewProjection(aspect);
    u.eye = glm::vec4(cam.eye, 1.0f);
    u.lightDir = glm::vec4(lightDirection(s.light, cam), 0.0f);
    u.toneThresholds = glm::vec4(s.tone.darkBelow, s.tone.lightAbove, float(s.tone.levels), s.modelColors.strength);
    u.sky = glm::vec4(s.sky, 1.0f);
    float d = glm::length(cam.target - cam.eye);
    u.fogColor = glm::vec4(s.fog.color, 1.0f);
    // Fog is aerial perspective: meaningless in a plan (orthographic) view.
    u.fogRange = s.fog.enabled && !cam.orthographic ? glm::vec4(s.fog.start * d, s.fog.end * d, s.fog.strength, 0.0f) : glm::vec4(0.0f);
    for (int r = 0; r < kPaletteRows; ++r)
        for (int t = 0; t < 3; ++t) u.palette[r * 3 + t] = glm::vec4(s.palette[r][t], 1.0f);
    u.viewDir = glm::vec4(cam.forward(), cam.orthographic ? 1.0f : 0.0f);
    float pixel = cam.orthographic ? cam.orthoHeight / float(height)
                                   : 2.0f * std::tan(glm::radians(cam.fovYDeg) * 0.5f) / float(height);
    u.viewport = glm::vec4(float(width), float(height), pixel, 0.0f);
    return u;
}

gpu::EdgeUniforms edgeUniforms(const EdgeStyle& e) {
    gpu::EdgeUniforms u{};
    for (size_t c = 0; c < e.classes.size(); ++c) {
        const EdgeClassStyle& k = e.classes[c];
        bool on = e.enabled && k.enabled && k.alpha > 0.0f && k.width > 0.0f;
        u.classColor[c] = glm::vec4(k.color * k.brightness, on ? k.alpha : 0.0f);
        u.classWidth[c] = glm::vec4(k.width, 0.0f, 0.0f, 0.0f);
    }
    u.overshoot = glm::vec4(e.overshoot.mean, e.overshoot.spread, glm::radians(e.tiltDeg.mean),
                            glm::radians(e.tiltDeg.spread));
    u.jitter = glm::vec4(e.widthSpread, e.brightnessSpread, e.alphaSpread, float(e.seed % 16777216u));
    u.stroke = glm::vec4(e.capLengthPx, e.periodPx, 0.0f, 0.0f);
    u.depth = glm::vec4(e.depthBias, e.slopeBias, 4.0f, std::cos(glm::radians(e.creaseAngleDeg)));
    u.hidden = glm::vec4(e.hiddenAlpha, e.hiddenDashPx, 0.0f, 0.0f);
    uint32_t flags = 0;
    if (e.worldUnits) flags |= EDGE_FLAG_WORLD_WIDTH;
    if (e.selectFeatures) flags |= EDGE_FLAG_FEATURES;
    if (e.relativeLength) flags |= EDGE_FLAG_RELATIVE_LENGTH;
    if (e.hiddenEnabled) flags |= EDGE_FLAG_KEEP_BACKFACING;
    u.flags = glm::uvec4(flags, 0u, 0u, 0u);
    return u;
}

}  // namespace vedute::render
