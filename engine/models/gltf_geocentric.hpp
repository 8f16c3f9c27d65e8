// Earth-centred glTF models placed upright (issue 15). A GLB whose node
// transforms or CESIUM_RTC put it about one Earth radius from the origin
// (PLATEAU, 3D Tiles content) is in ECEF coordinates: taken as it is, it
// stands tilted by its latitude. Its instances are then re-placed, in
// double, in the east-north-up frame at the foot of the model (the centre
// of its footprint, the bottom of its bounds), so buildings stand upright on
// level ground and the float positions written later are relative to a
// nearby origin. Internal to engine/models.
#pragma once

#include "models/geo_frame.hpp"
#include "models/gltf_meshes.hpp"
#include "models/gltf_scene.hpp"
#include "models/model.hpp"

#include <vector>

namespace vedute::models::gltf {

// When the centre of the instances' bounds (in the Z-up output frame, node
// transforms and RTC applied) looks geocentric and the caller gave no up
// axis (LoadOptions::zUp, LoadOptions::up: the user knows better), every
// instance's transform is followed by the frame's ecefToLocal, and the frame
// is returned; else the instances are left alone and the frame returned is
// not geocentric.
GeoFrame placeGeocentric(const LoadOptions& opts, Meshes& meshes, std::vector<Instance>& inst);

}  // namespace vedute::models::gltf
