#include "render/camera.hpp"

#include "city/city.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vedute::render {

glm::vec3 Camera::forward() const {
    glm::vec3 d = target - eye;
    float l = glm::length(d);
    return l > 0.0f ? d / l : glm::vec3(0.0f, 1.0f, 0.0f);
}

glm::mat4 Camera::view() const {
    glm::vec3 f = forward();
    glm::vec3 u = up;
    if (std::abs(glm::dot(glm::normalize(u), f)) > 0.999f) u = glm::vec3(0.0f, 1.0f, 0.0f);  // looking straight down
    return glm::lookAtRH(eye, eye + f, u);
}

glm::mat4 Camera::projection(float aspect) const {
    glm::mat4 p;
    // Swapping near and far in the zero-to-one projections gives reversed Z.
    if (orthographic) {
        float h = orthoHeight * 0.5f, w = h * aspect;
        p = glm::orthoRH_ZO(-w, w, -h, h, farPlane, nearPlane);
    } else {
        p = glm::perspectiveRH_ZO(glm::radians(fovYDeg), aspect, farPlane, nearPlane);
    }
    p[1][1] = -p[1][1];  // Vulkan clip space: y points down
    return p;
}

namespace {

// Pixel px of the image is at ndc (px / W) 2 - 1, and of the window at
// ((px - x0) / w) 2 - 1 = ndc W / w + (W - 2 x0 - w) / w; in clip space the
// offset is scaled by clip w (x' = sx x + tx w). In double: a poster's
// offsets reach a million pixels.
glm::dmat4 cropOf(const ImageWindow& w) {
    glm::dmat4 c(1.0);  // column-major: c[column][row]
    c[0][0] = double(w.imageWidth) / double(w.width);
    c[1][1] = double(w.imageHeight) / double(w.height);
    c[3][0] = (double(w.imageWidth) - 2.0 * double(w.x) - double(w.width)) / double(w.width);
    c[3][1] = (double(w.imageHeight) - 2.0 * double(w.y) - double(w.height)) / double(w.height);
    return c;
}

}  // namespace

glm::mat4 windowCrop(const ImageWindow& w) { return glm::mat4(cropOf(w)); }

glm::mat4 windowViewProjection(const Camera& cam, const ImageWindow& w) {
    const glm::mat4 vp = cam.viewProjection(w.aspect());
    if (w.whole()) return vp;
    return glm::mat4(cropOf(w) * glm::dmat4(vp));
}

std::optional<CameraPreset> parseCameraPreset(const std::string& s) {
    if (s == "birdseye") return CameraPreset::Birdseye;
    if (s == "oblique") return CameraPreset::Oblique;
    if (s == "street") return CameraPreset::Street;
    if (s == "top") return CameraPreset::Top;
    return std::nullopt;
}

const char* cameraPresetName(CameraPreset p) {
    switch (p) {
        case CameraPreset::Birdseye: return "birdseye";
        case CameraPreset::Oblique: return "oblique";
        case CameraPreset::Street: return "street";
        case CameraPreset::Top: return "top";
    }
    return "?";
}

Framing framingOfBox(glm::vec3 min, glm::vec3 max) {
    Framing f;
    f.min = min;
    f.max = max;
    glm::vec3 c = (min + max) * 0.5f;
    f.streetEye = glm::vec3(c.x, min.y, 1.7f);
    f.streetDir = glm::vec3(0.0f, 1.0f, 0.0f);
    return f;
}

Framing framingOf(const city::City& c) {
    Framing f = framingOfBox(glm::vec3(c.bounds.min, 0.0f), glm::vec3(c.bounds.max, std::max(c.maxHeight, 1.0f)));
    // Street level: the street node nearest the centre, looking along its
    // longest street (a view down a street, not into a wall).
    if (!c.nodes.empty() && !c.streets.empty()) {
        uint32_t best = 0;
        double bestD = std::numeric_limits<double>::max();
        for (uint32_t i = 0; i < c.nodes.size(); ++i) {
            glm::dvec2 d = c.nodes[i].pos - glm::dvec2(c.centre);
            double dd = glm::dot(d, d);
            if (dd < bestD) { bestD = dd; best = i; }
        }
        glm::dvec2 dir(0.0, 1.0);
        double bestLen = -1.0;
        for (const auto& e : c.streets) {
            if (e.a != best && e.b != best) continue;
            uint32_t other = e.a == best ? e.b : e.a;
            glm::dvec2 d = c.nodes[other].pos - c.nodes[best].pos;
            double l = glm::length(d);
            if (l > bestLen) { bestLen = l; dir = d / l; }
        }
        glm::dvec2 p = c.nodes[best].pos;
        f.streetEye = glm::vec3(float(p.x), float(p.y), 1.7f);
        f.streetDir = glm::vec3(float(dir.x), float(dir.y), 0.0f);
    }
    // Keep in view: the ring through the farthest patch corner from the box
    // centre, on the ground, and the tallest height above the centre.
    glm::vec2 mid = (c.bounds.min + c.bounds.max) * 0.5f;
    float radius = 0.0f;
    for (const auto& p : c.patches)
        for (glm::vec2 v : p.outline) radius = std::max(radius, glm::length(v - mid));
    if (radius > 0.0f) {
        for (int i = 0; i < 48; ++i) {
            float a = float(i) * 6.2831853f / 48.0f;
            f.keepInView.emplace_back(mid.x + radius * std::cos(a), mid.y + radius * std::sin(a), 0.0f);
        }
        f.keepInView.emplace_back(mid.x, mid.y, f.max.z);
    }
    return f;
}

