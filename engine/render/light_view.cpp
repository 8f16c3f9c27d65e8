#include "render/light_view.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vedute::render {

namespace {

using Corners = std::array<glm::vec3, 8>;

Corners boxCorners(glm::vec3 lo, glm::vec3 hi) {
    Corners c;
    for (int k = 0; k < 8; ++k) c[k] = {(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
    return c;
}

// The corners of the view's frustum between two view depths (reversed Z:
// NDC depth 1 is the near plane, 0 the far one).
Corners frustumCorners(Camera view, float aspect, float sliceNear, float sliceFar) {
    if (sliceFar > view.nearPlane) view.farPlane = std::min(view.farPlane, sliceFar);
    if (sliceNear > view.nearPlane && sliceNear < view.farPlane) view.nearPlane = sliceNear;
    const glm::mat4 inv = glm::inverse(view.viewProjection(aspect));
    Corners c;
    for (int k = 0; k < 8; ++k) {
        glm::vec4 p = inv * glm::vec4((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : 0.0f, 1.0f);
        c[k] = glm::vec3(p) / p.w;
    }
    return c;
}

// What the shadow map must cover: the box of the frustum's corners inside
// the scene's box (the whole scene box when they do not meet).
void receiverBox(const Corners& frustum, glm::vec3 boxMin, glm::vec3 boxMax, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(std::numeric_limits<float>::max());
    hi = -lo;
    for (const glm::vec3& p : frustum) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    lo = glm::max(lo, boxMin);
    hi = glm::min(hi, boxMax);
    if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) {
        lo = boxMin;
        hi = boxMax;
    }
}

struct Extent {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    void add(glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

Extent inView(const glm::mat4& v, const Corners& pts) {
    Extent e;
    for (const glm::vec3& p : pts) e.add(glm::vec3(v * glm::vec4(p, 1.0f)));
    return e;
}

}  // namespace

LightView fitLightView(const Camera& view, float aspect, glm::vec3 towardLight, glm::vec3 boxMin, glm::vec3 boxMax,
                       float sliceNear, float sliceFar) {
    glm::vec3 lo, hi;
    receiverBox(frustumCorners(view, aspect, sliceNear, sliceFar), boxMin, boxMax, lo, hi);
    const glm::vec3 centre = (lo + hi) * 0.5f;
    // Far enough up the light that the whole scene box lies in front.
    const float back = glm::length(boxMax - boxMin) + glm::length(centre - (boxMin + boxMax) * 0.5f) + 10.0f;
    LightView lv;
    Camera& cam = lv.camera;
    cam.orthographic = true;
    cam.up = {0.0f, 0.0f, 1.0f};
    cam.eye = centre + towardLight * back;
    cam.target = centre;
    // Centre the receivers' extent across the light's view.
    const glm::mat4 v0 = cam.view();
    const Extent receivers = inView(v0, boxCorners(lo, hi));
    const glm::vec3 mid = (receivers.lo + receivers.hi) * 0.5f;
    const glm::mat4 toWorld = glm::inverse(v0);
    const glm::vec3 shift = glm::vec3(toWorld * glm::vec4(mid.x, mid.y, 0.0f, 0.0f));
    cam.eye += shift;
    cam.target += shift;
    const float w = std::max(receivers.hi.x - receivers.lo.x, 1.0f);
    const float h = std::max(receivers.hi.y - receivers.lo.y, 1.0f);
    cam.orthoHeight = h;
    lv.aspect = w / h;
    // Depth: every caster of the scene box, toward the light or behind.
    const Extent casters = inView(cam.view(), boxCorners(boxMin, boxMax));
    cam.nearPlane = std::max(-casters.hi.z - 1.0f, 0.01f);
    cam.farPlane = -casters.lo.z + 1.0f;
    lv.depthRange = cam.farPlane - cam.nearPlane;
    lv.viewProj = cam.viewProjection(lv.aspect);
    return lv;
}

// The split's logarithmic share: street views need fine texels in the first
// hundred metres and have kilometres beyond.
constexpr float kLogShare = 0.9f;

// How wide a map texel may be, in screen pixels where its cascade begins,
// before the view takes another cascade: about a pixel keeps shadow edges
// as sharp as the strokes beside them.
constexpr float kTexelsPx = 1.0f;

// The nearest view depth a point of the scene box can have: its nearest
// corner's (a box's depth is least at a corner), at least the near plane.
float nearestDepth(const Camera& view, glm::vec3 boxMin, glm::vec3 boxMax) {
    float nearest = std::numeric_limits<float>::max();
    const glm::vec3 f = view.forward();
    for (const glm::vec3& c : boxCorners(boxMin, boxMax)) nearest = std::min(nearest, glm::dot(c - view.eye, f));
    return std::max(nearest, std::max(view.nearPlane, 0.1f));
}

std::vector<float> cascadeEnds(const Camera& view, glm::vec3 boxMin, glm::vec3 boxMax, float maxDistance, int count) {
    float farthest = 0.0f;
    const glm::vec3 f = view.forward();
    for (const glm::vec3& c : boxCorners(boxMin, boxMax)) farthest = std::max(farthest, glm::dot(c - view.eye, f));
    float end = std::min(view.farPlane, std::max(farthest, view.nearPlane * 2.0f));
    if (maxDistance > 0.0f) end = std::min(end, std::max(maxDistance, view.nearPlane * 2.0f));
    if (view.orthographic) count = 1;
    std::vector<float> ends(size_t(std::max(count, 1)));
    // From the nearest point of the scene: a view from above wastes no
    // cascade on the empty air between the eye and the city.
    const float n = std::min(nearestDepth(view, boxMin, boxMax), end * 0.5f);
    for (size_t i = 0; i < ends.size(); ++i) {
        const float t = float(i + 1) / float(ends.size());
        ends[i] = kLogShare * (n * std::pow(end / n, t)) + (1.0f - kLogShare) * (n + (end - n) * t);
    }
    ends.back() = end;
    return ends;
}

int cascadesNeeded(const Camera& view, float aspect, uint32_t imageHeight, glm::vec3 towardLight, glm::vec3 boxMin,
                   glm::vec3 boxMax, float maxDistance, uint32_t resolution, int maxCount) {
    maxCount = std::max(maxCount, 1);
    if (view.orthographic) return 1;
    const float start = nearestDepth(view, boxMin, boxMax);
    // A pixel's width (m) per metre of view depth.
    const float pixelPerDepth = 2.0f * std::tan(glm::radians(view.fovYDeg) * 0.5f) / float(std::max(imageHeight, 1u));
    for (int count = 1; count < maxCount; ++count) {
        const std::vector<float> ends = cascadeEnds(view, boxMin, boxMax, maxDistance, count);
        bool fine = true;
        for (size_t k = 0; k < ends.size() && fine; ++k) {
            const float sliceNear = k == 0 ? 0.0f : ends[k - 1];
            const LightView lv = fitLightView(view, aspect, towardLight, boxMin, boxMax, sliceNear, ends[k]);
            const float texel = lv.camera.orthoHeight * std::max(lv.aspect, 1.0f) / float(resolution);
            fine = texel <= kTexelsPx * pixelPerDepth * std::max(sliceNear, start);
        }
        if (fine) return count;
    }
    return maxCount;
}

}  // namespace vedute::render
