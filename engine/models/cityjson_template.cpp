#include "models/cityjson_template.hpp"

#include "models/cityjson_semantics.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedute::models::cityjson {

namespace {

// The unit normal the triangulator finds for a placed polygon (Newell's, of
// its outer ring, that ring reversed by a mirroring matrix), or zero where
// it calls the polygon degenerate: points not finite, no extent, no area.
glm::dvec3 placedNormal(std::span<const glm::dvec3> pts, uint32_t outerCount, bool mirror,
                        std::vector<glm::dvec3>& outer) {
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const glm::dvec3& p : pts) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return glm::dvec3(0.0);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double extent = glm::length(hi - lo);
    if (!(extent > 0.0)) return glm::dvec3(0.0);
    outer.assign(pts.begin(), pts.begin() + outerCount);
    if (mirror) std::reverse(outer.begin(), outer.end());
    const glm::dvec3 n = city::newellNormal(outer);
    const double len = glm::length(n);
    if (!(len > 1e-12 * extent * extent)) return glm::dvec3(0.0);
    return n / len;
}

}  // namespace

void TemplateMesh::add(std::span<const glm::dvec3> pts, uint32_t outerCount, const city::Triangulation& tri,
                       std::optional<city::SurfaceClass> sem) {
    TemplatePolygon p;
    p.firstPoint = static_cast<uint32_t>(points.size());
    p.pointCount = static_cast<uint32_t>(pts.size());
    p.outerCount = outerCount;
    p.firstIndex = static_cast<uint32_t>(indices.size());
    p.indexCount = static_cast<uint32_t>(tri.triangles.size());
    p.status = tri.status;
    p.sem = sem;
    points.insert(points.end(), pts.begin(), pts.end());
    indices.insert(indices.end(), tri.triangles.begin(), tri.triangles.end());
    polygons.push_back(p);
}

void placeTemplate(const TemplateMesh& t, const VertexSource& inst, bool mirror,
                   std::optional<city::SurfaceClass> land, ObjectMesh& om, Counts& counts) {
    std::vector<glm::dvec3> pts, outer;
    std::vector<int64_t> remap;
    for (const TemplatePolygon& poly : t.polygons) {
        if (poly.status == city::TriangulateStatus::Degenerate) {
            ++counts.degenerate;
            continue;
        }
        pts.clear();
        for (uint32_t k = 0; k < poly.pointCount; ++k) pts.push_back(inst.m * t.points[poly.firstPoint + k] + inst.offset);
        const glm::dvec3 n = placedNormal(pts, poly.outerCount, mirror, outer);
        if (n == glm::dvec3(0.0)) {
            ++counts.degenerate;
            continue;
        }
        if (poly.status == city::TriangulateStatus::Partial) ++counts.partial;
        const glm::vec3 nf(n);
        counts.triangles += poly.indexCount / 3;
        appendPolygon(om, pts, std::span<const uint32_t>(t.indices).subspan(poly.firstIndex, poly.indexCount), nf,
                      faceClass(nf, poly.sem, land), mirror, remap);
    }
}

}  // namespace vedute::models::cityjson