void fitClipPlanes(Camera& cam, const Framing& f) {
    glm::vec3 fw = cam.forward();
    float nearest = std::numeric_limits<float>::max(), farthest = 0.0f;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 p((i & 1) ? f.max.x : f.min.x, (i & 2) ? f.max.y : f.min.y, (i & 4) ? f.max.z : f.min.z);
        float d = glm::dot(p - cam.eye, fw);
        nearest = std::min(nearest, d);
        farthest = std::max(farthest, d);
    }
    float extent = glm::length(f.max - f.min) + 1.0f;
    cam.farPlane = std::max(farthest, 1.0f) * 1.05f + 50.0f;
    // Reversed-Z float depth keeps precision even with a small near plane.
    cam.nearPlane = cam.orthographic ? -extent : std::clamp(nearest * 0.5f, 0.1f, std::max(cam.farPlane * 1e-3f, 0.1f));
    if (cam.orthographic) cam.farPlane = std::max(farthest, 0.0f) + extent;
}

namespace {

// Distance along -dir from the target at which every point to keep in view
// projects inside [-margin, margin] of the image (bisection; monotonic).
float fitDistance(const Camera& base, glm::vec3 dir, const Framing& f, float aspect, float margin) {
    std::vector<glm::vec3> points = f.keepInView;
    if (points.empty())
        for (int i = 0; i < 8; ++i)
            points.emplace_back((i & 1) ? f.max.x : f.min.x, (i & 2) ? f.max.y : f.min.y, (i & 4) ? f.max.z : f.min.z);
    auto fits = [&](float dist) {
        Camera c = base;
        c.eye = base.target - dir * dist;
        c.nearPlane = 0.01f;
        c.farPlane = dist * 10.0f + 1000.0f;
        glm::mat4 vp = c.viewProjection(aspect);
        for (const auto& p : points) {
            glm::vec4 q = vp * glm::vec4(p, 1.0f);
            if (q.w <= 0.0f) return false;
            if (std::abs(q.x / q.w) > margin || std::abs(q.y / q.w) > margin) return false;
        }
        return true;
    };
    float lo = 1.0f, hi = 1.0f;
    while (!fits(hi) && hi < 1e8f) hi *= 2.0f;
    for (int i = 0; i < 40; ++i) {
        float mid = 0.5f * (lo + hi);
        (fits(mid) ? hi : lo) = mid;
    }
    return hi;
}

glm::vec3 directionFrom(float azimuthDeg, float elevationDeg) {
    // Direction from the eye to the target, for an eye at azimuth (clockwise
    // from north) and elevation above the target.
    float az = glm::radians(azimuthDeg), el = glm::radians(elevationDeg);
    glm::vec3 toEye(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
    return -toEye;
}

}  // namespace

Camera presetCamera(CameraPreset p, const Framing& f, float aspect) {
    Camera cam;
    glm::vec3 centre = (f.min + f.max) * 0.5f;
    glm::vec3 groundCentre(centre.x, centre.y, f.min.z);
    switch (p) {
        case CameraPreset::Birdseye: {
            cam.fovYDeg = 30.0f;
            cam.target = groundCentre + glm::vec3(0.0f, 0.0f, (f.max.z - f.min.z) * 0.15f);
            glm::vec3 dir = directionFrom(135.0f, 35.0f);  // eye to the south-east
            cam.eye = cam.target - dir * fitDistance(cam, dir, f, aspect, 0.96f);
            break;
        }
        case CameraPreset::Oblique: {
            cam.fovYDeg = 35.0f;
            cam.target = groundCentre;
            glm::vec3 dir = directionFrom(225.0f, 20.0f);  // eye to the south-west
            // A city is framed by its outline: come closer, into it. A lone model stays whole.
            const float closer = f.keepInView.empty() ? 0.9f : 0.45f;
            cam.eye = cam.target - dir * closer * fitDistance(cam, dir, f, aspect, 0.96f);
            break;
        }
        case CameraPreset::Street: {
            cam.fovYDeg = 60.0f;
            cam.eye = f.streetEye;
            glm::vec3 d = f.streetDir;
            cam.target = cam.eye + glm::vec3(d.x, d.y, 0.0f) * 100.0f + glm::vec3(0.0f, 0.0f, 8.0f);
            break;
        }
        case CameraPreset::Top: {
            cam.orthographic = true;
            cam.up = glm::vec3(0.0f, 1.0f, 0.0f);  // north up
            cam.target = groundCentre;
            cam.eye = groundCentre + glm::vec3(0.0f, 0.0f, (f.max.z - f.min.z) + 100.0f);
            glm::vec2 size(f.max.x - f.min.x, f.max.y - f.min.y);
            cam.orthoHeight = std::max(size.y, size.x / std::max(aspect, 1e-3f)) * 1.04f;
            break;
        }
    }
    fitClipPlanes(cam, f);
    return cam;
}

}  // namespace vedute::render
