// vedute-view as a user runs it, in a virtual X display (xvfb-run) with
// lavapipe and validation on: a few frames and a screenshot that equals
// vedute-capture's image of the same city, camera and size; a scripted
// resize that recreates the swapchain; a camera path played back; and the
// one-line errors. Without a display server the window tests skip with a
// message, except under CI=true, where that is a failure.
#include "app_run.hpp"

#include "image/image_io.hpp"
#include "models/model.hpp"
#include "test_support.hpp"
#include "geo_test_city.hpp"
#include "render/camera_path_file.hpp"

#include "../../apps/view/glfw_ui_input.hpp"
#include "../../apps/view/object_info.hpp"
#include "../../apps/view/path_recorder.hpp"
#include "../../apps/view/scene_loader.hpp"
#include "../../apps/view/pick_pivot.hpp"
#include "common/render_switches.hpp"
#include "common/scene_source.hpp"
#include "core/error.hpp"
#include "render/scene_ray.hpp"
#include "render/style_file.hpp"
#include "render/style_write.hpp"

#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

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

// A command under xvfb-run. Once in a while, on a loaded machine, xvfb-run
// cannot remove its own temporary folder after the command ran and exits 5
// instead of with the command's status: that run is repeated (once).
CliResult underXvfb(const std::string& command) {
    static const std::string kCleanupFailed = "xvfb-run: error: problem while cleaning up temporary directory";
    CliResult r = runCommand(command);
    if (r.exitCode == 5 && r.output.find(kCleanupFailed) != std::string::npos) r = runCommand(command);
    return r;
}

CliResult view(const std::string& args, const std::string& cwd = ".") {
    return underXvfb("cd '" + cwd + "' && " + kXvfb + VEDUTE_VIEW_EXE + " " + args);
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
                             "--keys-at 5:K,4:P", "--style-replace-at 3:b.json", "--click-at 3:10",
                             "--click-at 5:1:1,4:2:2", "--click-at 3:-1:4", "--no-ui --screenshot-ui",
                             "--screenshot-ui --screenshot-scale 2", "--up 0,0,0", "--up nan,1,0"}) {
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
                          "--resize-at", "--keys-at", "--buildings", "--model", "--style", "--camera", "F12", "Tab", "street level",
                          "--no-ui", "--stats", "--screenshot-ui", "--style-replace-at", "--click-at", "F1", "F2"})
        EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

// A rectangle "x0,y0-x1,y1" the viewer printed after `label`, in pixels.
std::optional<glm::vec4> printedRect(const std::string& output, const std::string& label) {
    const size_t at = output.find(label + " at ");
    if (at == std::string::npos) return std::nullopt;
    glm::vec4 r;
    if (std::sscanf(output.c_str() + at + label.size() + 4, "%f,%f-%f,%f", &r.x, &r.y, &r.z, &r.w) != 4)
        return std::nullopt;
    return r;
}

// Channels that differ inside the rectangle (grown by ImGui's 1 px fringe) and outside it.
struct Split {
    size_t inside = 0, outside = 0, insidePixels = 0;
};
Split split(const vedute::image::Image8& a, const vedute::image::Image8& b, glm::vec4 r) {
    r += glm::vec4(-1.0f, -1.0f, 1.0f, 1.0f);
    Split s;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const size_t p = i / 3;
        const float x = float(p % a.width) + 0.5f, y = float(p / a.width) + 0.5f;
        const bool in = x >= r.x && x < r.z && y >= r.y && y < r.w;
        if (in && i % 3 == 0) ++s.insidePixels;
        if (a.rgb[i] != b.rgb[i]) (in ? s.inside : s.outside) += 1;
    }
    return s;
}

const std::string kWide = "--buildings 300 --seed 3 --width 640 --height 400 --msaa 4 --camera oblique";

