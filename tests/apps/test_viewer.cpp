// vedute-view as a user runs it, in a virtual X display (xvfb-run) with
// lavapipe and validation on: a few frames and a screenshot that equals
// vedute-capture's image of the same city, camera and size; a scripted
// resize that recreates the swapchain; a camera path played back; and the
// one-line errors. Without a display server the window tests skip with a
// message, except under CI=true, where that is a failure.
#include "app_run.hpp"

#include "image/image_io.hpp"
#include "render/camera_path_file.hpp"

#include "../../apps/view/path_recorder.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace {

using vedute::test::CliResult;
using vedute::test::runCommand;

const std::string kXvfb = "xvfb-run -a -s '-screen 0 1920x1080x24' ";

// Whether a virtual display starts here (once per test binary).
bool displayAvailable() {
    static const bool ok = runCommand(kXvfb + "true").exitCode == 0;
    return ok;
}

bool underCi() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

#define REQUIRE_DISPLAY()                                                                             \
    do {                                                                                              \
        if (!displayAvailable()) {                                                                    \
            if (underCi()) FAIL() << "xvfb-run cannot start a display (install xvfb); CI=true needs it"; \
            GTEST_SKIP() << "no display: xvfb-run cannot start one (install xvfb)";                   \
        }                                                                                             \
    } while (0)

CliResult view(const std::string& args, const std::string& cwd = ".") {
    return runCommand("cd '" + cwd + "' && " + kXvfb + VEDUTE_VIEW_EXE + " " + args);
}
CliResult viewWithoutDisplay(const std::string& args) {
    return runCommand(std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + VEDUTE_VIEW_EXE + " " + args);
}
CliResult capture(const std::string& args) { return runCommand(std::string(VEDUTE_CAPTURE_EXE) + " " + args); }

// Per-channel differences of two 8-bit images: the largest, and the share
// of channels that differ at all.
struct Difference {
    int worst = 0;
    double differing = 0.0;
};
Difference compare(const vedute::image::Image8& a, const vedute::image::Image8& b) {
    Difference d;
    size_t n = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const int e = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
        d.worst = std::max(d.worst, e);
        n += e != 0;
    }
    d.differing = double(n) / double(a.rgb.size());
    return d;
}

size_t distinctGreys(const vedute::image::Image8& img) {
    std::vector<bool> seen(256);
    for (size_t i = 0; i < img.rgb.size(); i += 3) seen[img.rgb[i]] = true;
    return size_t(std::count(seen.begin(), seen.end(), true));
}

const std::string kCity = "--buildings 300 --seed 3 --width 320 --height 200 --msaa 4";

// The viewer draws through the renderer and passes of the capture and
// writes its screenshot with the capture's code: the same image. Tolerance:
// every channel within 2 of 255 and at most 0.5 % of channels differing
// (lavapipe renders deterministically, so they are identical in practice).
TEST(Viewer, ScreenshotEqualsTheCaptureOfTheSameView) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const CliResult v = view(kCity + " --camera oblique --frames 5 --validate --screenshot " + (dir / "view.png"));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    const CliResult c = capture(kCity + " --camera oblique --quiet --out " + (dir / "capture.png"));
    ASSERT_EQ(c.exitCode, 0) << c.output;
    const auto a = vedute::image::readImage8(dir / "view.png"), b = vedute::image::readImage8(dir / "capture.png");
    ASSERT_EQ(a.width, 320u);
    ASSERT_EQ(a.height, 200u);
    ASSERT_EQ(b.width, a.width);
    ASSERT_EQ(b.height, a.height);
    const Difference d = compare(a, b);
    EXPECT_LE(d.worst, 2);
    EXPECT_LE(d.differing, 0.005);
    EXPECT_GT(distinctGreys(a), 20u);  // a city, not a blank frame
}

TEST(Viewer, ScriptedResizesRecreateTheSwapchain) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const CliResult v = view(kCity + " --frames 12 --resize-at 3:400x300,7:500x260 --validate --screenshot " +
                             (dir / "resized.png"));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_NE(v.output.find("swapchain recreated: 400x300"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("swapchain recreated: 500x260"), std::string::npos) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    const auto img = vedute::image::readImage8(dir / "resized.png");  // the last frame, at the new size
    EXPECT_EQ(img.width, 500u);
    EXPECT_EQ(img.height, 260u);
    EXPECT_GT(distinctGreys(img), 20u);
}

// A one-keyframe path played from the start shows its camera: the capture
// of the same explicit camera. A screenshot at twice the size too.
TEST(Viewer, PlaysACameraPathAndScalesScreenshots) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    vedute::render::CameraPath path;
    vedute::render::CameraKeyframe k;
    k.position = {250.0f, -300.0f, 180.0f};
    k.target = {0.0f, 20.0f, 0.0f};
    k.fovYDeg = 40.0f;
    path.keyframes = {k};
    vedute::render::writeCameraPath(dir / "path.json", path);
    const CliResult v = view(kCity + " --camera-path " + (dir / "path.json") +
                             " --play --frames 3 --validate --screenshot-scale 2 --screenshot " + (dir / "path.png"));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    const CliResult c = capture("--buildings 300 --seed 3 --width 640 --height 400 --msaa 4 --eye 250,-300,180 "
                                "--target 0,20,0 --fov 40 --quiet --out " + (dir / "capture.png"));
    ASSERT_EQ(c.exitCode, 0) << c.output;
    const auto a = vedute::image::readImage8(dir / "path.png"), b = vedute::image::readImage8(dir / "capture.png");
    ASSERT_EQ(a.width, 640u);
    ASSERT_EQ(a.height, 400u);
    const Difference d = compare(a, b);
    EXPECT_LE(d.worst, 2);
    EXPECT_LE(d.differing, 0.005);
}

