// General footprint extrusion for real building outlines (OSM): any number of
// corners, any ring orientation, inner rings (courtyards). Walls are one quad
// per ring edge, the flat roof and the bottom are the footprint triangulated
// with its holes; feature edges are classed like the synthetic mesher's
// (GroundOutline, VerticalCorner, RoofOutline), so every pass treats them the
// same. Rings are in the plane z = 0; the solid spans z in [bottom, top].
#pragma once

#include "city/mesh.hpp"

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace vedute::city {

struct Extrusion {
    std::vector<std::vector<glm::dvec2>> rings;  // [0] outer, then holes; not closed, any orientation
    float bottom = 0.0f;                          // z of the bottom face (a min_height)
    float top = 10.0f;                            // z of the flat roof
    bool landmark = false;
};

// Rings as extrudeFootprint sees them: consecutive duplicates, the closing
// point and collinear corners (turns below ~0.5 degree) removed; the outer
// ring counter-clockwise, holes clockwise; holes with fewer than 3 corners
// dropped. Empty when the outer ring is degenerate.
std::vector<std::vector<glm::dvec2>> cleanFootprint(const std::vector<std::vector<glm::dvec2>>& rings);

enum class ExtrudeResult : uint8_t {
    Failed = 0,  // nothing appended: a degenerate footprint, or top <= bottom
    Closed,      // a closed solid (welded by position, every edge has two faces)
    Open,        // drawn, but roof and bottom miss part of the footprint
                 // (self-intersecting rings, holes crossing the outline)
};

// Appends the solid's faces and feature edges for object `building` (no
// BuildingRange: the caller groups pieces into objects) and grows out's bounds.
ExtrudeResult appendExtrusion(const Extrusion& e, uint32_t building, CityMesh& out);

}  // namespace vedute::city
