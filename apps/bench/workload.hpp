// vedute-bench's camera workloads: a bird's-eye orbit, a street-level
// fly-through, or a camera path file sampled evenly over the timed frames.
#pragma once

#include "render/camera.hpp"
#include "render/camera_path.hpp"

#include <optional>
#include <string>

namespace vedute::bench {

enum class Workload { Orbit, Street, Path };
// Throws vedute::Error naming --workload for anything else.
Workload parseWorkload(const std::string& s);
const char* workloadName(Workload w);

// The camera of timed frame k of n (warm-up frames use k = 0), clip planes
// fitted to the framing.
//   orbit  — the bird's-eye preset turned about the scene's vertical axis, one turn over the run;
//   street — the street preset moved 150 m along its street over the run;
//   path   — the path at evenly spaced times, first and last keyframe included.
render::Camera workloadCamera(Workload w, const render::Framing& f, float aspect, int k, int n,
                              const render::CameraPath* path);

}  // namespace vedute::bench
