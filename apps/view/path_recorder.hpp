// Recording a camera path while flying (K: one keyframe; L: a keyframe
// every 0.1 s until L again), in the camera-path JSON that vedute-bench
// --workload path replays; and playing a path back.
#pragma once

#include "render/camera.hpp"
#include "render/camera_path.hpp"

#include <optional>
#include <string>

namespace vedute::view {

class PathRecorder {
public:
    static constexpr double kContinuousStepS = 0.1;

    // A keyframe of `cam` (local coordinates) at `now` (seconds, any clock):
    // the first is at time 0. False (and `why`) when the projection differs
    // from the path's (a path is all perspective or all orthographic) or
    // `now` is not later than the last keyframe.
    bool add(const render::Camera& cam, double now, std::string* why);
    // Continuous recording: a keyframe when kContinuousStepS has passed.
    void toggleContinuous() { continuous_ = !continuous_; }
    bool continuous() const { return continuous_; }
    bool tick(const render::Camera& cam, double now);  // true when it added one

    const render::CameraPath& path() const { return path_; }
    bool empty() const { return path_.keyframes.empty(); }

private:
    render::CameraPath path_{{}, render::PathInterpolation::CatmullRom};
    double startS_ = 0.0;
    bool continuous_ = false;
};

// Plays a path in real time from its start; done() after its end.
class PathPlayer {
public:
    void start(render::CameraPath path) { path_ = std::move(path); t_ = path_->start(); }
    void stop() { path_.reset(); }
    bool playing() const { return path_.has_value(); }
    // The camera at the current time, then advances by dt (stops after the end).
    render::Camera step(double dt);

private:
    std::optional<render::CameraPath> path_;
    double t_ = 0.0;
};

}  // namespace vedute::view
