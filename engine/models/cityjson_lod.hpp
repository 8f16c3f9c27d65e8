// Which level of detail of a CityObject is drawn (see cityjson_loader.cpp):
// by default the highest; with LoadOptions::lod = N the highest whose
// integer part is N, else the nearest lower, else the lowest above.
// Internal to engine/models.
#pragma once

#include "models/cityjson_common.hpp"

#include <vector>

namespace vedute::models::cityjson {

// LoD as a number; -1 when absent or unreadable.
double parseLod(const Json& g);
// A geometry's LoD; a GeometryInstance without one takes its template's.
double geometryLod(const Json& g, const Json& templates);
// The LoD to draw among `lods`; `want` < 0: the highest.
double chooseLod(const std::vector<double>& lods, int want);
// Whether a child of `obj` (in `all`, the CityObjects) has LoD >= 1 surfaces.
bool childHasSolidLod(const Json& obj, const Json& all, const Json& templates);

}  // namespace vedute::models::cityjson