// F1 opens the style panel; a screenshot with --screenshot-ui has it, one
// without is the capture's image, and the two differ only inside the
// panel's rectangle (which the viewer prints on exit). F2 and --stats: the
// statistics overlay, the same way.
TEST(ViewerUi, ThePanelOpensByKeyAndScreenshotsLeaveItOutUnlessAsked) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const std::string run = kWide + " --frames 6 --keys-at 2:F1 --validate --screenshot ";
    const CliResult with = view(run + (dir / "with.png") + " --screenshot-ui");
    ASSERT_EQ(with.exitCode, 0) << with.output;
    EXPECT_EQ(with.output.find("validation"), std::string::npos) << with.output;
    const CliResult without = view(run + (dir / "without.png"));
    ASSERT_EQ(without.exitCode, 0) << without.output;
    const CliResult c = capture(kWide + " --quiet --out " + (dir / "capture.png"));
    ASSERT_EQ(c.exitCode, 0) << c.output;
    const auto rect = printedRect(with.output, "style panel");
    ASSERT_TRUE(rect.has_value()) << with.output;
    ASSERT_GT(rect->z - rect->x, 100.0f);
    ASSERT_LT(rect->z, 640.0f) << "the panel leaves room to its right";
    const auto a = vedute::image::readImage8(dir / "with.png"), b = vedute::image::readImage8(dir / "without.png"),
               cap = vedute::image::readImage8(dir / "capture.png");
    const Difference plain = compare(b, cap);
    EXPECT_LE(plain.worst, 2) << "without the UI: the capture's image";
    EXPECT_LE(plain.differing, 0.005);
    const Split s = split(a, b, *rect);
    EXPECT_EQ(s.outside, 0u) << "the UI changed pixels outside the panel";
    EXPECT_GT(s.inside, s.insidePixels) << "the panel covers its rectangle";

    const CliResult stats = view(kWide + " --frames 6 --stats --keys-at 3:F1,4:F1 --validate --screenshot-ui --screenshot " +
                                 (dir / "stats.png"));
    ASSERT_EQ(stats.exitCode, 0) << stats.output;
    EXPECT_EQ(stats.output.find("style panel at"), std::string::npos) << "F1 twice: closed again";
    const auto statsRect = printedRect(stats.output, "statistics");
    ASSERT_TRUE(statsRect.has_value()) << stats.output;
    const Split t = split(vedute::image::readImage8(dir / "stats.png"), cap, *statsRect);
    EXPECT_EQ(t.outside, 0u);
    EXPECT_GT(t.inside, t.insidePixels / 2);
}

// --no-ui: the live frame itself (no second rendering) is the capture's.
TEST(ViewerUi, WithoutTheUiTheFrameIsTheCapturesImage) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const CliResult v = view(kCity + " --camera oblique --frames 5 --no-ui --validate --keys-at 2:F1 --screenshot " +
                             (dir / "view.png"));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output.find("style panel at"), std::string::npos) << v.output;
    const CliResult c = capture(kCity + " --camera oblique --quiet --out " + (dir / "capture.png"));
    ASSERT_EQ(c.exitCode, 0) << c.output;
    const Difference d = compare(vedute::image::readImage8(dir / "view.png"), vedute::image::readImage8(dir / "capture.png"));
    EXPECT_LE(d.worst, 2);
    EXPECT_LE(d.differing, 0.005);
}

// The --style file rewritten on disk during the run (at a scripted frame,
// by the viewer itself, as an editor would) is reloaded: the last frame is
// the capture in the new style; a file that no longer parses keeps the old
// style and prints its one-line error. With the panel's watcher and, with
// --no-ui, the viewer's own.
TEST(ViewerUi, TheStyleFileReloadsWhenItChangesOnDisk) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    vedute::render::saveStyle(vedute::render::loadStyle("panorama"), dir / "watched.json");
    vedute::render::saveStyle(vedute::render::loadStyle("plan"), dir / "plan.json");
    std::ofstream(dir / "broken.json") << "{\"tone\": {\"levels\": 7}}\n";
    const CliResult planCapture = capture(kCity + " --camera oblique --style plan --quiet --out " + (dir / "plan.png"));
    const CliResult panoramaCapture =
        capture(kCity + " --camera oblique --style panorama --quiet --out " + (dir / "panorama.png"));
    ASSERT_EQ(planCapture.exitCode, 0) << planCapture.output;
    ASSERT_EQ(panoramaCapture.exitCode, 0) << panoramaCapture.output;
    for (const char* uiArg : {"", " --no-ui"}) {
        const std::string ui = uiArg;
        std::filesystem::copy_file(dir / "watched.json", dir / "start.json", std::filesystem::copy_options::overwrite_existing);
        const std::string run = kCity + " --camera oblique --frames 8 --validate --style " + (dir / "start.json") + ui;
        const CliResult reload = view(run + " --style-replace-at 3:" + (dir / "plan.json") + " --screenshot " + (dir / "r.png"));
        ASSERT_EQ(reload.exitCode, 0) << reload.output;
        EXPECT_NE(reload.output.find("reloaded " + (dir / "start.json")), std::string::npos) << ui << reload.output;
        Difference d = compare(vedute::image::readImage8(dir / "r.png"), vedute::image::readImage8(dir / "plan.png"));
        EXPECT_LE(d.worst, 2) << ui << ": the new style drawn";
        EXPECT_LE(d.differing, 0.005) << ui;

        std::filesystem::copy_file(dir / "watched.json", dir / "start.json", std::filesystem::copy_options::overwrite_existing);
        const CliResult broken = view(run + " --style-replace-at 3:" + (dir / "broken.json") + " --screenshot " + (dir / "b.png"));
        ASSERT_EQ(broken.exitCode, 0) << broken.output;
        const size_t at = broken.output.find("vedute-view: " + (dir / "start.json") + ": ");
        ASSERT_NE(at, std::string::npos) << ui << ": the parse error names the file\n" << broken.output;
        EXPECT_NE(broken.output.substr(at, broken.output.find('\n', at) - at).find("levels"), std::string::npos)
            << ui << ": and the key";
        d = compare(vedute::image::readImage8(dir / "b.png"), vedute::image::readImage8(dir / "panorama.png"));
        EXPECT_LE(d.worst, 2) << ui << ": the old style kept";
        EXPECT_LE(d.differing, 0.005) << ui;
    }
}

