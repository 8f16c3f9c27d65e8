// Helpers of the ground-shadow tests (test_shadows.cpp, test_shadow_culling.cpp,
// test_shadow_shapes.cpp): boxes on a ground plane, a top-down camera,
// one-frame renders, the ground point under a pixel, and the CPU's shadow
// polygons (a box's, a convex solid's: hulls of points moved along the light).
#pragma once

#include "test_support.hpp"

#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/shadow_uniforms.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vedute::test {

// Boxes standing on a ground square (a street surface at z = 0, drawn directly).
inline city::CityMesh boxesOnGround(const std::vector<city::Building>& boxes, float groundHalf = 400.0f) {
    city::CityMesh m;
    const glm::vec3 up(0.0f, 0.0f, 1.0f);
    for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
        m.vertices.push_back({glm::vec3(c * groundHalf, 0.0f), up, city::SurfaceClass::Street, false, city::kNoBuilding});
    m.indices = {0, 1, 2, 0, 2, 3};
    m.groundFirstIndex = 0;
    m.groundIndexCount = 6;
    for (uint32_t i = 0; i < boxes.size(); ++i) city::meshBuilding(boxes[i], i, m);
    return m;
}

// Looking straight down, north up, `metresPerPixel` at the ground.
inline render::Camera topCamera(glm::vec2 centre, uint32_t height, float metresPerPixel) {
    render::Camera cam;
    cam.orthographic = true;
    cam.eye = glm::vec3(centre, 300.0f);
    cam.target = glm::vec3(centre, 0.0f);
    cam.up = {0.0f, 1.0f, 0.0f};
    cam.orthoHeight = float(height) * metresPerPixel;
    cam.nearPlane = 1.0f;
    cam.farPlane = 600.0f;
    return cam;
}

inline render::Style shadowStyle(render::ShadowType type, float azimuthDeg, float elevationDeg) {
    render::Style s = test::testStyle();
    s.light = {azimuthDeg, elevationDeg, render::LightSpace::World};
    s.shadows.type = type;
    s.shadows.color = glm::vec3(0.0f);
    s.shadows.opacity = 0.6f;
    return s;
}

using Frame = test::RenderedFrame;
inline Frame render1(const city::CityMesh& mesh, const render::Camera& cam, const render::Style& style, uint32_t w,
                     uint32_t h, bool culling = true, int frames = 1) {
    return test::renderFrame(mesh, cam, style, w, h, culling, frames);
}

inline glm::vec3 rgb(const image::ImageRGBA& img, int x, int y) {
    const float* p = img.at(uint32_t(x), uint32_t(y));
    return {p[0], p[1], p[2]};
}

// Where the view ray through pixel (x, y)'s centre meets the ground z = 0.
inline glm::vec2 groundAt(const render::Camera& cam, uint32_t w, uint32_t h, float x, float y) {
    const glm::mat4 inv = glm::inverse(cam.viewProjection(float(w) / float(h)));
    const glm::vec2 ndc((x + 0.5f) / float(w) * 2.0f - 1.0f, (y + 0.5f) / float(h) * 2.0f - 1.0f);
    glm::vec4 a = inv * glm::vec4(ndc, 0.2f, 1.0f), b = inv * glm::vec4(ndc, 0.8f, 1.0f);
    glm::vec3 p = glm::vec3(a) / a.w, q = glm::vec3(b) / b.w;
    const float t = p.z / (p.z - q.z);
    return glm::vec2(p + t * (q - p));
}

// The convex hull of points, counter-clockwise (Andrew's monotone chain).
inline std::vector<glm::vec2> convexHull(std::vector<glm::vec2> pts) {
    std::sort(pts.begin(), pts.end(), [](glm::vec2 a, glm::vec2 c) { return a.x < c.x || (a.x == c.x && a.y < c.y); });
    auto turn = [](glm::vec2 o, glm::vec2 a, glm::vec2 c) { return (a.x - o.x) * (c.y - o.y) - (a.y - o.y) * (c.x - o.x); };
    std::vector<glm::vec2> hull;
    for (int pass = 0; pass < 2; ++pass) {  // lower, then upper
        const size_t start = hull.size();
        for (glm::vec2 p : pts) {
            while (hull.size() >= start + 2 && turn(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();
        std::reverse(pts.begin(), pts.end());
    }
    return hull;
}

// The CPU shadow of a flat-roofed box: the convex hull of its footprint and
// the footprint moved by height x offset.
inline std::vector<glm::vec2> boxShadow(const city::Building& b, glm::vec2 offsetPerMetre) {
    std::vector<glm::vec2> pts;
    for (int i = 0; i < 4; ++i) {
        pts.push_back(b.footprint.pts[i]);
        pts.push_back(b.footprint.pts[i] + b.height * offsetPerMetre);
    }
    return convexHull(pts);
}

// The CPU shadow of a convex solid standing at z = 0: the hull of its
// vertices each moved along the light to the ground.
inline std::vector<glm::vec2> solidShadow(const std::vector<glm::vec3>& vertices, glm::vec2 offsetPerMetre) {
    std::vector<glm::vec2> pts;
    for (glm::vec3 v : vertices) pts.push_back(glm::vec2(v) + v.z * offsetPerMetre);
    return convexHull(pts);
}

// Signed distance to a convex counter-clockwise polygon (negative inside).
inline float polygonDistance(const std::vector<glm::vec2>& poly, glm::vec2 p) {
    float inside = -1e30f, outside = 1e30f;
    bool in = true;
    for (size_t i = 0; i < poly.size(); ++i) {
        glm::vec2 a = poly[i], b = poly[(i + 1) % poly.size()], e = b - a;
        float side = (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / glm::length(e);  // > 0: inner side
        if (side < 0.0f) in = false;
        inside = std::max(inside, -side);
        float t = std::clamp(glm::dot(p - a, e) / glm::dot(e, e), 0.0f, 1.0f);
        outside = std::min(outside, glm::length(p - (a + t * e)));
    }
    return in ? inside : outside;
}

inline bool inFootprint(const city::Building& b, glm::vec2 p) {
    const std::vector<glm::vec2> poly(b.footprint.pts.begin(), b.footprint.pts.begin() + 4);
    return polygonDistance(poly, p) < 0.0f;
}

inline float difference(glm::vec3 a, glm::vec3 b) {
    glm::vec3 d = glm::abs(a - b);
    return std::max(d.r, std::max(d.g, d.b));
}

}  // namespace vedute::test
