#include "path_recorder.hpp"

namespace vedute::view {

bool PathRecorder::add(const render::Camera& cam, double now, std::string* why) {
    if (path_.keyframes.empty()) startS_ = now;
    render::CameraKeyframe k;
    k.time = now - startS_;
    k.position = cam.eye;
    k.target = cam.target;
    k.fovYDeg = cam.fovYDeg;
    if (cam.orthographic) k.orthoHeight = cam.orthoHeight;
    if (!path_.keyframes.empty()) {
        const render::CameraKeyframe& last = path_.keyframes.back();
        if (last.orthoHeight.has_value() != k.orthoHeight.has_value()) {
            if (why) *why = "a path is all perspective or all orthographic: keyframe not added";
            return false;
        }
        if (k.time < last.time + 1e-3) {
            if (why) *why = "a keyframe needs a later time than the last: keyframe not added";
            return false;
        }
    }
    path_.keyframes.push_back(k);
    return true;
}

bool PathRecorder::tick(const render::Camera& cam, double now) {
    if (!continuous_) return false;
    if (!path_.keyframes.empty() && now - startS_ < path_.keyframes.back().time + kContinuousStepS - 1e-9) return false;
    return add(cam, now, nullptr);
}

render::Camera PathPlayer::step(double dt) {
    render::Camera cam = render::cameraAt(*path_, t_);
    if (t_ >= path_->end()) stop();
    else t_ += dt;
    return cam;
}

}  // namespace vedute::view
