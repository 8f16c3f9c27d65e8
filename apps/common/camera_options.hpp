// The camera group of options (--camera, --eye, --target, --fov, --ortho,
// --ortho-height) and the camera they make for a scene's framing: the rules
// live here, not in an app's main.
#pragma once

#include "common/cli.hpp"

#include "render/camera.hpp"

#include <glm/vec3.hpp>

#include <optional>

namespace vedute::cli {

struct CameraOptions {
    render::CameraPreset preset = render::CameraPreset::Birdseye;
    std::optional<glm::vec3> eye, target;  // target only with eye
    std::optional<float> fovDeg, orthoHeight;
    bool orthographic = false;             // only with eye (the top preset is always orthographic)
};
void addCameraOptions(Parser& p);
// Throws vedute::Error for an unknown preset, --target or --ortho without
// --eye, bad numbers, or --eye equal to --target.
CameraOptions readCameraOptions(const Parser& p);

// The preset camera framing f; with --eye instead an explicit camera looking
// at --target (default: the framing's centre on the ground), 35 degrees,
// orthographic height 0.6 of the framing's diagonal, clip planes fitted to
// f. --fov and --ortho-height override either. Throws vedute::Error when
// --eye is the framing's centre and no --target was given.
render::Camera makeCamera(const CameraOptions& o, const render::Framing& f, float aspect);

// "explicit" with --eye, else the preset's name.
const char* cameraName(const CameraOptions& o);

}  // namespace vedute::cli
