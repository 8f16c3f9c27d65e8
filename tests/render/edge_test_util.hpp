// Helpers for the edge-pass pixel tests: solid test stroke files, a style
// with exact (unjittered) strokes, projection to pixels, stroke detection.
#pragma once

#include "test_support.hpp"

#include "image/png_file.hpp"
#include "render/stroke_textures.hpp"

#include <glm/geometric.hpp>

#include <filesystem>
#include <string>

namespace vedute::test {

inline void writeStrokePng(const std::string& path, const render::StrokeImage& img) {
    // PNG alpha is straight, as our bytes are: stored as given.
    ASSERT_EQ(image::png::writePng8(path, img.width, img.height, 4, img.rgba.data()), "") << path;
}

// Writes start/middle/end PNGs into a temp folder and points the style at them.
inline void useStrokeFiles(render::EdgeStyle& e, const render::StrokeImage& start, const render::StrokeImage& middle,
                           const render::StrokeImage& end, const std::string& tag) {
    auto dir = std::filesystem::temp_directory_path() / ("vedute_strokes_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    e.startImage = (dir / "start.png").string();
    e.middleImage = (dir / "middle.png").string();
    e.endImage = (dir / "end.png").string();
    writeStrokePng(e.startImage, start);
    writeStrokePng(e.middleImage, middle);
    writeStrokePng(e.endImage, end);
}

// Faces as in testStyle(); edges on, solid white strokes tinted magenta,
// no jitter, no overshoot, no tilt.
inline render::Style exactEdgeStyle(float widthPx, const std::string& tag) {
    render::Style s = testStyle();
    render::EdgeStyle& e = s.edges;
    e.enabled = true;
    for (auto& k : e.classes) k = {true, widthPx, glm::vec3(1.0f, 0.0f, 1.0f), 1.0f, 1.0f};
    e.overshoot = {0.0f, 0.0f};
    e.tiltDeg = {0.0f, 0.0f};
    e.widthSpread = e.brightnessSpread = e.alphaSpread = 0.0f;
    auto white = render::solidStroke(255, 255, 255);
    useStrokeFiles(e, white, white, white, tag);
    return s;
}

inline glm::vec2 projectPx(const render::Camera& cam, glm::vec3 p, uint32_t w, uint32_t h) {
    glm::vec4 c = cam.viewProjection(float(w) / float(h)) * glm::vec4(p, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * float(w), (c.y / c.w * 0.5f + 0.5f) * float(h)};
}

inline bool isMagenta(const image::ImageRGBA& img, glm::vec2 p) {
    int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    if (x < 0 || y < 0 || x >= int(img.width) || y >= int(img.height)) return false;
    const float* px = img.at(uint32_t(x), uint32_t(y));
    return px[0] > 0.9f && px[1] < 0.1f && px[2] > 0.9f;
}

// Length (px) of the run of stroke pixels along a line through `centre` in
// direction `dir`, sampled every 1/8 px.
inline float runLength(const image::ImageRGBA& img, glm::vec2 centre, glm::vec2 dir, float maxHalf = 40.0f) {
    dir = glm::normalize(dir);
    float lo = 0.0f, hi = 0.0f;
    while (lo < maxHalf && isMagenta(img, centre - dir * (lo + 0.125f))) lo += 0.125f;
    while (hi < maxHalf && isMagenta(img, centre + dir * (hi + 0.125f))) hi += 0.125f;
    return lo + hi;
}

inline float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    glm::vec2 ab = b - a;
    float t = glm::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-9f), 0.0f, 1.0f);
    return glm::length(p - (a + ab * t));
}

}  // namespace vedute::test
