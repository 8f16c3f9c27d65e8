// The objects read from a CityJSON file as one CityMesh: positions
// recentred around the local origin (the centre of the bounding box in x/y,
// its lowest z) in double, feature edges per object, refined by surface
// classes where the object has them; the warnings from the counts.
// Internal to engine/models.
#pragma once

#include "models/cityjson_common.hpp"
#include "models/model.hpp"

#include <vector>

namespace vedute::models::cityjson {

// Fails ("no surfaces to draw") when the objects have no triangles.
LoadedModel buildModel(const Ctx& c, const std::vector<ObjectMesh>& meshes, const Counts& counts,
                       const LoadOptions& opts);

}  // namespace vedute::models::cityjson
