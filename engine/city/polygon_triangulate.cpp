// Polygon triangulation: rings cleaned and projected to their plane, ear
// clipping (earcut.cpp), then slivers flipped away and the area checked.
#include "city/polygon_triangulate.hpp"

#include "city/earcut.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace vedute::city {
namespace {

double ringArea2(const std::vector<glm::dvec2>& p, const std::vector<uint32_t>& ring) {
    double a = 0.0;
    for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
        a += p[ring[j]].x * p[ring[i]].y - p[ring[i]].x * p[ring[j]].y;
    return 0.5 * a;
}

// Rings as index lists with consecutive duplicates (within tol) and the
// closing point removed.
std::vector<std::vector<uint32_t>> cleanRings(std::span<const glm::dvec3> points, std::span<const uint32_t> ringSizes,
                                              double tol) {
    std::vector<std::vector<uint32_t>> rings;
    rings.reserve(ringSizes.size());
    size_t start = 0;
    const double tol2 = tol * tol;
    auto same = [&](uint32_t a, uint32_t b) {
        const glm::dvec3 d = points[a] - points[b];
        return glm::dot(d, d) <= tol2;
    };
    for (uint32_t size : ringSizes) {
        std::vector<uint32_t> r;
        const size_t end = std::min(points.size(), start + size);
        for (size_t k = start; k < end; ++k) {
            const auto idx = static_cast<uint32_t>(k);
            if (r.empty() || !same(r.back(), idx)) r.push_back(idx);
        }
        while (r.size() > 1 && same(r.front(), r.back())) r.pop_back();
        rings.push_back(std::move(r));
        start = end;
    }
    return rings;
}

// Twice the signed area of triangle abc (positive counter-clockwise).
double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// A triangle whose height is below 1e-8 of its longest side: its normal is
// noise. Earcut makes one where a vertex lies (nearly) on a diagonal.
bool isSliver(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    const double l = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    return std::abs(cross2(a, b, c)) <= 1e-8 * l;
}

// Removes slivers by flipping their longest edge with the triangle beyond it:
// the sliver's apex lies on that edge, so both new triangles are sound and
// the triangles still share every edge (no cracks in closed solids).
void fixSlivers(const std::vector<glm::dvec2>& p, std::vector<uint32_t>& tris) {
    const size_t count = tris.size() / 3;
    std::unordered_map<uint64_t, uint32_t> byEdge;  // directed edge -> triangle
    auto key = [](uint32_t a, uint32_t b) { return uint64_t(a) << 32 | b; };
    auto link = [&](uint32_t t, bool add) {
        for (int e = 0; e < 3; ++e) {
            const uint64_t k = key(tris[3 * t + e], tris[3 * t + (e + 1) % 3]);
            if (add)
                byEdge[k] = t;
            else if (auto it = byEdge.find(k); it != byEdge.end() && it->second == t)
                byEdge.erase(it);
        }
    };
    bool any = false;
    for (size_t t = 0; t < count && !any; ++t)
        any = isSliver(p[tris[3 * t]], p[tris[3 * t + 1]], p[tris[3 * t + 2]]);
    if (!any) return;
    for (uint32_t t = 0; t < count; ++t) link(t, true);
    size_t budget = 4 * count + 16;  // flips are few; never loop forever
    for (bool changed = true; changed && budget > 0;) {
        changed = false;
        for (uint32_t t = 0; t < count && budget > 0; ++t) {
            uint32_t v[3] = {tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]};
            if (!isSliver(p[v[0]], p[v[1]], p[v[2]])) continue;
            // Rotate so that a -> b is the longest edge and c its apex.
            int longest = 0;
            double best = -1.0;
            for (int e = 0; e < 3; ++e) {
                const glm::dvec2 d = p[v[(e + 1) % 3]] - p[v[e]];
                if (glm::dot(d, d) > best) {
                    best = glm::dot(d, d);
                    longest = e;
                }
            }
            const uint32_t a = v[longest], b = v[(longest + 1) % 3], c = v[(longest + 2) % 3];
            auto it = byEdge.find(key(b, a));
            if (it == byEdge.end()) continue;
            const uint32_t u = it->second;
            uint32_t d = 0;
            for (int e = 0; e < 3; ++e)
                if (tris[3 * u + e] != a && tris[3 * u + e] != b) d = tris[3 * u + e];
            if (!(cross2(p[a], p[d], p[c]) > 0.0 && cross2(p[d], p[b], p[c]) > 0.0)) continue;
            link(t, false);
            link(u, false);
            const uint32_t nt[3] = {a, d, c}, nu[3] = {d, b, c};
            for (int e = 0; e < 3; ++e) {
                tris[3 * t + e] = nt[e];
                tris[3 * u + e] = nu[e];
            }
            link(t, true);
            link(u, true);
            --budget;
            changed = true;
        }
    }
}

