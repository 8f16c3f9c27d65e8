// vedute-bench's camera workloads: a bird's-eye orbit, a street-level
// fly-through, or a camera path file sampled evenly over the timed frames;
// and the soak's endless orbit.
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

// The soak's camera at frame k: the bird's-eye preset turned one turn every
// 360 frames while its height swings between half and one and a half times
// the preset's over 250 frames, so it never stops moving however long the run.
render::Camera soakCamera(const render::Framing& f, float aspect, uint64_t k);

}  // namespace vedute::bench
