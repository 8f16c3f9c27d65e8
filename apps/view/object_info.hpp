// What the viewer's selection window shows of a picked object: its index
// and what the scene keeps of it. A synthetic building: height, floors,
// storey height, roof style and pitch, patch, landmark; a patch's trees or
// generalized stand-in: which patch; a loaded model's object: its name (the
// glTF node or mesh name, the CityJSON CityObject id, the OSM way or
// relation id) and the model's format. Models keep no other attributes per
// object (CityJSON attributes, glTF feature ids and properties, OSM tags are
// not carried into the mesh).
#pragma once

#include "common/scene_source.hpp"
#include "ui/object_window.hpp"

#include <cstdint>

namespace vedute::view {

ui::ObjectInfo describeObject(const cli::LoadedScene& scene, uint32_t object);

}  // namespace vedute::view