Triangulation triangulate(std::span<const glm::dvec3> points, std::span<const uint32_t> ringSizes,
                          const glm::dvec3* fixedNormal) {
    Triangulation t;
    if (points.empty() || ringSizes.empty()) return t;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const glm::dvec3& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return t;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double extent = glm::length(hi - lo);
    if (!(extent > 0.0)) return t;
    const auto rings = cleanRings(points, ringSizes, 1e-9 * extent);
    if (rings[0].size() < 3) return t;

    glm::dvec3 n;
    if (fixedNormal) {
        n = *fixedNormal;
    } else {
        std::vector<glm::dvec3> outer;
        outer.reserve(rings[0].size());
        for (uint32_t k : rings[0]) outer.push_back(points[k]);
        n = newellNormal(outer);
        const double len = glm::length(n);
        if (!(len > 1e-12 * extent * extent)) return t;
        n /= len;
    }
    // A right-handed basis (u, v, n): counter-clockwise in (u, v) is
    // counter-clockwise about n.
    const glm::dvec3 an = glm::abs(n);
    const glm::dvec3 helper = an.x <= an.y && an.x <= an.z ? glm::dvec3(1, 0, 0)
                              : an.y <= an.z               ? glm::dvec3(0, 1, 0)
                                                           : glm::dvec3(0, 0, 1);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, n));
    const glm::dvec3 v = glm::cross(n, u);
    const glm::dvec3 o = points[rings[0][0]];
    std::vector<glm::dvec2> p2(points.size());
    for (const auto& r : rings)
        for (uint32_t k : r) {
            const glm::dvec3 d = points[k] - o;
            p2[k] = {glm::dot(d, u), glm::dot(d, v)};
        }

    const double outerArea = ringArea2(p2, rings[0]);
    const double areaTol = 1e-12 * extent * extent;
    if (std::abs(outerArea) <= areaTol) return t;
    // 2D: the outer ring is made counter-clockwise; 3D: it is by construction
    // (n is its own normal) unless it is badly non-planar.
    std::vector<std::vector<uint32_t>> use;
    use.reserve(rings.size());
    use.push_back(rings[0]);
    double area = std::abs(outerArea);
    for (size_t h = 1; h < rings.size(); ++h) {
        if (rings[h].size() < 3) continue;
        const double ha = std::abs(ringArea2(p2, rings[h]));
        if (ha <= areaTol) continue;
        area -= ha;
        use.push_back(rings[h]);
    }

    std::vector<uint32_t> raw;
    earcut(p2, use, raw);
    // Cured self-intersections can come out clockwise: keep every clear
    // triangle facing the same side.
    for (size_t k = 0; k + 2 < raw.size(); k += 3)
        if (cross2(p2[raw[k]], p2[raw[k + 1]], p2[raw[k + 2]]) < -2.0 * areaTol) std::swap(raw[k + 1], raw[k + 2]);
    fixSlivers(p2, raw);

    t.triangles.reserve(raw.size());
    for (size_t k = 0; k + 2 < raw.size(); k += 3) {
        const glm::dvec2 a = p2[raw[k]], b = p2[raw[k + 1]], c = p2[raw[k + 2]];
        if (isSliver(a, b, c) || std::abs(cross2(a, b, c)) <= 2.0 * areaTol) continue;
        t.triangles.insert(t.triangles.end(), {raw[k], raw[k + 1], raw[k + 2]});
        t.triangleArea += 0.5 * std::abs(cross2(a, b, c));
    }
    t.normal = n;
    t.area = area;
    if (t.triangles.empty())
        t.status = TriangulateStatus::Degenerate;
    else if (std::abs(t.triangleArea - area) > 1e-3 * std::abs(outerArea))
        t.status = TriangulateStatus::Partial;
    else
        t.status = TriangulateStatus::Ok;
    return t;
}

}  // namespace

glm::dvec3 newellNormal(std::span<const glm::dvec3> ring) {
    glm::dvec3 n(0.0);
    if (ring.empty()) return n;
    const glm::dvec3 o = ring[0];  // relative coordinates: exact for large offsets
    for (size_t i = 0; i < ring.size(); ++i) {
        const glm::dvec3 a = ring[i] - o, b = ring[(i + 1) % ring.size()] - o;
        n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    return n;
}

Triangulation triangulatePolygon(std::span<const glm::dvec3> points, std::span<const uint32_t> ringSizes) {
    return triangulate(points, ringSizes, nullptr);
}

Triangulation triangulatePolygon2D(std::span<const glm::dvec2> points, std::span<const uint32_t> ringSizes) {
    std::vector<glm::dvec3> p3(points.size());
    for (size_t k = 0; k < points.size(); ++k) p3[k] = glm::dvec3(points[k], 0.0);
    const glm::dvec3 up(0.0, 0.0, 1.0);
    return triangulate(p3, ringSizes, &up);
}

}  // namespace vedute::city
