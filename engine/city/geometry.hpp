// 2D polygon helpers for the city generator, mesher and tests. Polygons are
// vertex rings, counter-clockwise, not closed (the last vertex joins the
// first). Construction (insets, splits) runs in double precision on
// SmallPolygon, which lives on the stack; queries accept float or double rings.
#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace vedute::city {

// A convex polygon of bounded size with one tag byte per edge (edge i runs
// from pts[i] to pts[i + 1]); the generator tags edges that face a street.
struct SmallPolygon {
    static constexpr int kCapacity = 32;
    std::array<glm::dvec2, kCapacity> pts;
    std::array<uint8_t, kCapacity> tags;
    int count = 0;

    // Appends a vertex whose outgoing edge has `tag`; false when full.
    bool push(glm::dvec2 p, uint8_t tag = 0) {
        if (count >= kCapacity) return false;
        pts[count] = p;
        tags[count] = tag;
        ++count;
        return true;
    }
    std::span<const glm::dvec2> ring() const { return {pts.data(), static_cast<size_t>(count)}; }
    bool empty() const { return count < 3; }
};

// Builds a SmallPolygon from a ring (tags all `tag`); extra vertices beyond
// the capacity are dropped.
SmallPolygon makeSmallPolygon(std::span<const glm::dvec2> ring, uint8_t tag = 0);

inline double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Shoelace area: positive for counter-clockwise rings.
double signedArea(std::span<const glm::dvec2> poly);
double signedArea(std::span<const glm::vec2> poly);

// Area centroid (falls back to the vertex mean for degenerate rings).
glm::dvec2 centroid(std::span<const glm::dvec2> poly);
glm::dvec2 centroid(std::span<const glm::vec2> poly);

// Crossing-number test; points exactly on the boundary may go either way.
bool pointInPolygon(glm::dvec2 p, std::span<const glm::dvec2> poly);
bool pointInPolygon(glm::vec2 p, std::span<const glm::vec2> poly);

// True when every turn is a left turn or straight (a convex CCW ring).
// `tolerance` is the allowed negative sine of a turn.
bool isConvex(std::span<const glm::dvec2> poly, double tolerance = 1e-9);
bool isConvex(std::span<const glm::vec2> poly, double tolerance = 1e-6);

double distancePointSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b);

// Keeps the part of a convex polygon where dot(normal, x) >= offset. Edges
// keep their tags; the new edge along the line gets `cutTag`. Near-duplicate
// vertices are merged; a result with fewer than 3 vertices is empty.
SmallPolygon clipHalfPlane(const SmallPolygon& poly, glm::dvec2 normal, double offset,
                           uint8_t cutTag = 0);

// Pulls each edge i of a convex CCW polygon inward by distances[i] (one
// distance per edge): the intersection of the offset half-planes. Done by
// half-plane clipping rather than by intersecting consecutive offset lines,
// so near-collinear edges and edges that vanish need no special case. Edges
// of the result keep the tag of the edge they were offset from.
SmallPolygon insetConvex(const SmallPolygon& poly, std::span<const double> distances);
// The same with one distance for every edge.
SmallPolygon insetConvex(const SmallPolygon& poly, double distance);

// Splits a convex polygon by the line through `point` with unit `normal`:
// `front` gets dot(normal, x - point) >= 0, `back` the rest. Both cut edges
// get `cutTag`.
void splitConvex(const SmallPolygon& poly, glm::dvec2 point, glm::dvec2 normal,
                 SmallPolygon& back, SmallPolygon& front, uint8_t cutTag = 0);

// Ear-clipping triangulation of a simple polygon (either orientation; the
// triangles come out counter-clockwise in the plane). Appends base + vertex
// index triples to `triangles`. Returns false (after emitting a fan of what
// was left) when the ring is degenerate and no ear can be found.
bool triangulate(std::span<const glm::vec2> poly, std::vector<uint32_t>& triangles,
                 uint32_t base = 0);

// Closed segments ab and cd share at least one point.
bool segmentsIntersect(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d);

// Two simple polygons overlap or touch: an edge pair meets, or one contains
// the other.
bool polygonsIntersect(std::span<const glm::vec2> a, std::span<const glm::vec2> b);

}  // namespace vedute::city
