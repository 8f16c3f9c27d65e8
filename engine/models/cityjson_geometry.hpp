// CityJSON geometries into one object's triangles: MultiSurface,
// CompositeSurface, Solid (outer and inner shells), MultiSolid,
// CompositeSolid and GeometryInstance (template vertices through
// transformationMatrix, moved to the reference point; a mirroring matrix
// reverses the rings so faces keep facing out; each template triangulated
// once, cityjson_template). Each polygon (with holes) is
// triangulated in its plane, keeps the winding of its outer ring, and its
// vertices carry its Newell normal and surface class. Internal to
// engine/models.
#pragma once

#include "city/mesh.hpp"
#include "models/cityjson_common.hpp"
#include "models/cityjson_template.hpp"

#include <optional>
#include <string>
#include <vector>

namespace vedute::models::cityjson {

// Where a geometry's triangles go.
struct Target {
    ObjectMesh& om;
    std::optional<city::SurfaceClass> land;  // class of up faces without semantics (non-buildings)
    TemplateMesh* record = nullptr;           // set: a template being read, its polygons kept here instead
};

class GeometryReader {
public:
    // `templates` and `templateVertices` are the document's geometry-templates.
    GeometryReader(const Ctx& c, const Json& templates, const std::vector<glm::dvec3>& templateVertices,
                   Counts& counts)
        : c_(c), templates_(templates), templateVertices_(templateVertices), counts_(counts) {}

    // One geometry (types without surfaces are counted in skippedTypes);
    // `flip` reverses the rings; a template may not be an instance itself.
    void geometry(const Json& g, const VertexSource& src, bool flip, Target& tgt, const std::string& where,
                  bool allowInstance);
    // The triangles an instance g draws (its template's; read and
    // triangulated once, on first use), before anything is transformed.
    size_t instanceTriangles(const Json& g, const std::string& where);
    // A vertex index read through `src`.
    glm::dvec3 vertex(const Json& idx, const VertexSource& src, const std::string& where) const;

private:
    const Json& array(const Json& j, const char* what, const std::string& where) const;
    void polygon(const Json& surface, const VertexSource& src, bool flip, std::optional<city::SurfaceClass> sem,
                 Target& tgt, const std::string& where);
    // The ring vertices of `surface` into pts_/sizes_.
    void readRings(const Json& surface, const VertexSource& src, bool flip, const std::string& where);
    const Json* templateOf(const Json& g, const std::string& where) const;
    // Template k read (and triangulated) the first time an instance uses it.
    const TemplateMesh& templateMesh(size_t k, const std::string& where);
    void instance(const Json& g, const VertexSource& src, Target& tgt, const std::string& where);

    const Ctx& c_;
    const Json& templates_;
    const std::vector<glm::dvec3>& templateVertices_;
    Counts& counts_;
    // Scratch for one polygon.
    std::vector<glm::dvec3> pts_;
    std::vector<uint32_t> sizes_;
    std::vector<int64_t> remap_;
    std::vector<std::optional<TemplateMesh>> templateMeshes_;  // by template index
};

}  // namespace vedute::models::cityjson
