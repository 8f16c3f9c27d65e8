#include "city/extrude.hpp"

#include "city/polygon_triangulate.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace vedute::city {
namespace {

constexpr glm::vec3 kUp{0.0f, 0.0f, 1.0f};
constexpr glm::vec3 kDown{0.0f, 0.0f, -1.0f};
// sin of the smallest corner turn kept (~0.5 degree).
constexpr double kMinTurnSin = 0.0087;

double signedArea(const std::vector<glm::dvec2>& r) {
    double a = 0.0;
    for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) a += r[j].x * r[i].y - r[i].x * r[j].y;
    return 0.5 * a;
}

std::vector<glm::dvec2> cleanRing(const std::vector<glm::dvec2>& in, double tol) {
    std::vector<glm::dvec2> r;
    r.reserve(in.size());
    for (const glm::dvec2& p : in) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return {};
        if (r.empty() || glm::length(p - r.back()) > tol) r.push_back(p);
    }
    while (r.size() > 1 && glm::length(r.front() - r.back()) <= tol) r.pop_back();
    // Drop collinear corners (straight on or spikes) until none is left.
    bool changed = true;
    while (changed && r.size() >= 3) {
        changed = false;
        for (size_t i = 0; i < r.size() && r.size() >= 3; ++i) {
            const glm::dvec2 a = r[(i + r.size() - 1) % r.size()], b = r[i], c = r[(i + 1) % r.size()];
            const glm::dvec2 d0 = b - a, d1 = c - b;
            const double l0 = glm::length(d0), l1 = glm::length(d1);
            if (l0 <= tol || l1 <= tol) {
                r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
                continue;
            }
            const double s = (d0.x * d1.y - d0.y * d1.x) / (l0 * l1);
            if (std::abs(s) < kMinTurnSin) {  // straight on, or a zero-width spike
                r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
            }
        }
    }
    if (r.size() < 3) return {};
    return r;
}

struct Writer {
    CityMesh& out;
    uint32_t building;
    bool landmark;

    void vertex(glm::vec3 p, glm::vec3 n, SurfaceClass c) { out.vertices.push_back({p, n, c, landmark, building}); }
    void edge(glm::vec3 p0, glm::vec3 p1, glm::vec3 n0, glm::vec3 n1, EdgeClass cls) {
        out.edges.push_back({p0, p1, n0, n1, cls, edgeImportance(cls), building});
    }
};

}  // namespace

std::vector<std::vector<glm::dvec2>> cleanFootprint(const std::vector<std::vector<glm::dvec2>>& rings) {
    if (rings.empty()) return {};
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const auto& r : rings)
        for (const glm::dvec2& p : r) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    const double tol = std::max(1e-9 * glm::length(hi - lo), 1e-6);  // a micrometre at least
    std::vector<std::vector<glm::dvec2>> out;
    for (size_t k = 0; k < rings.size(); ++k) {
        std::vector<glm::dvec2> r = cleanRing(rings[k], tol);
        if (r.empty() || std::abs(signedArea(r)) <= tol * tol) {
            if (k == 0) return {};
            continue;
        }
        const bool ccw = signedArea(r) > 0.0;
        if (ccw != (k == 0)) std::reverse(r.begin(), r.end());
        out.push_back(std::move(r));
    }
    return out;
}

ExtrudeResult appendExtrusion(const Extrusion& e, uint32_t building, CityMesh& out) {
    if (!(e.top > e.bottom) || !std::isfinite(e.top) || !std::isfinite(e.bottom)) return ExtrudeResult::Failed;
    const auto rings = cleanFootprint(e.rings);
    if (rings.empty()) return ExtrudeResult::Failed;

    std::vector<glm::dvec2> pts;
    std::vector<uint32_t> sizes;
    for (const auto& r : rings) {
        pts.insert(pts.end(), r.begin(), r.end());
        sizes.push_back(static_cast<uint32_t>(r.size()));
    }
    const Triangulation tri = triangulatePolygon2D(pts, sizes);
    if (tri.triangles.empty()) return ExtrudeResult::Failed;
    // A polygon with n corners and h holes, fully triangulated on its corners,
    // has n + 2h - 2 triangles; fewer leave a gap somewhere.
    const bool closed = tri.status == TriangulateStatus::Ok &&
                        tri.triangles.size() / 3 == pts.size() + 2 * (rings.size() - 1) - 2;

    const size_t firstVertex = out.vertices.size();
    Writer w{out, building, e.landmark};

    // Roof (up) and bottom (down): one polygon each, sharing the ring corners.
    const auto roofBase = static_cast<uint32_t>(out.vertices.size());
    for (const glm::dvec2& p : pts) w.vertex(glm::vec3(glm::vec2(p), e.top), kUp, SurfaceClass::Roof);
    for (size_t t = 0; t + 2 < tri.triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k) out.indices.push_back(roofBase + tri.triangles[t + k]);
    const auto bottomBase = static_cast<uint32_t>(out.vertices.size());
    for (const glm::dvec2& p : pts) w.vertex(glm::vec3(glm::vec2(p), e.bottom), kDown, SurfaceClass::Ground);
    for (size_t t = 0; t + 2 < tri.triangles.size(); t += 3) {
        out.indices.push_back(bottomBase + tri.triangles[t]);
        out.indices.push_back(bottomBase + tri.triangles[t + 2]);
        out.indices.push_back(bottomBase + tri.triangles[t + 1]);
    }

    // Walls: a quad per ring edge, facing right of the edge (outward for the
    // counter-clockwise outer ring, into the courtyard for clockwise holes).
    for (const auto& r : rings) {
        const size_t n = r.size();
        std::vector<glm::vec3> normal(n);
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec2 d = glm::normalize(r[(i + 1) % n] - r[i]);
            normal[i] = glm::vec3(float(d.y), float(-d.x), 0.0f);
        }
        for (size_t i = 0; i < n; ++i) {
            const size_t j = (i + 1) % n;
            const glm::vec2 a(r[i]), b(r[j]);
            const glm::vec3 fa(a, e.bottom), fb(b, e.bottom), ta(a, e.top), tb(b, e.top);
            const auto base = static_cast<uint32_t>(out.vertices.size());
            w.vertex(fa, normal[i], SurfaceClass::Wall);
            w.vertex(fb, normal[i], SurfaceClass::Wall);
            w.vertex(tb, normal[i], SurfaceClass::Wall);
            w.vertex(ta, normal[i], SurfaceClass::Wall);
            for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) out.indices.push_back(base + k);
            w.edge(fa, fb, normal[i], kDown, EdgeClass::GroundOutline);
            w.edge(ta, tb, normal[i], kUp, EdgeClass::RoofOutline);
            w.edge(fb, tb, normal[i], normal[j], EdgeClass::VerticalCorner);
        }
    }

    if (firstVertex == 0) out.boundsMin = out.boundsMax = out.vertices[0].pos;
    for (size_t i = firstVertex; i < out.vertices.size(); ++i) {
        out.boundsMin = glm::min(out.boundsMin, out.vertices[i].pos);
        out.boundsMax = glm::max(out.boundsMax, out.vertices[i].pos);
    }
    return closed ? ExtrudeResult::Closed : ExtrudeResult::Open;
}

}  // namespace vedute::city
