// Camera path files: strict parsing with one-line errors naming the file and
// the key, writing and reading back, and the camera between keyframes.
#include "render/camera_path.hpp"

#include "render/camera_path_file.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using namespace vedute;

const char* kValid = R"({"vedute_camera_path": 1, "keyframes": [
  {"time": 0, "position": [0, -100, 50], "target": [0, 0, 0], "fov": 40},
  {"time": 2, "position": [100, -100, 50], "target": [10, 0, 0], "fov": 60},
  {"time": 4, "position": [200, -100, 50], "target": [20, 0, 0], "fov": 60}]})";

std::string errorOf(const std::string& json) {
    return test::errorOf([&] { render::parseCameraPath(json, "fly.json"); });
}

// A path of one or two keyframes around a varying keyframe 1.
std::string withKeyframe(const std::string& k) {
    return R"({"vedute_camera_path": 1, "keyframes": [{"time": 0, "position": [0, 0, 10], "target": [1, 0, 0], "fov": 30}, )" + k +
           "]}";
}

void expectNear(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-3f);
    EXPECT_NEAR(a.y, b.y, 1e-3f);
    EXPECT_NEAR(a.z, b.z, 1e-3f);
}

TEST(CameraPath, ValidFileParses) {
    render::CameraPath p = render::parseCameraPath(kValid, "fly.json");
    ASSERT_EQ(p.keyframes.size(), 3u);
    EXPECT_EQ(p.interpolation, render::PathInterpolation::Linear);
    EXPECT_DOUBLE_EQ(p.start(), 0.0);
    EXPECT_DOUBLE_EQ(p.end(), 4.0);
    EXPECT_FLOAT_EQ(p.keyframes[1].fovYDeg, 60.0f);
    expectNear(p.keyframes[1].position, {100, -100, 50});
    EXPECT_FALSE(p.keyframes[0].orthoHeight.has_value());
    render::CameraPath o = render::parseCameraPath(
        R"({"vedute_camera_path": 1, "interpolation": "catmull_rom", "description": "plan",
            "keyframes": [{"time": 1.5, "position": [0, 0, 500], "target": [0, 1, 0], "ortho_height": 300}]})",
        "plan.json");
    EXPECT_EQ(o.interpolation, render::PathInterpolation::CatmullRom);
    ASSERT_TRUE(o.keyframes[0].orthoHeight.has_value());
    EXPECT_FLOAT_EQ(*o.keyframes[0].orthoHeight, 300.0f);
}

