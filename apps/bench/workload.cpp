#include "workload.hpp"

#include "core/error.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace vedute::bench {

Workload parseWorkload(const std::string& s) {
    if (s == "orbit") return Workload::Orbit;
    if (s == "street") return Workload::Street;
    if (s == "path") return Workload::Path;
    throw Error("--workload: must be orbit, street or path (got " + s + ")");
}

const char* workloadName(Workload w) {
    switch (w) {
        case Workload::Orbit: return "orbit";
        case Workload::Street: return "street";
        case Workload::Path: return "path";
    }
    return "?";
}

render::Camera workloadCamera(Workload w, const render::Framing& f, float aspect, int k, int n,
                              const render::CameraPath* path) {
    if (w == Workload::Path) {
        if (!path) throw Error("--workload path: needs --camera-path FILE");
        render::Camera cam = render::cameraAt(*path, render::pathSampleTime(*path, k, n));
        render::fitClipPlanes(cam, f);
        return cam;
    }
    render::Camera base = render::presetCamera(w == Workload::Street ? render::CameraPreset::Street
                                                                     : render::CameraPreset::Birdseye,
                                               f, aspect);
    const float t = n > 1 ? float(k) / float(n) : 0.0f;
    if (w == Workload::Orbit) {
        glm::vec3 d = base.eye - base.target;
        float a = glm::radians(360.0f * t);
        base.eye = base.target + glm::vec3(d.x * std::cos(a) - d.y * std::sin(a), d.x * std::sin(a) + d.y * std::cos(a), d.z);
    } else {
        glm::vec3 dir = glm::normalize((base.target - base.eye) * glm::vec3(1, 1, 0));
        base.eye += dir * (150.0f * t);
        base.target += dir * (150.0f * t);
    }
    render::fitClipPlanes(base, f);
    return base;
}

render::Camera soakCamera(const render::Framing& f, float aspect, uint64_t k) {
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, f, aspect);
    const float turn = glm::radians(360.0f * float(k % 360) / 360.0f);
    const float swing = glm::radians(360.0f * float(k % 250) / 250.0f);
    glm::vec3 d = cam.eye - cam.target;
    d.z *= 1.0f + 0.5f * std::sin(swing);
    cam.eye = cam.target + glm::vec3(d.x * std::cos(turn) - d.y * std::sin(turn),
                                     d.x * std::sin(turn) + d.y * std::cos(turn), d.z);
    render::fitClipPlanes(cam, f);
    return cam;
}

}  // namespace vedute::bench
