// Camera path files (README "Camera path files"): strict reading, errors
// naming the file and the JSON pointer ("fly.json: /keyframes/2/fov: must be
// between 0 and 180, exclusive (got 190)"), and writing (what a viewer
// records).
//
//   {"vedute_camera_path": 1,
//    "interpolation": "linear",            optional: "linear" or "catmull_rom"
//    "description": "...",                 optional
//    "keyframes": [
//      {"time": 0.0, "position": [x, y, z], "target": [x, y, z], "fov": 45},
//      ...]}
//
// At least one keyframe; times finite and strictly increasing (seconds),
// at least 1e-6 s apart; positions and targets in metres (Z up, X east, Y
// north), each target different from its position; "fov" the vertical field
// of view in degrees, in (0, 180); or, instead of "fov", "ortho_height"
// (metres visible vertically, > 0) for an orthographic camera, the same kind
// on every keyframe. Ranges hold for the float values kept.
#pragma once

#include "render/camera_path.hpp"

#include <string>

namespace vedute::render {

render::CameraPath parseCameraPath(const std::string& json, const std::string& origin);
render::CameraPath loadCameraPath(const std::string& path);
std::string cameraPathJson(const render::CameraPath& path);
// Written to a temporary file and renamed; throws vedute::Error (kExitOutput).
void writeCameraPath(const std::string& file, const render::CameraPath& path);

}  // namespace vedute::render