// Keys pressed by the script go through the same handling as real ones: K
// records keyframes into --record-path, 2 moves to the oblique preset, F12
// writes vedute-view-001.png, P plays the recorded path, 3, F, 4 and Tab
// switch views and modes (with validation on), Esc quits.
TEST(Viewer, ScriptedKeysRecordAPathTakeAScreenshotAndPlayIt) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const CliResult v = view(kCity + " --frames 16 --keys-at 2:K,3:2,9:K,10:F12,11:P,12:3,13:F,14:4,15:TAB --validate "
                             "--record-path " + (dir / "rec.json"), dir / "");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("playing the recorded path"), std::string::npos) << v.output;
    const vedute::render::CameraPath path = vedute::render::loadCameraPath(dir / "rec.json");
    ASSERT_EQ(path.keyframes.size(), 2u);
    EXPECT_GT(path.keyframes[1].time, 0.0);
    EXPECT_GT(glm::length(path.keyframes[1].position - path.keyframes[0].position), 1.0f);  // the view moved
    const auto shot = vedute::image::readImage8(dir / "vedute-view-001.png");
    EXPECT_EQ(shot.width, 320u);
    EXPECT_GT(distinctGreys(shot), 20u);

    const CliResult esc = view(kCity + " --frames 100 --keys-at 3:ESC");
    ASSERT_EQ(esc.exitCode, 0) << esc.output;
    EXPECT_NE(esc.output.find(": 4 frames in"), std::string::npos) << esc.output;
}

// The scene loads before any window opens: a broken model fails with one
// line even where no display exists, so no window can be left open.
TEST(Viewer, AMissingModelIsAOneLineErrorBeforeAnyWindow) {
    const CliResult r = viewWithoutDisplay("--model /nonexistent/city.glb --frames 1");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/city.glb"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(Viewer, NoDisplayIsAOneLineError) {
    const CliResult r = viewWithoutDisplay("--buildings 50 --frames 1");
    EXPECT_EQ(r.exitCode, 6) << r.output;
    EXPECT_NE(r.output.find("cannot open a window"), std::string::npos) << r.output;
}

TEST(Viewer, BadOptionsAreOneLineErrors) {
    for (const char* args : {"--present vsync", "--resize-at 3:640", "--resize-at 5:10x10,4:20x20",
                             "--screenshot-scale 9", "--play", "--camera-path /no/such.json", "--keys-at 3:PGUP",
                             "--keys-at 5:K,4:P"}) {
        const CliResult r = viewWithoutDisplay(args);
        EXPECT_EQ(r.exitCode, 1) << args << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << ": " << r.output;
    }
}

TEST(Viewer, AScreenshotInAnUnknownFormatFailsBeforeAnyWindow) {
    const CliResult r = viewWithoutDisplay("--screenshot out.bmp");
    EXPECT_EQ(r.exitCode, 3) << r.output;  // as vedute-capture's --out
    EXPECT_NE(r.output.find("out.bmp"), std::string::npos) << r.output;
}

TEST(Viewer, HelpListsTheKeysAndOptions) {
    const CliResult r = viewWithoutDisplay("--help");
    EXPECT_EQ(r.exitCode, 0);
    for (const char* s : {"--present", "--frames", "--screenshot FILE", "--screenshot-scale", "--camera-path", "--play",
                          "--resize-at", "--keys-at", "--buildings", "--model", "--style", "--camera", "F12", "Tab", "street level"})
        EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

// The viewer's recorder writes paths the camera-path reader (and so
// vedute-bench --workload path) loads back.
TEST(PathRecorder, RecordsKeyframesThatLoadBack) {
    vedute::view::PathRecorder rec;
    vedute::render::Camera cam;
    cam.eye = {10.0f, -20.0f, 30.0f};
    cam.target = {1.0f, 2.0f, 0.0f};
    cam.fovYDeg = 50.0f;
    std::string why;
    EXPECT_TRUE(rec.add(cam, 100.0, &why));
    cam.eye.x = 15.0f;
    EXPECT_FALSE(rec.add(cam, 100.0, &why));  // not later
    EXPECT_TRUE(rec.add(cam, 101.5, &why));
    vedute::render::Camera plan = cam;
    plan.orthographic = true;
    EXPECT_FALSE(rec.add(plan, 103.0, &why));  // a path does not mix projections
    EXPECT_NE(why.find("orthographic"), std::string::npos);

    rec.toggleContinuous();
    int added = 0;
    for (int i = 1; i <= 30; ++i) added += rec.tick(cam, 101.5 + i * 0.01);  // 0.3 s at 100 Hz: every 0.1 s
    EXPECT_EQ(added, 3);

    vedute::test::TempDir dir("vedute_path_");
    vedute::render::writeCameraPath(dir / "p.json", rec.path());
    const vedute::render::CameraPath back = vedute::render::loadCameraPath(dir / "p.json");
    ASSERT_EQ(back.keyframes.size(), 5u);
    EXPECT_DOUBLE_EQ(back.keyframes[0].time, 0.0);
    EXPECT_NEAR(back.keyframes[1].time, 1.5, 1e-9);
    EXPECT_EQ(back.keyframes[1].position, glm::vec3(15.0f, -20.0f, 30.0f));
    EXPECT_EQ(back.keyframes[0].fovYDeg, 50.0f);
}

}  // namespace