TEST(CameraPath, EachInvalidCaseNamesTheFileAndKey) {
    struct Case {
        std::string json, message;
    };
    const Case cases[] = {
        {"{\"vedute_camera_path\": 1, ", "fly.json: malformed JSON"},
        {"[1]", "fly.json: /: expected an object"},
        {R"({"keyframes": []})", "fly.json: /vedute_camera_path: missing"},
        {R"({"vedute_camera_path": 2, "keyframes": []})", "fly.json: /vedute_camera_path: unsupported version 2"},
        {R"({"vedute_camera_path": 1, "keyframe": []})", "fly.json: /keyframe: unknown key"},
        {R"({"vedute_camera_path": 1})", "fly.json: /keyframes: missing"},
        {R"({"vedute_camera_path": 1, "keyframes": {}})", "fly.json: /keyframes: expected an array"},
        {R"({"vedute_camera_path": 1, "keyframes": []})", "fly.json: /keyframes: needs at least one keyframe"},
        {R"({"vedute_camera_path": 1, "interpolation": "cubic", "keyframes": []})", "fly.json: /interpolation: must be"},
        {withKeyframe("3"), "fly.json: /keyframes/1: expected an object"},
        {withKeyframe(R"({"position": [0, 0, 0], "target": [1, 0, 0], "fov": 30})"), "fly.json: /keyframes/1/time: missing"},
        {withKeyframe(R"({"time": 0, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 30})"),
         "fly.json: /keyframes/1/time: must be greater than the previous keyframe's"},
        {withKeyframe(R"({"time": "1", "position": [0, 0, 0], "target": [1, 0, 0], "fov": 30})"),
         "fly.json: /keyframes/1/time: expected a number"},
        {withKeyframe(R"({"time": 1, "target": [1, 0, 0], "fov": 30})"), "fly.json: /keyframes/1/position: missing"},
        {withKeyframe(R"({"time": 1, "position": [0, 0], "target": [1, 0, 0], "fov": 30})"),
         "fly.json: /keyframes/1/position: expected [x, y, z]"},
        {withKeyframe(R"({"time": 1, "position": [0, "a", 0], "target": [1, 0, 0], "fov": 30})"),
         "fly.json: /keyframes/1/position/1: expected a number"},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "fov": 30})"), "fly.json: /keyframes/1/target: missing"},
        {withKeyframe(R"({"time": 1, "position": [1, 0, 0], "target": [1, 0, 0], "fov": 30})"),
         "fly.json: /keyframes/1/target: must differ from position"},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 180})"),
         "fly.json: /keyframes/1/fov: must be between 0 and 180, exclusive (got 180)"},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 0})"),
         "fly.json: /keyframes/1/fov: must be between 0 and 180"},
        // In range as doubles, not as the floats kept (a 180 degree projection;
        // a height the writer writes as 1e8): fuzz_camera_path's checks catch both.
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 179.999999999})"),
         "fly.json: /keyframes/1/fov: must be between 0 and 180, exclusive"},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 1e-50})"),
         "fly.json: /keyframes/1/fov: must be between 0 and 180, exclusive"},
        // Keyframes 1e-300 s apart made NaN cameras (fuzz_camera_path checks for them).
        {withKeyframe(R"({"time": 1e-300, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 30})"),
         "fly.json: /keyframes/1/time: must be at least 1e-06 s after the previous keyframe's"},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0]})"),
         "fly.json: /keyframes/1: missing \"fov\""},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 30, "ortho_height": 5})"),
         "fly.json: /keyframes/1: give \"fov\""},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "ortho_height": 5})"),
         "fly.json: /keyframes/1/ortho_height: every keyframe must use the same projection"},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "ortho_height": -5})"),
         "fly.json: /keyframes/1/ortho_height: must be between 0"},
        {R"({"vedute_camera_path": 1, "keyframes": [{"time": 0, "position": [0, 0, 9], "target": [0, 1, 0],
             "ortho_height": 99999999.9}]})",
         "fly.json: /keyframes/0/ortho_height: must be between 0 and 1e+08"},
        {withKeyframe(R"({"time": 1, "position": [0, 0, 0], "target": [1, 0, 0], "fov": 30, "roll": 3})"),
         "fly.json: /keyframes/1/roll: unknown key"},
    };
    for (const Case& c : cases) {
        std::string e = errorOf(c.json);
        EXPECT_EQ(e.rfind(c.message, 0), 0u) << "json: " << c.json << "\nerror: " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

TEST(CameraPath, LinearInterpolationHitsKeyframesAndMidpoints) {
    render::CameraPath p = render::parseCameraPath(kValid, "fly.json");
    for (const auto& k : p.keyframes) {
        render::Camera c = render::cameraAt(p, k.time);
        expectNear(c.eye, k.position);
        expectNear(c.target, k.target);
        EXPECT_FLOAT_EQ(c.fovYDeg, k.fovYDeg);
        EXPECT_FALSE(c.orthographic);
    }
    render::Camera mid = render::cameraAt(p, 1.0);
    expectNear(mid.eye, {50, -100, 50});
    expectNear(mid.target, {5, 0, 0});
    EXPECT_FLOAT_EQ(mid.fovYDeg, 50.0f);
    // Clamped outside the path.
    expectNear(render::cameraAt(p, -3.0).eye, p.keyframes.front().position);
    expectNear(render::cameraAt(p, 99.0).eye, p.keyframes.back().position);
}

TEST(CameraPath, CatmullRomPassesThroughKeyframesAndIsLinearOnEvenLines) {
    render::CameraPath p = render::parseCameraPath(kValid, "fly.json");
    p.interpolation = render::PathInterpolation::CatmullRom;
    for (const auto& k : p.keyframes) expectNear(render::cameraAt(p, k.time).eye, k.position);
    // Evenly timed collinear keyframes: the cubic is the line.
    expectNear(render::cameraAt(p, 1.0).eye, {50, -100, 50});
    expectNear(render::cameraAt(p, 3.0).target, {15, 0, 0});
    // A bend: the curve leaves the straight chord between the keyframes.
    p.keyframes[2].position = {100, 0, 50};
    glm::vec3 e = render::cameraAt(p, 1.0).eye;
    EXPECT_GT(std::abs(e.y + 100.0f) + std::abs(e.x - 50.0f), 1.0f);
}

TEST(CameraPath, OrthographicHeightIsInterpolated) {
    render::CameraPath p = render::parseCameraPath(
        R"({"vedute_camera_path": 1, "keyframes": [
            {"time": 0, "position": [0, 0, 500], "target": [0, 1, 0], "ortho_height": 100},
            {"time": 1, "position": [0, 0, 500], "target": [0, 1, 0], "ortho_height": 300}]})",
        "plan.json");
    render::Camera c = render::cameraAt(p, 0.5);
    EXPECT_TRUE(c.orthographic);
    EXPECT_FLOAT_EQ(c.orthoHeight, 200.0f);
}

