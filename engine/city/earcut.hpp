// Ear clipping with hole bridging (the earcut algorithm) in the plane, in
// double precision: the core of polygon_triangulate's triangulation.
#pragma once

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace vedute::city {

// rings: index lists into points, the outer ring first, then holes; appends
// index triples to triangles. No checks beyond what the algorithm needs:
// polygon_triangulate cleans the rings first and fixes the result after.
void earcut(const std::vector<glm::dvec2>& points, const std::vector<std::vector<uint32_t>>& rings,
            std::vector<uint32_t>& triangles);

}  // namespace vedute::city
