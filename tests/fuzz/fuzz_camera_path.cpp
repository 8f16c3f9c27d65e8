// Camera path files (--camera-path FILE): render::loadCameraPath on the
// input written as a .json file. Beyond not crashing: errors are one line
// naming the file; a path that loads gives finite cameras along its whole
// length, and what the writer makes of it reads back the same.
#include "fuzz_common.hpp"

#include "render/camera_path_file.hpp"

#include <algorithm>
#include <cmath>

namespace {

using namespace vedute;

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void checkCamera(const render::Camera& cam, double t) {
    const std::string at = " at t = " + std::to_string(t);
    if (!finite(cam.eye) || !finite(cam.target)) fuzz::fail("camera position or target not finite" + at);
    if (cam.orthographic ? !(cam.orthoHeight > 0.0f && std::isfinite(cam.orthoHeight))
                         : !(cam.fovYDeg > 0.0f && cam.fovYDeg < 180.0f))
        fuzz::fail("field of view or orthographic height out of range" + at);
}

// Every keyframe, the middle of every segment (the first 64) and evenly
// sampled times, as vedute-bench --workload path plays it.
void checkCameras(const render::CameraPath& p) {
    for (size_t i = 0; i < p.keyframes.size() && i < 64; ++i) {
        const double t = p.keyframes[i].time;
        checkCamera(render::cameraAt(p, t), t);
        if (i + 1 < p.keyframes.size()) {
            const double mid = t + 0.5 * (p.keyframes[i + 1].time - t);
            checkCamera(render::cameraAt(p, mid), mid);
        }
    }
    for (int k = 0; k < 16; ++k) {
        const double t = render::pathSampleTime(p, k, 16);
        checkCamera(render::cameraAt(p, t), t);
    }
}

bool sameKeyframe(const render::CameraKeyframe& a, const render::CameraKeyframe& b) {
    return a.time == b.time && a.position == b.position && a.target == b.target && a.fovYDeg == b.fovYDeg &&
           a.orthoHeight == b.orthoHeight;
}

void checkRoundTrip(const render::CameraPath& p, const std::string& file) {
    render::CameraPath again;
    try {
        again = render::parseCameraPath(render::cameraPathJson(p), file + " (written back)");
    } catch (const Error& e) {
        fuzz::fail(std::string("the written path does not read back: ") + e.what());
    }
    if (again.interpolation != p.interpolation || again.keyframes.size() != p.keyframes.size() ||
        !std::equal(p.keyframes.begin(), p.keyframes.end(), again.keyframes.begin(), sameKeyframe))
        fuzz::fail("the written path reads back different keyframes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > fuzz::kMaxInputBytes) return 0;
    const std::string file = fuzz::writeInput(data, size, ".json");
    try {
        const render::CameraPath p = render::loadCameraPath(file);
        checkCameras(p);
        checkRoundTrip(p, file);
    } catch (const Error& e) {
        fuzz::checkMessage(e, file);
    }
    return 0;
}
