#include "render/camera_controller.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace vedute::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLookDownLimit = -kPi / 2;
constexpr double kOrbitPitchMax = -0.02;  // orbiting stays above the horizon
constexpr double kFlyPitchLimit = 1.55;   // about 89 degrees

// v turned by angle a about the unit axis k (Rodrigues).
glm::dvec3 rotate(glm::dvec3 v, glm::dvec3 k, double a) {
    return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1.0 - std::cos(a));
}

struct Basis {
    glm::dvec3 forward, right, up;
};
Basis basisOf(const CameraPose& p) {
    const glm::dvec3 f = p.forward();
    const glm::dvec3 r = glm::normalize(glm::cross(f, p.up()));
    return {f, r, glm::cross(r, f)};
}

Ray rayOf(const CameraPose& p, glm::dvec2 ndc, float aspect) {
    const Basis b = basisOf(p);
    if (p.orthographic) {
        const double h = p.orthoHeight * 0.5;
        return {p.eye() + b.right * (ndc.x * h * aspect) - b.up * (ndc.y * h), b.forward};
    }
    const double t = std::tan(p.fovYDeg * kPi / 360.0);
    return {p.eye(), glm::normalize(b.forward + b.right * (ndc.x * t * aspect) - b.up * (ndc.y * t))};
}

// Exponential approach of the goal: `keep` of the difference is left.
double approach(double cur, double goal, double keep) { return goal + (cur - goal) * keep; }
glm::dvec3 approach(glm::dvec3 cur, glm::dvec3 goal, double keep) { return goal + (cur - goal) * keep; }
double approachLog(double cur, double goal, double keep) {
    return std::exp(approach(std::log(cur), std::log(goal), keep));
}

}  // namespace

double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

glm::dvec3 CameraPose::forward() const {
    // Straight down is exactly down (cos(pi/2) is 6e-17 in double): a plan
    // view's eye is then exactly above its pivot.
    const double c = std::abs(std::abs(pitch) - kPi / 2) < 1e-12 ? 0.0 : std::cos(pitch);
    return {std::cos(yaw) * c, std::sin(yaw) * c, std::sin(pitch)};
}

glm::dvec3 CameraPose::up() const {
    if (std::abs(std::sin(pitch)) > 0.999) return {std::cos(yaw), std::sin(yaw), 0.0};
    return {0.0, 0.0, 1.0};
}

CameraController::CameraController(const Framing& framing, glm::dvec3 origin, float aspect)
    : CameraController(framing, origin, aspect, Settings{}) {}

CameraController::CameraController(const Framing& framing, glm::dvec3 origin, float aspect, const Settings& s)
    : framing_(framing), origin_(origin), settings_(s) {
    setCamera(presetCamera(CameraPreset::Birdseye, framing_, aspect), true);
}

CameraPose CameraController::poseOf(const Camera& c) const {
    CameraPose p;
    const glm::dvec3 eye(c.eye), target(c.target);
    const glm::dvec3 d = target - eye;
    p.distance = std::max(glm::length(d), 1e-6);
    const double h = std::hypot(d.x, d.y);
    p.pitch = std::atan2(d.z, h);
    if (h > 1e-9 * p.distance)
        p.yaw = std::atan2(d.y, d.x);
    else  // straight down: the direction the image's up shows (Camera::view's rule)
        p.yaw = std::abs(c.up.z) < 0.999f ? std::atan2(double(c.up.y), double(c.up.x)) : kPi / 2;
    p.pivot = target + origin_;
    p.fovYDeg = c.fovYDeg;
    p.orthographic = c.orthographic;
    p.orthoHeight = c.orthoHeight;
    return p;
}

void CameraController::setCamera(const Camera& local, bool immediately) {
    CameraPose p = poseOf(local);
    if (!immediately) p.yaw = current_.yaw + wrapAngle(p.yaw - current_.yaw);  // the short way round
    goal_ = p;
    if (immediately || goal_.orthographic != current_.orthographic) current_ = goal_;
    flyVelocity_ = glm::dvec3(0.0);
}

void CameraController::preset(CameraPreset p, float aspect) {
    setCamera(presetCamera(p, framing_, aspect), false);
    mode_ = p == CameraPreset::Street ? CameraMode::Fly : CameraMode::Orbit;
}