// A scripted click (press and release, no drag) picks the object under the
// cursor, with or without the UI; the selection window names it, the
// highlight shows only with --screenshot-ui. (That the pick is the object
// at the pixel is tested headless: tests/render/test_pick.cpp.)
TEST(ViewerUi, AClickSelectsTheObjectUnderTheCursor) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const std::string run = kCity + " --camera oblique --frames 6 --click-at 2:160:100 --validate --screenshot ";
    const CliResult v = view(run + (dir / "plain.png"));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    const size_t at = v.output.find("picked pixel 160,100: object ");
    ASSERT_NE(at, std::string::npos) << v.output;
    const std::string id = v.output.substr(at + 29, v.output.find(' ', at + 29) - at - 29);
    EXPECT_NE(v.output.find("selection window at"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find(": building " + id + "\n"), std::string::npos) << v.output;
    const CliResult noUi = view(run + (dir / "noui.png") + " --no-ui");
    ASSERT_EQ(noUi.exitCode, 0) << noUi.output;
    EXPECT_NE(noUi.output.find("picked pixel 160,100: object " + id + " "), std::string::npos) << noUi.output;
    const CliResult shown = view(run + (dir / "shown.png") + " --screenshot-ui");
    ASSERT_EQ(shown.exitCode, 0) << shown.output;
    const CliResult c = capture(kCity + " --camera oblique --quiet --out " + (dir / "capture.png"));
    ASSERT_EQ(c.exitCode, 0) << c.output;
    const auto cap = vedute::image::readImage8(dir / "capture.png");
    EXPECT_LE(compare(vedute::image::readImage8(dir / "plain.png"), cap).worst, 2) << "no highlight in a plain screenshot";
    EXPECT_LE(compare(vedute::image::readImage8(dir / "noui.png"), cap).worst, 2);
    EXPECT_GT(compare(vedute::image::readImage8(dir / "shown.png"), cap).differing, 0.001) << "highlight and window shown";
}

// What the selection window says of a synthetic building, a patch's trees
// and a model's object.
TEST(ObjectInfo, SaysWhatTheSceneKnowsOfTheObject) {
    vedute::cli::CityOptions o;
    o.buildings = 40;
    o.seed = 3;
    const vedute::cli::LoadedScene scene = vedute::cli::loadScene(o, "test", true);
    ASSERT_EQ(scene.buildings.size(), 40u);
    const vedute::cli::BuildingFacts& b = scene.buildings[7];
    const vedute::ui::ObjectInfo info = vedute::view::describeObject(scene, 7);
    EXPECT_EQ(info.title, "building 7");
    auto row = [&](const vedute::ui::ObjectInfo& i, const std::string& name) {
        for (const auto& [n, v] : i.rows)
            if (n == name) return v;
        return std::string("(missing)");
    };
    EXPECT_EQ(row(info, "floors"), std::to_string(int(std::lround(b.height / b.floorHeight))));
    EXPECT_EQ(row(info, "patch"), std::to_string(b.patch));
    EXPECT_EQ(row(info, "roof"), vedute::city::roofStyleName(b.roof));
    EXPECT_EQ(row(info, "landmark"), b.landmark ? "yes" : "no");
    for (uint32_t k = 40; k < scene.mesh.buildings.size(); ++k)
        if (scene.mesh.buildings[k].trees) {
            EXPECT_EQ(vedute::view::describeObject(scene, k).title.rfind("trees of patch ", 0), 0u);
            break;
        }
    vedute::cli::LoadedScene model;
    model.isModel = true;
    model.format = "CityJSON";
    model.mesh.buildings.resize(2);
    model.objectNames = {"NL.IMBAG.Pand.1", "NL.IMBAG.Pand.2"};
    model.attributes.beginObject();
    model.attributes.add("type", "BuildingPart");
    model.attributes.beginObject();
    model.attributes.add("type", "Building");
    model.attributes.add("b3_dak_type", "slanted");
    const vedute::ui::ObjectInfo m = vedute::view::describeObject(model, 1);
    EXPECT_EQ(m.title, "object 1");
    EXPECT_EQ(row(m, "id"), "NL.IMBAG.Pand.2");
    EXPECT_EQ(row(m, "format"), "CityJSON");
    EXPECT_EQ(row(m, "type"), "Building") << "the object's own attributes, not another's";
    EXPECT_EQ(row(m, "b3_dak_type"), "slanted");
    EXPECT_EQ(m.rows.size(), 4u);
    EXPECT_EQ(vedute::view::describeObject(model, 5).rows.size(), 0u) << "past the objects: the id only";
}

