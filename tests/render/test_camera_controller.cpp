// The viewer's camera controller, on the CPU: presets round-trip exactly,
// the point under the cursor stays there while orbiting, zooming and
// panning, damped motion is the same at 30 and 120 frames a second, and a
// model far from the world origin gets the same camera as one at it.
#include "render/camera_controller.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace vedute;
using render::CameraController;

namespace {

constexpr float kAspect = 16.0f / 9.0f;
// Where a point lands on the GPU camera, in normalised image units: 5e-4
// (a quarter of a pixel 1000 pixels wide). The controller's rays are exact
// in double; the GPU camera (render::Camera::view) looks along eye + forward
// summed in float, which turns it by up to ~3e-5 rad with the eye 2 km away
// (1.1e-4 here).
constexpr double kNdcTolerance = 5e-4;

render::Framing cityFraming() {
    render::Framing f = render::framingOfBox({-500.0f, -400.0f, 0.0f}, {500.0f, 400.0f, 60.0f});
    f.streetEye = {10.0f, -50.0f, 1.7f};
    return f;
}

// Where a world point lands in normalised image coordinates (x right, y down).
glm::dvec2 ndcOf(const CameraController& c, glm::dvec3 world) {
    const glm::vec3 local(world - c.origin());
    const glm::vec4 q = c.camera().viewProjection(kAspect) * glm::vec4(local, 1.0f);
    return {q.x / q.w, q.y / q.w};
}

void settle(CameraController& c) {
    for (int i = 0; i < 2000 && !c.settled(); ++i) c.update(1.0 / 60.0);
    ASSERT_TRUE(c.settled());
}

double maxAbsDiff(const glm::mat4& a, const glm::mat4& b) {
    double d = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) d = std::max(d, double(std::abs(a[i][j] - b[i][j])));
    return d;
}

TEST(CameraController, PresetsRoundTripToTheSameCamera) {
    const render::Framing f = cityFraming();
    for (auto p : {render::CameraPreset::Birdseye, render::CameraPreset::Oblique, render::CameraPreset::Street,
                   render::CameraPreset::Top}) {
        CameraController c(f, glm::dvec3(0.0), kAspect);
        const render::Camera want = render::presetCamera(p, f, kAspect);
        c.setCamera(want, true);
        const render::Camera got = c.camera();
        SCOPED_TRACE(render::cameraPresetName(p));
        EXPECT_EQ(got.eye, want.eye);
        EXPECT_EQ(got.target, want.target);
        EXPECT_EQ(got.fovYDeg, want.fovYDeg);
        EXPECT_EQ(got.orthographic, want.orthographic);
        EXPECT_EQ(got.orthoHeight, want.orthoHeight);
        EXPECT_EQ(got.nearPlane, want.nearPlane);
        EXPECT_EQ(got.farPlane, want.farPlane);
        // The plan view's up comes from the yaw: equal to 1e-6.
        EXPECT_LE(maxAbsDiff(got.viewProjection(kAspect), want.viewProjection(kAspect)), 1e-6);
    }
}

TEST(CameraController, ZoomKeepsThePointUnderTheCursor) {
    CameraController c(cityFraming(), glm::dvec3(0.0), kAspect);
    const glm::dvec2 cursor(0.3, -0.2);
    const glm::dvec3 p = render::pointUnderRay(c.ray(cursor, kAspect), {}, 0.0, 100.0);
    EXPECT_NEAR(p.z, 0.0, 1e-9);  // on the ground
    const double before = c.goal().distance;
    c.zoom(p, 3.0);
    settle(c);
    EXPECT_NEAR(c.current().distance, before * std::pow(0.85, 3.0), 1e-6 * before);
    const glm::dvec2 at = ndcOf(c, p);
    EXPECT_NEAR(at.x, cursor.x, kNdcTolerance);
    EXPECT_NEAR(at.y, cursor.y, kNdcTolerance);
}

TEST(CameraController, PanKeepsTheGrabbedPointUnderTheCursor) {
    CameraController c(cityFraming(), glm::dvec3(0.0), kAspect);
    const glm::dvec3 grabbed = render::pointUnderRay(c.ray({0.1, 0.2}, kAspect), {}, 0.0, 100.0);
    const glm::dvec3 pivotBefore = c.goal().pivot;
    for (int i = 1; i <= 10; ++i) c.pan(grabbed, {0.1 - 0.03 * i, 0.2 + 0.02 * i}, kAspect);  // a drag
    settle(c);
    EXPECT_GT(glm::length(c.current().pivot - pivotBefore), 10.0);
    const glm::dvec2 at = ndcOf(c, grabbed);
    EXPECT_NEAR(at.x, 0.1 - 0.3, kNdcTolerance);
    EXPECT_NEAR(at.y, 0.2 + 0.2, kNdcTolerance);
}

