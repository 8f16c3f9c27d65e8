#include "city/geometry.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace vedute::city {
namespace {

// Vertices closer than this (metres) are merged after clipping.
constexpr double kDuplicateEps = 1e-7;

glm::dvec2 toD(glm::vec2 p) { return {p.x, p.y}; }
glm::dvec2 toD(glm::dvec2 p) { return p; }

template <class V>
double signedAreaOf(std::span<const V> poly) {
    const size_t n = poly.size();
    if (n < 3) return 0.0;
    // Relative to the first vertex: keeps precision far from the origin.
    const glm::dvec2 o = toD(poly[0]);
    double twice = 0.0;
    for (size_t i = 1; i + 1 < n; ++i) twice += cross(toD(poly[i]) - o, toD(poly[i + 1]) - o);
    return 0.5 * twice;
}

template <class V>
glm::dvec2 centroidOf(std::span<const V> poly) {
    const size_t n = poly.size();
    if (n == 0) return glm::dvec2(0.0);
    const glm::dvec2 o = toD(poly[0]);
    glm::dvec2 acc(0.0), mean(0.0);
    double twice = 0.0;
    for (size_t i = 0; i < n; ++i) mean += toD(poly[i]) - o;
    for (size_t i = 1; i + 1 < n; ++i) {
        const glm::dvec2 a = toD(poly[i]) - o, b = toD(poly[i + 1]) - o;
        const double w = cross(a, b);
        twice += w;
        acc += (a + b) * w;
    }
    if (std::abs(twice) < 1e-12) return o + mean / static_cast<double>(n);
    return o + acc / (3.0 * twice);
}

template <class V>
bool pointInPolygonOf(glm::dvec2 p, std::span<const V> poly) {
    bool inside = false;
    const size_t n = poly.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const glm::dvec2 a = toD(poly[i]), b = toD(poly[j]);
        if ((a.y > p.y) != (b.y > p.y)) {
            const double x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if (p.x < x) inside = !inside;
        }
    }
    return inside;
}

template <class V>
bool isConvexOf(std::span<const V> poly, double tolerance) {
    const size_t n = poly.size();
    if (n < 3) return false;
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 a = toD(poly[(i + n - 1) % n]), b = toD(poly[i]), c = toD(poly[(i + 1) % n]);
        const glm::dvec2 d0 = b - a, d1 = c - b;
        const double l0 = glm::length(d0), l1 = glm::length(d1);
        if (l0 <= 0.0 || l1 <= 0.0) continue;  // duplicate vertex: no turn
        if (cross(d0, d1) / (l0 * l1) < -tolerance) return false;
    }
    return signedAreaOf(poly) > 0.0;
}

// Drops vertices that duplicate their successor; the survivor keeps the tag
// of the edge that still has length.
void removeDuplicates(SmallPolygon& poly) {
    int n = poly.count;
    bool changed = true;
    while (changed && n >= 2) {
        changed = false;
        for (int i = 0; i < n && n >= 2; ++i) {
            const int j = (i + 1) % n;
            const glm::dvec2 d = poly.pts[j] - poly.pts[i];
            if (std::abs(d.x) <= kDuplicateEps && std::abs(d.y) <= kDuplicateEps) {
                for (int k = i; k + 1 < n; ++k) {
                    poly.pts[k] = poly.pts[k + 1];
                    poly.tags[k] = poly.tags[k + 1];
                }
                --n;
                changed = true;
            }
        }
    }
    poly.count = n < 3 ? 0 : n;
}

double orientation(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return cross(b - a, c - a); }

bool onSegment(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

// Strictly inside or on the boundary of the CCW triangle abc.
bool inTriangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return orientation(a, b, p) >= 0.0 && orientation(b, c, p) >= 0.0 && orientation(c, a, p) >= 0.0;
}

}  // namespace

SmallPolygon makeSmallPolygon(std::span<const glm::dvec2> ring, uint8_t tag) {
    SmallPolygon p;
    for (const glm::dvec2& v : ring)
        if (!p.push(v, tag)) break;
    return p;
}

double signedArea(std::span<const glm::dvec2> poly) { return signedAreaOf(poly); }
double signedArea(std::span<const glm::vec2> poly) { return signedAreaOf(poly); }
glm::dvec2 centroid(std::span<const glm::dvec2> poly) { return centroidOf(poly); }
glm::dvec2 centroid(std::span<const glm::vec2> poly) { return centroidOf(poly); }
bool pointInPolygon(glm::dvec2 p, std::span<const glm::dvec2> poly) { return pointInPolygonOf(p, poly); }
bool pointInPolygon(glm::vec2 p, std::span<const glm::vec2> poly) { return pointInPolygonOf(toD(p), poly); }
bool isConvex(std::span<const glm::dvec2> poly, double tolerance) { return isConvexOf(poly, tolerance); }
bool isConvex(std::span<const glm::vec2> poly, double tolerance) { return isConvexOf(poly, tolerance); }

double distancePointSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + ab * t));
}

