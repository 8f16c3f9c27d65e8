// Surface classes from CityJSON: object types, semantic surface types,
// geometry types that carry surfaces. Internal to engine/models.
#pragma once

#include "city/mesh.hpp"
#include "models/cityjson_common.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace vedute::models::cityjson {

bool isBuildingType(const std::string& t);
// The class of up-facing faces of a non-building object (nullopt: guess).
std::optional<city::SurfaceClass> landClass(const std::string& t);
// RoofSurface -> roof, WallSurface -> wall, Window -> window, Door -> door,
// GroundSurface -> ground.
std::optional<city::SurfaceClass> semanticClass(const std::string& t);
bool isSurfaceType(const std::string& t);
// A face's class: its semantics, else guessed from its normal, up faces of
// a non-building taking the object's `land` class.
city::SurfaceClass faceClass(glm::vec3 normal, std::optional<city::SurfaceClass> sem,
                             std::optional<city::SurfaceClass> land);

// An element of a (possibly null or short) semantics values array.
const Json* element(const Json* arr, size_t i);
// The class a semantics value (an index into surfaces) gives, if any.
std::optional<city::SurfaceClass> semantic(const Json* value, const Json* surfaces);

}  // namespace vedute::models::cityjson
