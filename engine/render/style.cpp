#include "render/style.hpp"

#include "render/camera.hpp"
#include "render/height_scale.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace vedute::render {

const std::array<const char*, kPaletteRows> kPaletteRowNames = {
    "wall", "roof", "ground", "street", "block", "park", "square", "window", "door", "tree", "landmark_wall", "landmark_roof"};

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

namespace {
void setWindowsAndHeightScale(gpu::FrameUniforms& u, const WindowStyle& w, const HeightScaleStyle& h) {
    u.windowsEnabled = w.enabled ? 1u : 0u;
    u.windowShape = glm::vec4(w.width, w.height, w.sill, w.bayWidth);
    u.windowFloorHeight = w.floorHeight;
    u.windowsPx = w.windowsPx;
    u.windowBandsPx = w.bandsPx;
    u.windowFadePx = w.fadePx;
    u.bodyScale = h.body;
    u.roofScale = h.roof;
    u.heightScaled = heightScaled(h) ? 1u : 0u;
}
}  // namespace

gpu::FrameUniforms frameUniforms(const Style& s, const Camera& cam, uint32_t width, uint32_t height) {
    const float aspect = float(width) / float(height);
    gpu::FrameUniforms u{};
    u.viewProj = cam.viewProjection(aspect);
    u.eye = cam.eye;
    u.lightDir = lightDirection(s.light, cam);
    u.darkBelow = s.tone.darkBelow;
    u.lightAbove = s.tone.lightAbove;
    u.toneLevels = uint32_t(s.tone.levels);
    u.hintStrength = s.modelColors.strength;
    u.sky = glm::vec4(s.sky, 1.0f);
    float d = glm::length(cam.target - cam.eye);
    u.fogColor = glm::vec4(s.fog.color, 1.0f);
    // Fog is aerial perspective: meaningless in a plan (orthographic) view.
    if (s.fog.enabled && !cam.orthographic) {
        u.fogStart = s.fog.start * d;
        u.fogEnd = s.fog.end * d;
        u.fogStrength = s.fog.strength;
    }
    for (int r = 0; r < kPaletteRows; ++r)
        for (int t = 0; t < 3; ++t) u.palette[r * 3 + t] = glm::vec4(s.palette[r][t], 1.0f);
    u.viewDir = cam.forward();
    u.orthographic = cam.orthographic ? 1u : 0u;
    u.unitPixelSize = cam.orthographic ? cam.orthoHeight / float(height)
                                       : 2.0f * std::tan(glm::radians(cam.fovYDeg) * 0.5f) / float(height);
    u.viewportSize = glm::vec2(float(width), float(height));
    u.imageSize = u.viewportSize;
    setWindowsAndHeightScale(u, s.windows, s.heightScale);
    u.selectedObject = SELECTED_NONE;  // the viewer's picker sets it (render/pick_pass.hpp)
    return u;
}

gpu::FrameUniforms frameUniforms(const Style& s, const Camera& cam, const ImageWindow& window) {
    gpu::FrameUniforms u = frameUniforms(s, cam, window.imageWidth, window.imageHeight);
    if (window.whole()) return u;
    // Pixel math on NDC (stroke widths, edge tiers) stays right in the
    // window's NDC with the window's size: both scale by the crop alike.
    u.viewProj = windowViewProjection(cam, window);
    u.viewportSize = glm::vec2(float(window.width), float(window.height));
    u.imageOffset = glm::vec2(float(window.x), float(window.y));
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
    u.overshootMean = e.overshoot.mean;
    u.overshootSpread = e.overshoot.spread;
    u.tiltMean = glm::radians(e.tiltDeg.mean);
    u.tiltSpread = glm::radians(e.tiltDeg.spread);
    u.widthSpread = e.widthSpread;
    u.brightnessSpread = e.brightnessSpread;
    u.alphaSpread = e.alphaSpread;
    u.seed = e.seed % 16777216u;  // 24 bits: the strokes of a seed are those of its low 24 bits
    u.capLengthPx = e.capLengthPx;
    u.periodPx = e.periodPx;
    u.firstLayer = 0.0f;
    u.depthBias = e.depthBias;
    u.slopeBias = e.slopeBias;
    u.maxSlope = 4.0f;
    u.cosCrease = std::cos(glm::radians(e.creaseAngleDeg));
    u.hiddenAlpha = e.hiddenAlpha;
    u.hiddenDashPx = e.hiddenDashPx;
    uint32_t flags = 0;
    if (e.worldUnits) flags |= EDGE_FLAG_WORLD_WIDTH;
    if (e.selectFeatures) flags |= EDGE_FLAG_FEATURES;
    if (e.relativeLength) flags |= EDGE_FLAG_RELATIVE_LENGTH;
    if (e.hiddenEnabled) flags |= EDGE_FLAG_KEEP_BACKFACING;
    if (e.lod.enabled && e.lod.tierByEdge) flags |= EDGE_FLAG_EDGE_TIERS;
    u.flags = flags;
    u.lod = glm::vec4(e.lod.fullPx, e.lod.middlePx, e.lod.fadePx, e.lod.maxDistance);
    return u;
}

}  // namespace vedute::render