TEST(CameraController, OrbitTurnsAboutThePointUnderTheCursor) {
    CameraController c(cityFraming(), glm::dvec3(0.0), kAspect);
    const glm::dvec2 cursor(-0.4, 0.3);
    const glm::dvec3 p = render::pointUnderRay(c.ray(cursor, kAspect), {}, 0.0, 100.0);
    const double yaw = c.goal().yaw, pitch = c.goal().pitch;
    c.orbit(p, 80.0, 30.0);
    settle(c);
    EXPECT_NEAR(c.current().yaw, yaw - 80.0 * 0.005, 1e-9);
    EXPECT_NEAR(c.current().pitch, pitch - 30.0 * 0.005, 1e-9);
    const glm::dvec2 at = ndcOf(c, p);
    EXPECT_NEAR(at.x, cursor.x, kNdcTolerance);
    EXPECT_NEAR(at.y, cursor.y, kNdcTolerance);
    c.orbit(p, 0.0, -1e5);  // never below the horizon
    EXPECT_LE(c.goal().pitch, -0.02 + 1e-12);
}

TEST(CameraController, PlanViewOrbitOnlyTurnsAndZoomKeepsThePoint) {
    CameraController c(cityFraming(), glm::dvec3(0.0), kAspect);
    c.setCamera(render::presetCamera(render::CameraPreset::Top, cityFraming(), kAspect), true);
    const glm::dvec3 p = render::pointUnderRay(c.ray({0.5, 0.5}, kAspect), {}, 0.0, 100.0);
    c.orbit(p, 100.0, 100.0);
    settle(c);
    EXPECT_DOUBLE_EQ(c.current().pitch, -3.14159265358979323846 / 2);
    const double h = c.goal().orthoHeight;
    c.zoom(p, 2.0);
    settle(c);
    EXPECT_NEAR(c.current().orthoHeight, h * 0.85 * 0.85, 1e-6 * h);
    const glm::dvec2 at = ndcOf(c, p);
    EXPECT_NEAR(at.x, 0.5, kNdcTolerance);
    EXPECT_NEAR(at.y, 0.5, kNdcTolerance);
}

// The same input, shown at 30 and at 120 frames a second, is at the same
// pose at the same time (to 1e-9: the damping is integrated exactly).
TEST(CameraController, DampedMotionIsTheSameAt30And120Fps) {
    auto run = [](int fps, double seconds) {
        CameraController c(cityFraming(), glm::dvec3(0.0), kAspect);
        const glm::dvec3 p = render::pointUnderRay(c.ray({0.2, 0.1}, kAspect), {}, 0.0, 100.0);
        c.zoom(p, 4.0);
        c.orbit(p, 120.0, -20.0);
        for (int i = 0; i < int(std::lround(seconds * fps)); ++i) c.update(1.0 / fps);
        return c;
    };
    const CameraController a = run(30, 0.2), b = run(120, 0.2), start = run(30, 0.0);
    EXPECT_NEAR(a.current().distance, b.current().distance, 1e-9 * a.current().distance);
    EXPECT_NEAR(a.current().yaw, b.current().yaw, 1e-9);
    EXPECT_NEAR(a.current().pitch, b.current().pitch, 1e-9);
    EXPECT_LE(glm::length(a.current().pivot - b.current().pivot), 1e-9 * a.current().distance);
    // Smooth: 0.2 s in (2.5 time constants) it has moved, not yet arrived.
    EXPECT_LT(a.current().distance, start.current().distance);
    EXPECT_GT(a.current().distance, a.goal().distance * 1.001);
}

TEST(CameraController, FlyingIsTheSameAt30And120Fps) {
    auto run = [](int fps, bool turn) {
        CameraController c(cityFraming(), glm::dvec3(0.0), kAspect);
        c.preset(render::CameraPreset::Street, kAspect);
        settle(c);
        const glm::dvec3 start = c.current().eye();
        if (turn) c.look(120.0, -40.0);
        const int frames = turn ? fps / 2 : fps;  // one second forward, right and up; or half a second turning in place
        for (int i = 0; i < frames; ++i) {
            c.setFlyInput(turn ? glm::dvec3(0.0) : glm::dvec3(1.0, 0.5, 0.25));
            c.update(1.0 / fps);
        }
        return std::make_pair(c.current().eye() - start, c);
    };
    const auto [a, ca] = run(30, false);
    const auto [b, cb] = run(120, false);
    EXPECT_GT(glm::length(a), 5.0);  // it moved (at least 10 m/s, less the lag)
    EXPECT_LE(glm::length(a - b), 1e-6);
    EXPECT_EQ(ca.mode(), render::CameraMode::Fly);
    // A turn given at once (a drag's step) settles the same way at both rates.
    // (Turning while moving samples the direction once a frame: that input,
    // not the damping, differs with the frame rate.)
    const auto [ta, tca] = run(30, true);
    const auto [tb, tcb] = run(120, true);
    EXPECT_NEAR(tca.current().yaw, tcb.current().yaw, 1e-9);
    EXPECT_NEAR(tca.current().pitch, tcb.current().pitch, 1e-9);
    EXPECT_GT(tca.current().yaw, tca.goal().yaw + 1e-4);  // still turning after 0.5 s (6 time constants)
    EXPECT_LE(glm::length(ta - tb), 1e-6);
}