void CameraController::setMode(CameraMode m) {
    mode_ = m;
    flyVelocity_ = glm::dvec3(0.0);
}

void CameraController::frameScene(float aspect) {
    const glm::dvec3 lo = glm::dvec3(framing_.min) + origin_, hi = glm::dvec3(framing_.max) + origin_;
    CameraPose p = goal_;
    if (p.pitch > -0.15) p.pitch = -35.0 * kPi / 180.0;  // from street level: look down at it
    p.pivot = glm::dvec3((lo.x + hi.x) * 0.5, (lo.y + hi.y) * 0.5, lo.z + (hi.z - lo.z) * 0.15);
    auto fits = [&](const CameraPose& c, double margin) {
        const Basis b = basisOf(c);
        const double t = std::tan(c.fovYDeg * kPi / 360.0);
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 q((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
            const glm::dvec3 v = q - c.eye();
            const double z = glm::dot(v, b.forward);
            if (c.orthographic) {
                if (std::abs(glm::dot(v, b.right)) > margin * c.orthoHeight * 0.5 * aspect ||
                    std::abs(glm::dot(v, b.up)) > margin * c.orthoHeight * 0.5)
                    return false;
                continue;
            }
            if (z <= 0.0 || std::abs(glm::dot(v, b.right)) > margin * z * t * aspect ||
                std::abs(glm::dot(v, b.up)) > margin * z * t)
                return false;
        }
        return true;
    };
    if (p.orthographic) {
        p.distance = std::max(p.distance, (hi.z - lo.z) + 100.0);
        for (p.orthoHeight = 1.0; !fits(p, 0.96) && p.orthoHeight < 1e9;) p.orthoHeight *= 1.02;
    } else {
        double a = settings_.minDistance, b = a;
        auto at = [&](double d) { CameraPose c = p; c.distance = d; return fits(c, 0.96); };
        while (!at(b) && b < 1e9) b *= 2.0;
        for (int i = 0; i < 50; ++i) (at(0.5 * (a + b)) ? b : a) = 0.5 * (a + b);
        p.distance = b;
    }
    p.yaw = current_.yaw + wrapAngle(p.yaw - current_.yaw);
    goal_ = p;
    mode_ = CameraMode::Orbit;
    flyVelocity_ = glm::dvec3(0.0);
}

Ray CameraController::ray(glm::dvec2 ndc, float aspect) const { return rayOf(current_, ndc, aspect); }

void CameraController::orbit(glm::dvec3 around, double dxPixels, double dyPixels) {
    const double dyaw = -dxPixels * settings_.radiansPerPixel;
    double pitch = goal_.pitch;
    if (!goal_.orthographic)
        pitch = std::clamp(goal_.pitch - dyPixels * settings_.radiansPerPixel, kLookDownLimit,
                           std::max(kOrbitPitchMax, goal_.pitch));
    const double dpitch = pitch - goal_.pitch;
    glm::dvec3 v = rotate(goal_.pivot - around, {0.0, 0.0, 1.0}, dyaw);
    goal_.yaw += dyaw;
    const glm::dvec3 right(std::sin(goal_.yaw), -std::cos(goal_.yaw), 0.0);
    v = rotate(v, right, dpitch);
    goal_.pitch = pitch;
    goal_.pivot = around + v;
}

void CameraController::pan(glm::dvec3 grabbed, glm::dvec2 ndc, float aspect) {
    const Ray r = rayOf(goal_, ndc, aspect);
    const auto t = hitPlane(r, grabbed.z);
    if (!t || *t > 1e8) return;  // the plane is behind the ray, or at the horizon
    goal_.pivot += grabbed - r.at(*t);
}

double CameraController::maxDistance() const {
    return 20.0 * double(glm::length(framing_.max - framing_.min)) + 1000.0;
}

void CameraController::zoom(glm::dvec3 toward, double steps) {
    const double want = std::pow(settings_.zoomPerStep, steps);
    const glm::dvec3 off = goal_.pivot - toward;
    if (goal_.orthographic) {
        const double h = std::clamp(goal_.orthoHeight * want, 1.0, maxDistance());
        const double s = h / goal_.orthoHeight;
        const glm::dvec3 f = goal_.forward(), along = f * glm::dot(f, off);
        goal_.pivot = toward + along + (off - along) * s;  // only across the view: depth does not zoom
        goal_.orthoHeight = h;
        return;
    }
    const double d = std::clamp(goal_.distance * want, settings_.minDistance, maxDistance());
    const double s = d / goal_.distance;
    goal_.pivot = toward + off * s;
    goal_.distance = d;
}

void CameraController::look(double dxPixels, double dyPixels) {
    const glm::dvec3 eye = goal_.eye();
    goal_.yaw -= dxPixels * settings_.radiansPerPixel;
    goal_.pitch = std::clamp(goal_.pitch - dyPixels * settings_.radiansPerPixel, -kFlyPitchLimit, kFlyPitchLimit);
    goal_.pivot = eye + goal_.forward() * goal_.distance;
}

double CameraController::flySpeed() const {
    if (settings_.flySpeed > 0.0) return settings_.flySpeed;
    return std::max(10.0, 0.05 * double(glm::length(framing_.max - framing_.min)));
}

void CameraController::setFlyInput(glm::dvec3 forwardRightUp, double boost) {
    const Basis b = basisOf(goal_);
    flyVelocity_ = (b.forward * forwardRightUp.x + b.right * forwardRightUp.y +
                    glm::dvec3(0.0, 0.0, 1.0) * forwardRightUp.z) * (flySpeed() * boost);
}

void CameraController::update(double dt) {
    if (dt <= 0.0) return;
    const double tau = settings_.dampingS;
    const double keep = tau > 0.0 ? std::exp(-dt / tau) : 0.0;
    const glm::dvec3 curEye = current_.eye(), goalEye = goal_.eye();
    const glm::dvec3 v = mode_ == CameraMode::Fly ? flyVelocity_ : glm::dvec3(0.0);

    current_.yaw = approach(current_.yaw, goal_.yaw, keep);
    current_.pitch = approach(current_.pitch, goal_.pitch, keep);
    current_.fovYDeg = approach(current_.fovYDeg, goal_.fovYDeg, keep);
    current_.distance = approachLog(current_.distance, goal_.distance, keep);
    current_.orthoHeight = approachLog(current_.orthoHeight, goal_.orthoHeight, keep);
    current_.orthographic = goal_.orthographic;
    if (mode_ == CameraMode::Fly) {
        // The goal's eye moves at v; the shown eye follows it exactly as the
        // damping equation says (c' = (g - c) / tau), whatever the step.
        const glm::dvec3 goalEyeNow = goalEye + v * dt;
        const glm::dvec3 lag = v * tau;
        const glm::dvec3 eye = goalEyeNow - lag + (curEye - goalEye + lag) * keep;
        goal_.pivot = goalEyeNow + goal_.forward() * goal_.distance;
        current_.pivot = eye + current_.forward() * current_.distance;
    } else {
        current_.pivot = approach(current_.pivot, goal_.pivot, keep);
    }
    if (settled()) current_ = goal_;
}

bool CameraController::settled() const {
    if (mode_ == CameraMode::Fly && glm::length(flyVelocity_) > 0.0) return false;
    const double scale = std::max(1.0, current_.distance);
    return glm::length(current_.pivot - goal_.pivot) < 1e-7 * scale && std::abs(current_.yaw - goal_.yaw) < 1e-9 &&
           std::abs(current_.pitch - goal_.pitch) < 1e-9 && std::abs(current_.fovYDeg - goal_.fovYDeg) < 1e-9 &&
           std::abs(std::log(current_.distance / goal_.distance)) < 1e-9 &&
           std::abs(std::log(current_.orthoHeight / goal_.orthoHeight)) < 1e-9;
}

Camera CameraController::camera() const {
    Camera c;
    c.eye = glm::vec3(current_.eye() - origin_);  // rebased in double, then to float
    c.target = glm::vec3(current_.pivot - origin_);
    c.up = glm::vec3(current_.up());
    c.fovYDeg = float(current_.fovYDeg);
    c.orthographic = current_.orthographic;
    c.orthoHeight = float(current_.orthoHeight);
    fitClipPlanes(c, framing_);
    return c;
}

}  // namespace vedute::render