// A click on a loaded model's building: the selection window lists what its
// file says of it (the CityObject's type and attributes, read here from the
// file), printed by the viewer at exit.
TEST(ViewerUi, TheSelectionWindowListsAModelObjectsAttributes) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    // One box building filling the view: the centre pixel is on it.
    const std::string file = (dir / "house.city.json");
    const std::string text =
        R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},)"
        R"("CityObjects":{"house-1":{"type":"Building","attributes":{"name":"Haus am See","yearOfConstruction":1911,)"
        R"("roofs":{"shape":"gabled","tiles":["red","grey"]}},"geometry":[{"type":"Solid","lod":"1",)"
        R"("boundaries":[[[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]]}]}},)"
        R"("vertices":[[0,0,0],[20,0,0],[20,20,0],[0,20,0],[0,0,15],[20,0,15],[20,20,15],[0,20,15]]})";
    std::ofstream(file) << text;
    const CliResult v = view("--model " + file + " --width 320 --height 200 --frames 6 --click-at 2:160:100 --validate");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    ASSERT_NE(v.output.find("picked pixel 160,100: object 0 "), std::string::npos) << v.output;
    ASSERT_NE(v.output.find("selection window at"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("vedute-view:   id: house-1\n"), std::string::npos) << v.output;
    const auto obj = nlohmann::ordered_json::parse(text)["CityObjects"]["house-1"];
    EXPECT_NE(v.output.find("vedute-view:   type: " + obj["type"].get<std::string>() + "\n"), std::string::npos) << v.output;
    for (auto it = obj["attributes"].begin(); it != obj["attributes"].end(); ++it) {
        const std::string at = "vedute-view:   " + it.key() + ": ";
        const size_t p = v.output.find(at);
        ASSERT_NE(p, std::string::npos) << it.key() << "\n" << v.output;
        const std::string shown = v.output.substr(p + at.size(), v.output.find('\n', p + 1) - p - at.size());
        if (it.value().is_string()) {
            EXPECT_EQ(shown, it.value().get<std::string>());
        } else {
            EXPECT_EQ(nlohmann::ordered_json::parse(shown), it.value()) << shown;
        }
    }
}

// The pivot from pick answers: used while the cursor is on the answer's
// pixel and the camera's ray through it still passes the point (within
// PickPivot::kTolerance of the distance); a sky answer clears it.
TEST(PickPivot, TheExactPointWhileItIsStillUnderTheCursor) {
    vedute::view::PickPivot pivot;
    vedute::render::Ray ray;
    ray.origin = {0.0, 0.0, 100.0};
    ray.dir = glm::normalize(glm::dvec3(1.0, 0.0, -1.0));
    EXPECT_FALSE(pivot.at({10, 20}, ray).has_value()) << "no answer yet";
    vedute::render::PickHit hit;
    hit.pixel = {10, 20};
    hit.point = glm::dvec3(50.0, 0.0, 50.0) - glm::dvec3(1000.0, 2000.0, 0.0);  // local
    pivot.update(hit, {1000.0, 2000.0, 0.0});
    const auto p = pivot.at({10, 20}, ray);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(*p, glm::dvec3(50.0, 0.0, 50.0)) << "in world coordinates";
    EXPECT_FALSE(pivot.at({11, 20}, ray).has_value()) << "another pixel";
    const double along = std::sqrt(2.0) * 50.0;
    vedute::render::Ray turned = ray;
    turned.origin.y += 0.5 * vedute::view::PickPivot::kTolerance * along;
    EXPECT_TRUE(pivot.at({10, 20}, turned).has_value()) << "within the tolerance";
    turned.origin.y += 1.0 * vedute::view::PickPivot::kTolerance * along;
    EXPECT_FALSE(pivot.at({10, 20}, turned).has_value()) << "the camera moved: stale";
    vedute::render::Ray behind = ray;
    behind.dir = -ray.dir;
    EXPECT_FALSE(pivot.at({10, 20}, behind).has_value()) << "behind the eye";
    hit.point.reset();
    pivot.update(hit, {});
    EXPECT_FALSE(pivot.at({10, 20}, ray).has_value()) << "sky";
}