// A model 1e6 m from the world origin (rebased for the GPU) gets the camera
// a model at the origin gets from the same input: the view matrix to 1e-5
// (a float camera at 1e6 m would be off by centimetres: float's spacing
// there is 0.0625 m), the eye to 1e-4 m, close up (2 m from a wall).
TEST(CameraController, FarFromTheOriginTheViewIsAsPreciseAsAtIt) {
    const render::Framing f = cityFraming();
    const std::vector<render::Box> boxes = {{{-10.0f, -10.0f, 0.0f}, {10.0f, 10.0f, 30.0f}}};
    auto run = [&](glm::dvec3 origin) {
        CameraController c(f, origin, kAspect);
        for (int i = 0; i < 60; ++i) {
            const render::Ray r = c.toLocal(c.ray({0.01, 0.02}, kAspect));
            c.zoom(c.toWorld(render::pointUnderRay(r, boxes, 0.0, 100.0)), 1.0);
            c.update(1.0 / 60.0);
        }
        const glm::dvec3 p = c.toWorld(render::pointUnderRay(c.toLocal(c.ray({0.0, 0.0}, kAspect)), boxes, 0.0, 1.0));
        c.orbit(p, 33.0, 7.0);
        c.pan(p, {0.05, 0.0}, kAspect);
        settle(c);
        return c;
    };
    const CameraController near = run(glm::dvec3(0.0)), far = run(glm::dvec3(1e6, -2e6, 300.0));
    EXPECT_GT(far.current().pivot.x, 9e5);  // the pose is kept in world coordinates
    EXPECT_LT(near.current().distance, 5.0);
    const render::Camera a = near.camera(), b = far.camera();
    EXPECT_LE(glm::length(glm::dvec3(a.eye) - glm::dvec3(b.eye)), 1e-4);
    EXPECT_LE(maxAbsDiff(a.view(), b.view()), 1e-5);
}

TEST(CameraController, FrameSceneKeepsTheWholeBoxInView) {
    CameraController c(cityFraming(), glm::dvec3(0.0), kAspect);
    c.preset(render::CameraPreset::Street, kAspect);
    settle(c);
    c.frameScene(kAspect);
    settle(c);
    EXPECT_EQ(c.mode(), render::CameraMode::Orbit);
    const render::Framing f = cityFraming();
    double widest = 0.0;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 q((i & 1) ? f.max.x : f.min.x, (i & 2) ? f.max.y : f.min.y, (i & 4) ? f.max.z : f.min.z);
        const glm::dvec2 at = ndcOf(c, q);
        EXPECT_LE(std::abs(at.x), 0.97);
        EXPECT_LE(std::abs(at.y), 0.97);
        widest = std::max({widest, std::abs(at.x), std::abs(at.y)});
    }
    EXPECT_GT(widest, 0.9);  // fitted, not merely far away
}

TEST(SceneRay, TheNearestBoxBeforeTheGround) {
    const std::vector<render::Box> boxes = {{{0, 0, 0}, {10, 10, 20}}, {{20, 0, 0}, {30, 10, 40}}};
    const render::Ray down{{5.0, 5.0, 100.0}, {0.0, 0.0, -1.0}};
    EXPECT_NEAR(render::pointUnderRay(down, boxes, 0.0, 1.0).z, 20.0, 1e-9);  // the roof
    const render::Ray street{{15.0, 5.0, 100.0}, {0.0, 0.0, -1.0}};
    EXPECT_NEAR(render::pointUnderRay(street, boxes, 0.0, 1.0).z, 0.0, 1e-9);  // between: the ground
    const render::Ray east{{-5.0, 5.0, 30.0}, {1.0, 0.0, 0.0}};
    EXPECT_NEAR(render::pointUnderRay(east, boxes, 0.0, 7.0).x, 20.0, 1e-9);   // over the low box, into the tall one
    const render::Ray up{{-5.0, 5.0, 50.0}, {0.0, 0.0, 1.0}};
    EXPECT_NEAR(render::pointUnderRay(up, boxes, 0.0, 7.0).z, 57.0, 1e-9);    // nothing: the fallback distance
}

}  // namespace
