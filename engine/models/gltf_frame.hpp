// The output frame of a glTF file. glTF is Y-up, so (x, y, z) becomes
// (x, -z, y) unless LoadOptions::zUp says the file is Z-up already. With zUp
// unset the file is taken as Y-up (the spec) unless its asset says
// otherwise: asset.extras.upAxis (or "up_axis", "up") equal to "Z", or a
// generator known to write Z-up coordinates (TU Delft's CityJSON2glTF); that
// guess is reported as a warning. A root-level CESIUM_RTC centre is added
// after the conversion (it is given in the Z-up 3D Tiles frame).
// LoadOptions::up (a vector), when zUp is unset, replaces all that: the
// shortest rotation taking it to +Z.
// Internal to engine/models.
#pragma once

#include "models/gltf_common.hpp"
#include "models/model.hpp"

#include <tiny_gltf.h>

#include <glm/mat4x4.hpp>

#include <string>
#include <vector>

namespace vedute::models::gltf {

// File coordinates to the Z-up output frame, RTC centre applied.
glm::dmat4 outputFrame(const Ctx& c, const tinygltf::Model& m, const LoadOptions& opts,
                       std::vector<std::string>& warnings);

}  // namespace vedute::models::gltf