// GLFW's input as the UI reads it: points and the HiDPI scale, a click
// released before the frame still down for it, keys held or pressed, text.
TEST(GlfwUiInput, ConvertsTheWindowsInput) {
    vedute::view::Input in;
    in.cursor = {100.0, 50.0};
    in.buttons.push_back({GLFW_MOUSE_BUTTON_LEFT, 0, true, in.cursor});
    in.buttons.push_back({GLFW_MOUSE_BUTTON_LEFT, 0, false, in.cursor});
    in.keys.push_back({GLFW_KEY_BACKSPACE, 0});
    in.scroll = 2.0;
    in.scrollX = -1.0;
    in.text = {U'\u00e9'};
    const auto held = [](int key) { return key == GLFW_KEY_LEFT || key == GLFW_KEY_LEFT_SHIFT; };
    const auto u = vedute::view::toUiInput(in, 0.02, {640.0, 360.0}, {1280, 720}, held, [](int) { return false; });
    EXPECT_EQ(u.displaySize, glm::vec2(640.0f, 360.0f));
    EXPECT_EQ(u.framebufferScale, glm::vec2(2.0f, 2.0f));
    EXPECT_DOUBLE_EQ(u.deltaTime, 0.02);
    EXPECT_TRUE(u.mouseInWindow);
    EXPECT_EQ(u.mousePos, glm::vec2(100.0f, 50.0f));
    EXPECT_TRUE(u.mouseDown[0]) << "a click within one frame is not lost";
    EXPECT_FALSE(u.mouseDown[1]);
    EXPECT_EQ(u.wheel, glm::vec2(-1.0f, 2.0f));
    EXPECT_TRUE(u.keysDown[size_t(vedute::ui::UiKey::Backspace)]) << "pressed this frame";
    EXPECT_TRUE(u.keysDown[size_t(vedute::ui::UiKey::Left)]) << "held";
    EXPECT_FALSE(u.keysDown[size_t(vedute::ui::UiKey::Right)]);
    EXPECT_TRUE(u.shift);
    EXPECT_FALSE(u.ctrl);
    EXPECT_EQ(u.text, std::vector<uint32_t>{0xe9u});
    in.cursor = {-3.0, 10.0};
    EXPECT_FALSE(vedute::view::toUiInput(in, 0.02, {640.0, 360.0}, {1280, 720}, held, held).mouseInWindow);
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

// Loading (issue 13): scenes load in the background, the window open and
// drawing meanwhile; a dropped model replaces the scene; a broken one
// leaves it and says why. Scripted runs wait for loads (--frames counts,
// and --*-at fire at, frames drawn while no load runs).

std::string modelFile(const std::string& rel) {
    const auto dir = vedute::test::testDataDir();
    return dir ? *dir + "/" + rel : std::string();
}

// The number printed after `label` (e.g. "(", then " frames drawn meanwhile").
long printedNumberBefore(const std::string& output, const std::string& suffix) {
    const size_t at = output.find(suffix);
    if (at == std::string::npos) return -1;
    size_t from = at;
    while (from > 0 && std::isdigit(static_cast<unsigned char>(output[from - 1]))) --from;
    return from == at ? -1 : std::stol(output.substr(from, at - from));
}

// The command line's city loads with the window open: frames are drawn
// (placeholder ground, UI) before it is in, then --frames counts from it.
TEST(ViewerLoading, TheCommandLinesCityLoadsWhileFramesAreDrawn) {
    REQUIRE_DISPLAY();
    const CliResult v = view("--buildings 3000 --seed 5 --width 320 --height 200 --frames 3 --validate");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    const size_t started = v.output.find("loading 3000 buildings (seed 5) in the background");
    const size_t loaded = v.output.find("loaded 3000 buildings (seed 5): 3000 objects");
    ASSERT_NE(started, std::string::npos) << v.output;
    ASSERT_NE(loaded, std::string::npos) << v.output;
    EXPECT_LT(started, loaded);
    EXPECT_GE(printedNumberBefore(v.output, " frames drawn meanwhile"), 1) << v.output;
    EXPECT_NE(v.output.find(": 3 frames in"), std::string::npos) << v.output;
}

// A model dropped at a frame replaces the city: its object count, and the
// screenshot is vedute-capture's image of the model (same camera preset,
// size and style; tolerance as above), not the city's.
TEST(ViewerLoading, ADroppedModelReplacesTheScene) {
    REQUIRE_DISPLAY();
    const std::string model = modelFile("cityjson-cjio-testdata/delft.json");
    if (model.empty()) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    vedute::test::TempDir dir("vedute_view_");
    const size_t objects = vedute::models::loadModel(model).objectNames.size();
    const CliResult v = view(kCity + " --camera oblique --frames 5 --drop-at 2:" + model + " --validate --screenshot " +
                             (dir / "view.png"));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("loaded delft.json: " + std::to_string(objects) + " objects"), std::string::npos)
        << v.output;
    EXPECT_NE(v.output.find(": 5 frames in"), std::string::npos) << v.output;
    const std::string shape = " --width 320 --height 200 --msaa 4 --camera oblique --quiet --out ";
    ASSERT_EQ(capture("--model " + model + shape + (dir / "model.png")).exitCode, 0);
    ASSERT_EQ(capture(kCity + " --camera oblique --quiet --out " + (dir / "city.png")).exitCode, 0);
    const auto shot = vedute::image::readImage8(dir / "view.png");
    const Difference same = compare(shot, vedute::image::readImage8(dir / "model.png"));
    EXPECT_LE(same.worst, 2);
    EXPECT_LE(same.differing, 0.005);
    EXPECT_GT(compare(shot, vedute::image::readImage8(dir / "city.png")).differing, 0.05) << "still the city";
}

