// Camera paths: keyframes (time, eye position, target, field of view or
// orthographic height) and the camera between them. The file format
// (render/camera_path_file.hpp, README "Camera path files") is what the viewer
// will record and vedute-bench --workload path plays back.
#pragma once

#include "render/camera.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace vedute::render {

struct CameraKeyframe {
    double time = 0.0;  // seconds; strictly increasing along a path
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f};
    float fovYDeg = 30.0f;              // perspective vertical field of view
    std::optional<float> orthoHeight;   // set: orthographic, metres visible vertically
};

enum class PathInterpolation {
    Linear,      // position, target and fov (or ortho height) each linear in time
    CatmullRom,  // position and target on a cubic through every keyframe, fov linear
};

struct CameraPath {
    std::vector<CameraKeyframe> keyframes;  // at least one; all perspective or all orthographic
    PathInterpolation interpolation = PathInterpolation::Linear;
    double start() const { return keyframes.empty() ? 0.0 : keyframes.front().time; }
    double end() const { return keyframes.empty() ? 0.0 : keyframes.back().time; }
};

// The camera at time t, clamped to [start, end]: exactly the keyframe's at
// a keyframe time. Catmull-Rom: cubic Hermite segments whose tangent at a
// keyframe is (p[i+1] - p[i-1]) / (t[i+1] - t[i-1]) (one-sided at the ends),
// so evenly timed collinear keyframes give the linear path. Up is +Z; near
// and far planes are the Camera defaults: fit them to the scene
// (fitClipPlanes) before drawing.
Camera cameraAt(const CameraPath& path, double t);

// The time of frame k of n when n frames sample the path evenly, first and
// last keyframe included (n == 1: the start).
double pathSampleTime(const CameraPath& path, int k, int n);

}  // namespace vedute::render
