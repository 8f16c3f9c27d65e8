#include "common/camera_options.hpp"

#include "core/error.hpp"

#include <glm/geometric.hpp>

#include <string>

namespace vedute::cli {

void addCameraOptions(Parser& p) {
    p.option("camera", "PRESET", "birdseye", std::string("camera preset: ") + render::kCameraPresetNames);
    p.option("eye", "X,Y,Z", "", "explicit eye position in metres (overrides the preset)");
    p.option("target", "X,Y,Z", "", "explicit look-at point (with --eye; default: the city centre)");
    p.option("fov", "DEG", "", "vertical field of view, 1..170 (default: the preset's)");
    p.flag("ortho", "orthographic projection (with --eye; the top preset is always orthographic)");
    p.option("ortho-height", "M", "", "world metres visible vertically in orthographic views (default: fit)");
}

CameraOptions readCameraOptions(const Parser& p) {
    CameraOptions o;
    const auto preset = render::parseCameraPreset(p.str("camera"));
    if (!preset)
        throw Error("--camera: unknown preset '" + p.str("camera") + "' (use " + render::kCameraPresetNames + ")");
    o.preset = *preset;
    if (p.given("target") && !p.given("eye")) throw Error("--target: needs --eye as well");
    if (p.isSet("ortho") && !p.given("eye")) throw Error("--ortho: needs --eye (or use --camera top)");
    if (p.given("eye")) o.eye = p.vec3("eye");
    if (p.given("target")) o.target = p.vec3("target");
    if (p.given("fov")) o.fovDeg = float(p.real("fov", 1.0, 170.0));
    if (p.given("ortho-height")) o.orthoHeight = float(p.real("ortho-height", 1e-3, 1e7));
    if (o.eye && o.target && glm::length(*o.target - *o.eye) < 1e-3f)
        throw Error("--eye/--target: must be different points");
    o.orthographic = p.isSet("ortho");
    return o;
}

namespace {
render::Camera explicitCamera(const CameraOptions& o, const render::Framing& f) {
    render::Camera cam;
    cam.eye = *o.eye;
    cam.target = o.target ? *o.target : (f.min + f.max) * 0.5f * glm::vec3(1, 1, 0);
    if (glm::length(cam.target - cam.eye) < 1e-3f)
        throw Error("--eye: must differ from the city centre (give --target)");
    cam.orthographic = o.orthographic;
    cam.orthoHeight = glm::length(f.max - f.min) * 0.6f;
    cam.fovYDeg = 35.0f;
    render::fitClipPlanes(cam, f);
    return cam;
}
}  // namespace

render::Camera makeCamera(const CameraOptions& o, const render::Framing& f, float aspect) {
    render::Camera cam = o.eye ? explicitCamera(o, f) : render::presetCamera(o.preset, f, aspect);
    if (o.fovDeg) cam.fovYDeg = *o.fovDeg;
    if (o.orthoHeight) cam.orthoHeight = *o.orthoHeight;
    return cam;
}

const char* cameraName(const CameraOptions& o) {
    return o.eye ? "explicit" : render::cameraPresetName(o.preset);
}

}  // namespace vedute::cli