TEST(CameraPath, EvenSamplesCoverTheWholePath) {
    render::CameraPath p = render::parseCameraPath(kValid, "fly.json");
    EXPECT_DOUBLE_EQ(render::pathSampleTime(p, 0, 5), 0.0);
    EXPECT_DOUBLE_EQ(render::pathSampleTime(p, 2, 5), 2.0);
    EXPECT_DOUBLE_EQ(render::pathSampleTime(p, 4, 5), 4.0);
    EXPECT_DOUBLE_EQ(render::pathSampleTime(p, 0, 1), 0.0);
}

// What the reader accepts at its limits gives finite cameras everywhere and
// writes back to the same keyframes (the fuzz target's checks).
TEST(CameraPath, PathsAtTheLimitsStayFiniteAndWriteBack) {
    const render::CameraPath p = render::parseCameraPath(
        R"({"vedute_camera_path": 1, "interpolation": "catmull_rom", "keyframes": [
            {"time": -1e9, "position": [-1e8, -1e8, 1e8], "target": [1e8, 1e8, -1e8], "fov": 179.9999},
            {"time": -999999999.99999, "position": [1e8, 1e8, -1e8], "target": [-1e8, 0, 0], "fov": 1e-6},
            {"time": 1e9, "position": [0, 0, 0], "target": [0, 0, 1], "fov": 90}]})",
        "edge.json");
    for (double t : {-1e9, -999999999.999995, 0.0, 1e9}) {
        const render::Camera cam = render::cameraAt(p, t);
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(std::isfinite(cam.eye[i])) << "t = " << t;
            EXPECT_TRUE(std::isfinite(cam.target[i])) << "t = " << t;
        }
        EXPECT_GT(cam.fovYDeg, 0.0f);
        EXPECT_LT(cam.fovYDeg, 180.0f);
    }
    const render::CameraPath q = render::parseCameraPath(render::cameraPathJson(p), "edge.json (written)");
    ASSERT_EQ(q.keyframes.size(), p.keyframes.size());
    for (size_t i = 0; i < p.keyframes.size(); ++i) {
        EXPECT_EQ(q.keyframes[i].time, p.keyframes[i].time);
        EXPECT_EQ(q.keyframes[i].position, p.keyframes[i].position);
        EXPECT_EQ(q.keyframes[i].target, p.keyframes[i].target);
        EXPECT_EQ(q.keyframes[i].fovYDeg, p.keyframes[i].fovYDeg);
    }
}

TEST(CameraPath, WrittenFilesReadBackEqual) {
    namespace fs = std::filesystem;
    fs::path f = fs::temp_directory_path() / ("vedute_camera_path_" + std::to_string(::getpid()) + ".json");
    render::CameraPath p = render::parseCameraPath(kValid, "fly.json");
    p.interpolation = render::PathInterpolation::CatmullRom;
    render::writeCameraPath(f.string(), p);
    render::CameraPath q = render::loadCameraPath(f.string());
    fs::remove(f);
    ASSERT_EQ(q.keyframes.size(), p.keyframes.size());
    EXPECT_EQ(q.interpolation, p.interpolation);
    for (size_t i = 0; i < p.keyframes.size(); ++i) {
        EXPECT_DOUBLE_EQ(q.keyframes[i].time, p.keyframes[i].time);
        expectNear(q.keyframes[i].position, p.keyframes[i].position);
        expectNear(q.keyframes[i].target, p.keyframes[i].target);
        EXPECT_FLOAT_EQ(q.keyframes[i].fovYDeg, p.keyframes[i].fovYDeg);
    }
    std::string e = test::errorOf([&] { render::loadCameraPath(f.string()); });
    EXPECT_EQ(e.rfind(f.string() + ": cannot read camera path", 0), 0u) << e;
}

}  // namespace
