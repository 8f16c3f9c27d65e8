// Triangulation of one polygon with holes, planar or nearly so, in 3D (CityJSON
// surfaces) or in the plane (OSM footprints).
//
// The 3D polygon's normal is Newell's normal of its outer ring; the rings are
// projected onto the plane through it and triangulated by ear clipping with
// hole bridging (the earcut algorithm: z-order hashed ear tests, local
// self-intersection cures and diagonal splits as fallbacks), all in double.
// Triangles come out counter-clockwise about that normal, so a surface keeps
// the orientation of its outer ring. Consecutive duplicate points and a
// repeated closing point are ignored; holes may come in either orientation.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace vedute::city {

enum class TriangulateStatus : uint8_t {
    Ok = 0,
    Degenerate,  // fewer than 3 distinct points or zero area: no triangles
    Partial,     // triangles emitted, but they miss part of the area (self-intersecting rings)
};

struct Triangulation {
    std::vector<uint32_t> triangles;  // index triples into the input points
    glm::dvec3 normal{0.0};           // unit normal the triangles are counter-clockwise about (zero: degenerate)
    double area = 0.0;                // polygon area in its plane: outer ring minus the holes
    double triangleArea = 0.0;        // area the triangles cover
    TriangulateStatus status = TriangulateStatus::Degenerate;
};

// points: every ring's vertices, rings one after another (the first is the
// outer ring); ringSizes: the number of points of each ring.
Triangulation triangulatePolygon(std::span<const glm::dvec3> points, std::span<const uint32_t> ringSizes);

// The same in the plane: triangles counter-clockwise (normal +z) whatever the
// orientation of the outer ring.
Triangulation triangulatePolygon2D(std::span<const glm::dvec2> points, std::span<const uint32_t> ringSizes);

// Newell's normal of a ring (not normalized; its length is twice the area).
glm::dvec3 newellNormal(std::span<const glm::dvec3> ring);

}  // namespace vedute::city
