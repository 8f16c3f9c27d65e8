// Geometry templates read once and placed by every GeometryInstance. The
// first instance of a template triangulates its polygons in template
// coordinates; each instance then only transforms those triangles, so a
// small file that instances a big template many times costs one transform
// per triangle, and the triangle budget refuses it before an instance too
// many is built. Internal to engine/models.
#pragma once

#include "city/mesh.hpp"
#include "city/polygon_triangulate.hpp"
#include "models/cityjson_common.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vedute::models::cityjson {

// One polygon of a template: its rings' points (outer ring first) and its
// triangles, as index triples from firstPoint.
struct TemplatePolygon {
    uint32_t firstPoint = 0, pointCount = 0, outerCount = 0;
    uint32_t firstIndex = 0, indexCount = 0;  // in TemplateMesh::indices
    city::TriangulateStatus status = city::TriangulateStatus::Degenerate;
    std::optional<city::SurfaceClass> sem;
};

struct TemplateMesh {
    std::vector<glm::dvec3> points;
    std::vector<uint32_t> indices;
    std::vector<TemplatePolygon> polygons;
    std::string skippedType;  // set for a template without surfaces (MultiPoint, ...)

    size_t triangles() const { return indices.size() / 3; }
    // One polygon: its points as read (rings one after another, the outer
    // ring's outerCount first) and their triangulation.
    void add(std::span<const glm::dvec3> pts, uint32_t outerCount, const city::Triangulation& tri,
             std::optional<city::SurfaceClass> sem);
};

// One instance of t into om: every polygon's points through inst (its
// matrix and offset), its normal and class found as for a polygon read
// directly (Newell's normal of the outer ring, semantics, else a guess;
// `land` for up faces of non-buildings). `mirror` (a matrix with negative
// determinant) turns the triangles round, as it reverses read rings.
// Polygons the transform makes degenerate are counted, not drawn; every
// triangle drawn is added to counts.triangles.
void placeTemplate(const TemplateMesh& t, const VertexSource& inst, bool mirror,
                   std::optional<city::SurfaceClass> land, ObjectMesh& om, Counts& counts);

}  // namespace vedute::models::cityjson
