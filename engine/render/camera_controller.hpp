// The viewer's camera, as pure math (no window, no input library): orbit,
// pan and zoom about a point in the scene, a fly mode, the presets and
// frame-the-scene, with damped motion. Input changes a goal pose; update(dt)
// moves the shown pose toward it, exponentially with time constant
// Settings::dampingS, integrated exactly (also while flying at constant
// speed), so the motion is the same at 30 and at 120 frames a second.
//
// Poses are kept in world coordinates in double precision (a model's
// coordinates plus its origin: national grids, earth-centred frames) and
// rebased to the scene's local frame only for the GPU camera, so a model far
// from the world origin does not jitter.
#pragma once

#include "render/camera.hpp"
#include "render/scene_ray.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vedute::render {

// The eye looks at `pivot` from `distance` metres; yaw is the horizontal
// view direction (radians counter-clockwise from +X, east), pitch its angle
// above the horizon (negative: looking down; -pi/2 straight down).
struct CameraPose {
    glm::dvec3 pivot{0.0};
    double yaw = 0.0, pitch = -0.5, distance = 100.0;
    double fovYDeg = 30.0;
    bool orthographic = false;
    double orthoHeight = 100.0;
    glm::dvec3 forward() const;
    glm::dvec3 eye() const { return pivot - forward() * distance; }
    // The camera's up: +Z, or the horizontal view direction when looking
    // (almost) straight down, so yaw still turns a plan view.
    glm::dvec3 up() const;
};

enum class CameraMode { Orbit, Fly };

class CameraController {
public:
    struct Settings {
        double dampingS = 0.08;           // time constant of the damped motion (0: none)
        double radiansPerPixel = 0.005;   // orbit and look
        double zoomPerStep = 0.85;        // distance factor per wheel step
        double flySpeed = 0.0;            // m/s; 0: 5 % of the scene's diagonal, at least 10
        double minDistance = 0.5;         // metres from the pivot
    };

    // `framing` is in the scene's local coordinates, `origin` the world
    // position of the local origin. Starts at the bird's-eye preset.
    CameraController(const Framing& framing, glm::dvec3 origin, float aspect);
    CameraController(const Framing& framing, glm::dvec3 origin, float aspect, const Settings& s);

    // A camera in local coordinates (a preset, a command line's, a path's):
    // at once, or as the new goal (damped; a change of projection jumps).
    void setCamera(const Camera& local, bool immediately);
    void preset(CameraPreset p, float aspect);  // street level flies, the others orbit
    void frameScene(float aspect);              // the whole scene in view, from the current direction
    void setMode(CameraMode m);
    CameraMode mode() const { return mode_; }

    // The ray through a point of the image (x right, y down, -1..1) of the
    // shown camera, in world coordinates.
    Ray ray(glm::dvec2 ndc, float aspect) const;
    // Input, in world coordinates. Orbit: the view turned about `around`
    // (dx: yaw, dy: pitch, in pixels; plan views only turn). Pan: the goal
    // moved so the grabbed point lies on the ray again (in its horizontal
    // plane; the ray through ndc of the goal camera). Zoom: toward `toward` (steps > 0: closer), so it stays under
    // the cursor. Look: the fly camera turned about its eye.
    void orbit(glm::dvec3 around, double dxPixels, double dyPixels);
    void pan(glm::dvec3 grabbed, glm::dvec2 ndc, float aspect);
    void zoom(glm::dvec3 toward, double steps);
    void look(double dxPixels, double dyPixels);
    // Fly mode: movement along the view direction, to the right and up,
    // each -1..1, times the fly speed (and `boost`).
    void setFlyInput(glm::dvec3 forwardRightUp, double boost = 1.0);

    void update(double dt);  // seconds since the last frame
    bool settled() const;    // the shown pose is the goal

    // The shown camera rebased to local coordinates, clip planes fitted to the scene.
    Camera camera() const;
    const CameraPose& current() const { return current_; }
    const CameraPose& goal() const { return goal_; }
    glm::dvec3 origin() const { return origin_; }
    // The rays' coordinates to the boxes' (local) and back.
    Ray toLocal(const Ray& world) const { return {world.origin - origin_, world.dir}; }
    glm::dvec3 toWorld(glm::dvec3 local) const { return local + origin_; }
    double groundHeight() const { return double(framing_.min.z) + origin_.z; }  // world

private:
    CameraPose poseOf(const Camera& local) const;
    double flySpeed() const;
    double maxDistance() const;  // zooming out stops here (20 scene diagonals)

    Framing framing_;
    glm::dvec3 origin_;
    Settings settings_;
    CameraMode mode_ = CameraMode::Orbit;
    CameraPose current_, goal_;
    glm::dvec3 flyVelocity_{0.0};  // world m/s, applied to the goal's eye
};

// Wraps an angle difference into [-pi, pi].
double wrapAngle(double a);

}  // namespace vedute::render