SmallPolygon clipHalfPlane(const SmallPolygon& poly, glm::dvec2 normal, double offset, uint8_t cutTag) {
    SmallPolygon out;
    const int n = poly.count;
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 a = poly.pts[i], b = poly.pts[(i + 1) % n];
        const double da = glm::dot(normal, a) - offset, db = glm::dot(normal, b) - offset;
        const bool aIn = da >= 0.0, bIn = db >= 0.0;
        if (aIn) out.push(a, poly.tags[i]);
        if (aIn != bIn) {
            const double t = da / (da - db);
            // Leaving: the next edge runs along the cut. Entering: it is the
            // rest of edge i.
            out.push(a + (b - a) * t, aIn ? cutTag : poly.tags[i]);
        }
    }
    removeDuplicates(out);
    return out;
}

SmallPolygon insetConvex(const SmallPolygon& poly, std::span<const double> distances) {
    SmallPolygon result = poly;
    const int n = poly.count;
    for (int i = 0; i < n && !result.empty(); ++i) {
        const glm::dvec2 a = poly.pts[i], b = poly.pts[(i + 1) % n];
        const double len = glm::length(b - a);
        if (len <= kDuplicateEps) continue;
        const glm::dvec2 d = (b - a) / len;
        const glm::dvec2 inward(-d.y, d.x);  // left of a CCW edge
        const double dist = i < static_cast<int>(distances.size()) ? distances[i] : 0.0;
        result = clipHalfPlane(result, inward, glm::dot(inward, a) + dist, poly.tags[i]);
    }
    return result;
}

SmallPolygon insetConvex(const SmallPolygon& poly, double distance) {
    std::array<double, SmallPolygon::kCapacity> d;
    d.fill(distance);
    return insetConvex(poly, std::span<const double>(d.data(), static_cast<size_t>(poly.count)));
}

void splitConvex(const SmallPolygon& poly, glm::dvec2 point, glm::dvec2 normal, SmallPolygon& back,
                 SmallPolygon& front, uint8_t cutTag) {
    const double c = glm::dot(normal, point);
    front = clipHalfPlane(poly, normal, c, cutTag);
    back = clipHalfPlane(poly, -normal, -c, cutTag);
}

bool triangulate(std::span<const glm::vec2> poly, std::vector<uint32_t>& triangles, uint32_t base) {
    const size_t n = poly.size();
    if (n < 3) return false;
    // Small rings (every building face) need no heap.
    std::array<uint32_t, 64> small;
    std::vector<uint32_t> large;
    uint32_t* ring = small.data();
    if (n > small.size()) {
        large.resize(n);
        ring = large.data();
    }
    const bool ccw = signedArea(poly) >= 0.0;
    for (size_t i = 0; i < n; ++i) ring[i] = static_cast<uint32_t>(ccw ? i : n - 1 - i);

    const glm::dvec2 origin = toD(poly[0]);
    auto at = [&](uint32_t i) { return toD(poly[i]) - origin; };
    auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
        triangles.push_back(base + a);
        triangles.push_back(base + b);
        triangles.push_back(base + c);
    };

    size_t remaining = n, i = 0, misses = 0;
    while (remaining > 3) {
        const uint32_t prev = ring[(i + remaining - 1) % remaining];
        const uint32_t cur = ring[i];
        const uint32_t next = ring[(i + 1) % remaining];
        const glm::dvec2 a = at(prev), b = at(cur), c = at(next);
        bool ear = orientation(a, b, c) > 0.0;
        for (size_t k = 0; ear && k < remaining; ++k) {
            const uint32_t v = ring[k];
            if (v == prev || v == cur || v == next) continue;
            const glm::dvec2 p = at(v);
            if (p == a || p == b || p == c) continue;  // a repeated position is not in the way
            if (inTriangle(p, a, b, c)) ear = false;
        }
        if (ear) {
            emit(prev, cur, next);
            for (size_t k = i; k + 1 < remaining; ++k) ring[k] = ring[k + 1];
            --remaining;
            if (i >= remaining) i = 0;
            misses = 0;
        } else {
            i = (i + 1) % remaining;
            if (++misses > remaining) {
                // Degenerate ring (collinear or self-touching): fan the rest.
                for (size_t k = 1; k + 1 < remaining; ++k) emit(ring[0], ring[k], ring[k + 1]);
                return false;
            }
        }
    }
    emit(ring[0], ring[1], ring[2]);
    return true;
}

bool segmentsIntersect(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    const double o1 = orientation(a, b, c), o2 = orientation(a, b, d);
    const double o3 = orientation(c, d, a), o4 = orientation(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
    if (o1 == 0.0 && onSegment(a, b, c)) return true;
    if (o2 == 0.0 && onSegment(a, b, d)) return true;
    if (o3 == 0.0 && onSegment(c, d, a)) return true;
    if (o4 == 0.0 && onSegment(c, d, b)) return true;
    return false;
}

bool polygonsIntersect(std::span<const glm::vec2> a, std::span<const glm::vec2> b) {
    if (a.empty() || b.empty()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        const glm::dvec2 a0 = toD(a[i]), a1 = toD(a[(i + 1) % a.size()]);
        for (size_t j = 0; j < b.size(); ++j)
            if (segmentsIntersect(a0, a1, toD(b[j]), toD(b[(j + 1) % b.size()]))) return true;
    }
    return pointInPolygon(a[0], b) || pointInPolygon(b[0], a);
}

}  // namespace vedute::city