// A broken file dropped (with a second one, ignored) prints its one-line
// error naming it, shows it in the window (the load window's rectangle is
// the only change over the capture's image: the city kept), and the run
// goes on to exit 0. A broken model on the command line: the same, over
// the empty placeholder, but the exit code is 1 (bad input).
TEST(ViewerLoading, ABrokenDroppedFileLeavesTheSceneAndSaysWhy) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const std::string broken = dir / "broken.glb";
    std::ofstream(broken, std::ios::binary) << "glTF but not really";
    const CliResult v = view(kWide + " --frames 5 --drop-at 2:" + broken + ",2:" + (dir / "other.json") +
                             " --validate --screenshot-ui --screenshot " + (dir / "view.png"));
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("2 files dropped: loading the first, " + broken + "; the other 1 ignored"),
              std::string::npos) << v.output;
    const size_t line = v.output.find("vedute-view: " + broken + ": ");
    ASSERT_NE(line, std::string::npos) << v.output;
    const std::string error = v.output.substr(line + 13, v.output.find('\n', line) - line - 13);
    EXPECT_NE(v.output.find("load error at"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("(pixels): " + error + "\n"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find(": 5 frames in"), std::string::npos) << v.output;
    const auto rect = printedRect(v.output, "load error");
    ASSERT_TRUE(rect) << v.output;
    ASSERT_EQ(capture(kWide + " --quiet --out " + (dir / "capture.png")).exitCode, 0);
    const Split s = split(vedute::image::readImage8(dir / "view.png"), vedute::image::readImage8(dir / "capture.png"),
                          *rect);
    EXPECT_GT(s.inside, s.insidePixels / 4) << "the error box is drawn";
    EXPECT_EQ(s.outside, 0u) << "the city is kept";

    const CliResult cli = view("--model " + broken + " --width 320 --height 200 --frames 3 --validate");
    ASSERT_EQ(cli.exitCode, 1) << "bad input on the command line\n" << cli.output;
    EXPECT_NE(cli.output.find("vedute-view: " + error + "\n"), std::string::npos) << cli.output;
    EXPECT_NE(cli.output.find(": 3 frames in"), std::string::npos) << cli.output;
}

// HiDPI on X11: a display whose Xft.dpi is 192 has a content scale of 2
// (the framebuffer stays the window's size), so the UI is drawn twice as
// large: the statistics overlay (its rows fixed, their text not) twice as
// tall and twice as far from the corner, within 2 %; --ui-scale 1 draws it
// as on a plain display. (-noreset: Xvfb would forget the property when
// xprop disconnects.)
TEST(Viewer, AHighDpiDisplayScalesTheUi) {
    REQUIRE_DISPLAY();
    if (std::system("command -v xprop >/dev/null 2>&1") != 0) {
        if (underCi()) FAIL() << "xprop is missing (x11-utils, scripts/install-deps.sh); CI=true needs it";
        GTEST_SKIP() << "no xprop (install x11-utils) to set the display's Xft.dpi";
    }
    const std::string run = std::string(VEDUTE_VIEW_EXE) + " --buildings 50 --width 900 --height 1000 --frames 2 --stats";
    const auto onDpi = [&](const std::string& dpi, const std::string& args) {
        return underXvfb("xvfb-run -a -s '-noreset -screen 0 1920x1080x24' sh -c 'xprop -root -f RESOURCE_MANAGER "
                          "8s -set RESOURCE_MANAGER \"Xft.dpi: " + dpi + "\" && " + run + " " + args + "'");
    };
    const CliResult plain = onDpi("96", ""), high = onDpi("192", ""), asked = onDpi("192", "--ui-scale 1");
    for (const CliResult* r : {&plain, &high, &asked}) ASSERT_EQ(r->exitCode, 0) << r->output;
    EXPECT_EQ(plain.output.find("UI scale"), std::string::npos) << plain.output;
    EXPECT_NE(high.output.find("UI scale 2.0"), std::string::npos) << high.output;
    const auto a = printedRect(plain.output, "statistics"), b = printedRect(high.output, "statistics"),
               c = printedRect(asked.output, "statistics");
    ASSERT_TRUE(a && b && c) << plain.output << high.output << asked.output;
    const float tall = a->w - a->y;
    EXPECT_NEAR((b->w - b->y) / tall, 2.0f, 0.04f) << plain.output << high.output;
    EXPECT_NEAR(b->y / a->y, 2.0f, 0.04f);
    EXPECT_NEAR(c->w - c->y, tall, 1.0f) << asked.output;
    const CliResult bad = viewWithoutDisplay("--ui-scale 0.2");
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    EXPECT_NE(bad.output.find("--ui-scale"), std::string::npos) << bad.output;
}

#ifdef VEDUTE_X11_WINDOW_STATE_EXE
// Minimised, the viewer sleeps in glfwWaitEvents (no frame drawn, no busy
// loop) until it is restored, then draws on. Xvfb has no window manager:
// x11_window_state plays its part (WM_STATE Iconic for 1.5 s, then Normal).
TEST(Viewer, MinimisedItSleepsUntilRestored) {
    REQUIRE_DISPLAY();
    // Minimised once the city is in (the frame loop runs: a busy start-up
    // on a loaded machine would otherwise see the state late), for 1.5 s.
    vedute::test::TempDir dir("vedute_view_");
    const std::string state = VEDUTE_X11_WINDOW_STATE_EXE, log = dir / "view.log";
    const std::string script =
        std::string(VEDUTE_VIEW_EXE) + " --buildings 50 --width 320 --height 200 --frames 100 > " + log +
        " 2>&1 & for i in $(seq 400); do grep -q \"loaded 50\" " + log + " && break; sleep 0.05; done; " + state +
        " Vedute iconic && sleep 1.5 && " + state + " Vedute normal; wait $!; status=$?; cat " + log + "; exit $status";
    const CliResult r = underXvfb(kXvfb + "sh -c '" + script + "'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const size_t at = r.output.find("vedute-view: minimised for ");
    ASSERT_NE(at, std::string::npos) << r.output;
    const double seconds = std::atof(r.output.c_str() + at + 27);
    EXPECT_GE(seconds, 1.0) << r.output;
    EXPECT_LT(seconds, 10.0) << r.output;
    EXPECT_NE(r.output.find(": 100 frames in"), std::string::npos) << "it draws on once restored\n" << r.output;
}
#endif

// A pan drag (right button) keeps the point under the cursor under it: the
// object picked at the press's pixel before the drag is the one picked at
// the release's pixel after it (damping settled), and without the drag
// another object is there. The pivot is the pick pass's exact point.
TEST(Viewer, APanDragKeepsThePointUnderTheCursor) {
    REQUIRE_DISPLAY();
    const std::string run = "--buildings 200 --width 640 --height 400 --frames 30 --click-at 3:300:220,25:420:260";
    const auto picked = [](const std::string& out, const std::string& pixel) -> std::optional<std::string> {
        const size_t at = out.find("picked pixel " + pixel + ": ");
        if (at == std::string::npos) return std::nullopt;
        const size_t from = at + 15 + pixel.size();
        return out.substr(from, out.find(' ', out.find(' ', from) + 1) - from);  // "object N" or "nothing (ground"
    };
    const CliResult panned = view(run + " --pan-at 6:300:220:420:260 --validate"), still = view(run + " --validate");
    ASSERT_EQ(panned.exitCode, 0) << panned.output;
    ASSERT_EQ(still.exitCode, 0) << still.output;
    const auto before = picked(panned.output, "300,220"), after = picked(panned.output, "420,260"),
               unpanned = picked(still.output, "420,260");
    ASSERT_TRUE(before && after && unpanned) << panned.output << still.output;
    ASSERT_EQ(before->rfind("object ", 0), 0u) << "the press is on a building: " << *before;
    EXPECT_EQ(*after, *before) << panned.output;
    EXPECT_NE(*unpanned, *before) << "without the pan another object is there\n" << still.output;
    EXPECT_EQ(panned.output.find("validation"), std::string::npos) << panned.output;
    const CliResult bad = viewWithoutDisplay("--pan-at 3:1:2:3");
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    EXPECT_NE(bad.output.find("--pan-at"), std::string::npos) << bad.output;
}

// Closing the window while a load runs abandons it (at its next progress
// report) and waits for its thread: the run ends, exit 0.
TEST(ViewerLoading, ClosingDuringALoadCancelsIt) {
    REQUIRE_DISPLAY();
    const CliResult v = view("--buildings 200000 --width 320 --height 200 --drawn-frames 3 --validate");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_NE(v.output.find("cancelled the load of 200000 buildings"), std::string::npos) << v.output;
    EXPECT_EQ(v.output.find("loaded 200000"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find(": 0 frames in"), std::string::npos) << v.output;
}

TEST(ViewerLoading, DropOptionsAreCheckedAndListed) {
    for (const char* args : {"--drop-at 3", "--drop-at 5:a.json,4:b.json", "--drop-at 3:", "--drawn-frames -1"}) {
        const CliResult r = viewWithoutDisplay(args);
        EXPECT_EQ(r.exitCode, 1) << args << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << ": " << r.output;
    }
    const CliResult help = viewWithoutDisplay("--help");
    for (const char* s : {"--drop-at", "--drawn-frames", "dropped onto the window"})
        EXPECT_NE(help.output.find(s), std::string::npos) << s;
}

// The loader alone (no window): a city loads on its thread with the same
// scene as cli::loadScene, a broken file ends in its one line, a cancel
// ends a long load and leaves the loader free for the next.
std::optional<vedute::view::LoadResult> waitFor(vedute::view::SceneLoader& loader) {
    while (loader.busy()) {
        if (auto r = loader.take()) return r;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
}

TEST(SceneLoader, LoadsOnItsThreadAndSaysWhyNot) {
    // The upload runs on the loading thread too, against the tests' own context.
    std::atomic<bool> uploadedElsewhere{false};
    const std::thread::id self = std::this_thread::get_id();
    vedute::view::SceneLoader loader("test", true, [&](const vedute::cli::LoadedScene& s) {
        uploadedElsewhere = std::this_thread::get_id() != self;
        return std::shared_ptr<vedute::render::SceneBuffers>(vedute::cli::makeSceneBuffers(vedute::test::gpu(), s.mesh, {{}}));
    });
    vedute::cli::CityOptions city;
    city.buildings = 200;
    city.seed = 9;
    loader.start({city, vedute::view::requestName(city)});
    ASSERT_TRUE(loader.busy());
    ASSERT_TRUE(loader.status());
    EXPECT_EQ(loader.status()->name, "200 buildings (seed 9)");
    const auto r = waitFor(loader);
    ASSERT_TRUE(r && r->scene) << (r ? r->error : "nothing");
    const vedute::cli::LoadedScene direct = vedute::cli::loadScene(city, "test", true);
    EXPECT_EQ(r->scene->objects, 200u);
    EXPECT_EQ(r->scene->mesh.indices, direct.mesh.indices);
    EXPECT_EQ(r->boxes.size(), vedute::render::objectBoxes(direct.mesh).size());
    ASSERT_TRUE(r->buffers);
    EXPECT_EQ(r->buffers->indexCount(), direct.mesh.indices.size());
    EXPECT_TRUE(uploadedElsewhere) << "the upload ran on the loading thread";
    EXPECT_FALSE(loader.busy());

    vedute::test::TempDir dir("vedute_loader_");
    std::ofstream(dir / "bad.json") << "{ not json";
    city.model = dir / "bad.json";
    loader.start({city, vedute::view::requestName(city)});
    const auto bad = waitFor(loader);
    ASSERT_TRUE(bad);
    EXPECT_FALSE(bad->scene);
    EXPECT_EQ(bad->error.rfind(dir / "bad.json" + ": malformed JSON", 0), 0u) << bad->error;
    EXPECT_EQ(bad->error.find('\n'), std::string::npos);

    city.model.clear();
    city.buildings = 300000;
    loader.start({city, "big"});
    EXPECT_TRUE(loader.cancel());
    EXPECT_FALSE(loader.busy());
    EXPECT_FALSE(loader.cancel());  // nothing runs
    EXPECT_THROW(vedute::view::checkModelReadable(dir / "missing.glb"), vedute::Error);
    EXPECT_NO_THROW(vedute::view::checkModelReadable(dir / "bad.json"));
}

}  // namespace

namespace {

// An earth-centred GLB (issue 15): the viewer says where it placed it, once,
// and the selection window of its objects says so too.
TEST(Viewer, SaysWhereItPlacedAnEarthCentredModel) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_");
    const std::string file = dir / "delft.glb";
    std::ofstream(file, std::ios::binary) << geo_test::cityGlb(geo_test::Placement::Rtc, 52.011577, 4.357068, 0.0);
    const CliResult v = view("--model " + file + " --width 160 --height 100 --frames 2 --validate");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    const std::string placed = "vedute-view: " + file + ": placed upright: east-north-up at 52.01158 N, 4.35707 E, 0.0 m (WGS84)\n";
    const size_t at = v.output.find(placed);
    EXPECT_NE(at, std::string::npos) << v.output;
    EXPECT_EQ(v.output.find("placed upright", at + placed.size()), std::string::npos) << "once: " << v.output;

    vedute::cli::CityOptions o;
    o.model = file;
    const vedute::cli::LoadedScene scene = vedute::cli::loadScene(o, "test", true);
    ASSERT_TRUE(scene.geoFrame.geocentric);
    const vedute::ui::ObjectInfo info = vedute::view::describeObject(scene, 0);
    const auto placedRow = std::find_if(info.rows.begin(), info.rows.end(), [](const auto& r) { return r.first == "placed"; });
    ASSERT_NE(placedRow, info.rows.end());
    EXPECT_EQ(placedRow->second, scene.geoFrame.describe());
}

// --stream (issue 15): the viewer streams a tileset's tiles frame by frame
// and says when the view is in.
TEST(Viewer, StreamsATileset) {
    REQUIRE_DISPLAY();
    vedute::test::TempDir dir("vedute_view_stream_");
    const CliResult made = runCommand(std::string(VEDUTE_CITYGEN_EXE) + " --buildings 2000 --quiet --tileset " +
                                      dir / "t/tileset.json");
    ASSERT_EQ(made.exitCode, 0) << made.output;
    const CliResult v = view("--model " + dir / "t/tileset.json" + " --stream --gpu-budget 64 --width 320 --height 200 "
                             "--frames 60 --click-at 50:160:100 --validate --screenshot " + dir / "shot.png");
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_NE(v.output.find("vedute-view: streaming "), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("vedute-view: streamed the view: "), std::string::npos) << v.output;
    // A click names the streamed object as its tile's file does.
    EXPECT_NE(v.output.find("picked pixel 160,100: object "), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("  tile: /root"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("  id: "), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("  class: "), std::string::npos) << v.output;
    const vedute::image::Image8 shot = vedute::image::readImage8(dir / "shot.png");
    size_t sky = 0;
    for (size_t i = 0; i + 2 < shot.rgb.size(); i += 3) sky += shot.rgb[i] == shot.rgb[0] && shot.rgb[i + 1] == shot.rgb[1];
    EXPECT_LT(sky, shot.rgb.size() / 3 * 9 / 10) << "the city is drawn, not only the background";
}

}  // namespace
