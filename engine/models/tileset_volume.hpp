// Bounding volumes of 3D Tiles tiles (issue 15, level of detail): the three
// kinds a tile may give (box, region, sphere), their subdivision for
// implicit tiling, and the bounding sphere a screen-space error is measured
// from, in the tileset's coordinates.
#pragma once

#include "core/json_checks.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>

namespace vedute::models::tiles {

struct BoundingVolume {
    enum class Kind : uint8_t { None, Box, Region, Sphere };
    Kind kind = Kind::None;
    // Box: centre (3) then the three half-axes (3 each), in tile coordinates;
    // region: west, south, east, north (radians), minimum and maximum height
    // (m above WGS84), not subject to tile transforms; sphere: centre (3), radius.
    std::array<double, 12> v{};
};

// The boundingVolume object at `path` (box: 12 numbers, region: 6, sphere: 4).
BoundingVolume readBoundingVolume(const json_checks::Ctx& c, const json_checks::json& j, const std::string& path);

// The volume of child (cx, cy, cz) (each 0 or 1; cz only for octrees) of an
// implicit tile: boxes and regions halved along x/y (longitude, latitude),
// and z (height) for an octree; a sphere (not allowed for implicit tiling)
// stays as it is.
BoundingVolume subdivide(const BoundingVolume& b, int cx, int cy, int cz, bool octree);

// A box volume's eight corners through `tileTransform`.
std::array<glm::dvec3, 8> boxCorners(const BoundingVolume& box, const glm::dmat4& tileTransform);
// A region's points (ECEF) on a 5 x 5 grid of longitudes and latitudes at
// both heights: its corners and the middles of its edges and faces, what
// bounds it within centimetres for a city-sized region.
std::array<glm::dvec3, 50> regionPoints(const std::array<double, 12>& region);

struct Sphere {
    glm::dvec3 centre{0.0};
    double radius = -1.0;  // < 0: none (no volume given)
};
// The bounding sphere of a tile's volume in the top tileset's coordinates
// (box and sphere through `tileTransform`; a region as it is, in ECEF).
Sphere boundingSphere(const BoundingVolume& b, const glm::dmat4& tileTransform);

}  // namespace vedute::models::tiles
