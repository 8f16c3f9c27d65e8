// What a CityObject's JSON says of it, kept as the object's attributes:
// its "type", its "parents" and "children" ids (comma separated), and every
// member of its "attributes" (strings as they are, other values as compact
// JSON text). Malformed ones (attributes not an object, ids not strings) are
// skipped and counted. Internal to engine/models.
#pragma once

#include "models/cityjson_common.hpp"
#include "models/object_attributes.hpp"

#include <cstddef>

namespace vedute::models::cityjson {

// Begins the next object of `out` with `obj`'s entries; returns how many
// malformed parts were skipped.
size_t appendAttributes(const Json& obj, ObjectAttributes& out);

// A JSON value as entry text: a string's characters, else compact JSON.
std::string valueText(const Json& v);

}  // namespace vedute::models::cityjson
