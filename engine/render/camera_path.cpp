#include "render/camera_path.hpp"

#include "core/error.hpp"

#include <algorithm>

namespace vedute::render {

namespace {

glm::vec3 hermite(glm::vec3 p0, glm::vec3 m0, glm::vec3 p1, glm::vec3 m1, float h, float s) {
    float s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * m1;
}

// Tangent (per second) of a keyframe member at keyframe i.
template <class Get>
glm::vec3 tangent(const std::vector<CameraKeyframe>& k, size_t i, Get get) {
    size_t a = i > 0 ? i - 1 : i, b = i + 1 < k.size() ? i + 1 : i;
    double dt = k[b].time - k[a].time;
    return dt > 0.0 ? (get(k[b]) - get(k[a])) / float(dt) : glm::vec3(0.0f);
}

}  // namespace

Camera cameraAt(const CameraPath& path, double t) {
    const auto& k = path.keyframes;
    if (k.empty()) throw Error("camera path: no keyframes");
    Camera cam;
    auto apply = [&](glm::vec3 eye, glm::vec3 target, float fov, std::optional<float> ortho) {
        cam.eye = eye;
        cam.target = target;
        cam.fovYDeg = fov;
        cam.orthographic = ortho.has_value();
        if (ortho) cam.orthoHeight = *ortho;
        return cam;
    };
    if (t <= k.front().time || k.size() == 1)
        return apply(k.front().position, k.front().target, k.front().fovYDeg, k.front().orthoHeight);
    if (t >= k.back().time) return apply(k.back().position, k.back().target, k.back().fovYDeg, k.back().orthoHeight);
    // The segment [i, i + 1] holding t.
    size_t i = size_t(std::upper_bound(k.begin(), k.end(), t, [](double v, const CameraKeyframe& f) { return v < f.time; }) -
                      k.begin()) - 1;
    const CameraKeyframe &a = k[i], &b = k[i + 1];
    if (t == a.time) return apply(a.position, a.target, a.fovYDeg, a.orthoHeight);
    const double h = b.time - a.time;
    const float s = float((t - a.time) / h);
    auto lerp = [s](auto x, auto y) { return x + (y - x) * s; };
    std::optional<float> ortho;
    if (a.orthoHeight && b.orthoHeight) ortho = lerp(*a.orthoHeight, *b.orthoHeight);
    const float fov = lerp(a.fovYDeg, b.fovYDeg);
    if (path.interpolation == PathInterpolation::Linear)
        return apply(lerp(a.position, b.position), lerp(a.target, b.target), fov, ortho);
    auto pos = [](const CameraKeyframe& f) { return f.position; };
    auto tgt = [](const CameraKeyframe& f) { return f.target; };
    return apply(hermite(a.position, tangent(k, i, pos), b.position, tangent(k, i + 1, pos), float(h), s),
                 hermite(a.target, tangent(k, i, tgt), b.target, tangent(k, i + 1, tgt), float(h), s), fov, ortho);
}

double pathSampleTime(const CameraPath& path, int k, int n) {
    if (n <= 1) return path.start();
    return path.start() + (path.end() - path.start()) * double(k) / double(n - 1);
}

}  // namespace vedute::render
