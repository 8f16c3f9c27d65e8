#include "models/cityjson_geometry.hpp"

#include "city/polygon_triangulate.hpp"
#include "models/cityjson_semantics.hpp"

#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace vedute::models::cityjson {

namespace {

using city::SurfaceClass;

// transformationMatrix (16 numbers, row-major) as its linear part and its
// translation.
void instanceMatrix(const Ctx& c, const Json& mj, glm::dmat3& m, glm::dvec3& offset, const std::string& where) {
    if (!mj.is_array() || mj.size() != 16)
        c.fail("malformed GeometryInstance: transformationMatrix is not 16 numbers", where);
    double v[16];
    for (int k = 0; k < 16; ++k) {
        if (!mj[k].is_number()) c.fail("malformed GeometryInstance: transformationMatrix is not 16 numbers", where);
        v[k] = mj[k].get<double>();
        if (!std::isfinite(v[k])) c.fail("GeometryInstance transformationMatrix is not finite", where);
    }
    // Row-major: row r is v[4r .. 4r+3]; glm is column-major (m[col][row]).
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) m[col][r] = v[4 * r + col];
    offset = glm::dvec3(v[3], v[7], v[11]);
}

}  // namespace

glm::dvec3 GeometryReader::vertex(const Json& idx, const VertexSource& src, const std::string& where) const {
    if (!idx.is_number_integer())
        c_.fail(std::string(src.what) + " index " + brief(idx) +
                    " is not an integer",
                where);
    const int64_t i = idx.is_number_unsigned() ? static_cast<int64_t>(std::min<uint64_t>(idx.get<uint64_t>(), INT64_MAX))
                                               : idx.get<int64_t>();
    const size_t n = src.verts->size();
    if (i < 0 || static_cast<uint64_t>(i) >= n)
        c_.fail(std::string(src.what) + " index " + std::to_string(i) + " out of range (" + std::to_string(n) +
                    " vertices)",
                where);
    const glm::dvec3 p = (*src.verts)[static_cast<size_t>(i)];
    return src.instanced ? src.m * p + src.offset : p;
}

const Json& GeometryReader::array(const Json& j, const char* what, const std::string& where) const {
    if (!j.is_array()) c_.fail(std::string("malformed geometry: ") + what + " is not an array", where);
    return j;
}

void GeometryReader::readRings(const Json& surface, const VertexSource& src, bool flip, const std::string& where) {
    array(surface, "a surface", where);
    pts_.clear();
    sizes_.clear();
    for (const Json& ring : surface) {
        array(ring, "a ring", where);
        const size_t start = pts_.size();
        for (const Json& idx : ring) pts_.push_back(vertex(idx, src, where));
        if (flip) std::reverse(pts_.begin() + static_cast<std::ptrdiff_t>(start), pts_.end());
        sizes_.push_back(static_cast<uint32_t>(pts_.size() - start));
    }
}

void GeometryReader::polygon(const Json& surface, const VertexSource& src, bool flip, std::optional<SurfaceClass> sem,
                             Target& tgt, const std::string& where) {
    readRings(surface, src, flip, where);
    if (sizes_.empty()) {
        if (tgt.record) tgt.record->add({}, 0, city::Triangulation{}, sem);  // degenerate in every instance
        else ++counts_.degenerate;
        return;
    }
    const city::Triangulation tri = city::triangulatePolygon(pts_, sizes_);
    if (tgt.record) {
        tgt.record->add(pts_, sizes_[0], tri, sem);
        return;
    }
    if (tri.status == city::TriangulateStatus::Degenerate) {
        ++counts_.degenerate;
        return;
    }
    if (tri.status == city::TriangulateStatus::Partial) ++counts_.partial;
    const glm::vec3 n(tri.normal);
    counts_.triangles += tri.triangles.size() / 3;
    if (counts_.triangles > counts_.maxTriangles)
        c_.fail("more than " + std::to_string(counts_.maxTriangles) + " triangles for a file of this size (templates or "
                "instances repeated too often)", where);
    appendPolygon(tgt.om, pts_, tri.triangles, n, faceClass(n, sem, tgt.land), false, remap_);
}

void GeometryReader::geometry(const Json& g, const VertexSource& src, bool flip, Target& tgt, const std::string& where,
                              bool allowInstance) {
    if (!g.is_object()) c_.fail("malformed geometry: not an object", where);
    auto typeIt = g.find("type");
    if (typeIt == g.end() || !typeIt->is_string()) c_.fail("malformed geometry: no type", where);
    const std::string& type = typeIt->get_ref<const std::string&>();
    if (!isSurfaceType(type)) {
        if (tgt.record) tgt.record->skippedType = type;  // counted per instance
        else ++counts_.skippedTypes[type];
        return;
    }
    if (type == "GeometryInstance") {
        if (!allowInstance) c_.fail("malformed geometry: a template is itself a GeometryInstance", where);
        instance(g, src, tgt, where);
        return;
    }
    auto bIt = g.find("boundaries");
    if (bIt == g.end()) c_.fail("malformed geometry: no boundaries", where);
    const Json& b = array(*bIt, "boundaries", where);
    const Json* surfaces = nullptr;
    const Json* values = nullptr;
    if (auto s = g.find("semantics"); s != g.end() && s->is_object()) {
        if (auto sf = s->find("surfaces"); sf != s->end()) surfaces = &*sf;
        if (auto v = s->find("values"); v != s->end()) values = &*v;
    }
    auto shell = [&](const Json& sh, const Json* shellValues) {
        array(sh, "a shell", where);
        for (size_t k = 0; k < sh.size(); ++k) polygon(sh[k], src, flip, semantic(element(shellValues, k), surfaces), tgt, where);
    };
    auto solid = [&](const Json& so, const Json* solidValues) {
        array(so, "a solid", where);
        for (size_t s = 0; s < so.size(); ++s) shell(so[s], element(solidValues, s));
    };
    if (type == "MultiSurface" || type == "CompositeSurface") {
        shell(b, values);
    } else if (type == "Solid") {
        solid(b, values);
    } else {  // MultiSolid, CompositeSolid
        for (size_t s = 0; s < b.size(); ++s) solid(b[s], element(values, s));
    }
}

const Json* GeometryReader::templateOf(const Json& g, const std::string& where) const {
    auto t = g.find("template");
    if (t == g.end() || !t->is_number_integer()) c_.fail("malformed GeometryInstance: no template index", where);
    const int64_t k = t->get<int64_t>();
    if (k < 0 || static_cast<size_t>(k) >= templates_.size())
        c_.fail("template index " + std::to_string(k) + " out of range (" + std::to_string(templates_.size()) +
                    " geometry-templates)",
                where);
    return &templates_[static_cast<size_t>(k)];
}

const TemplateMesh& GeometryReader::templateMesh(size_t k, const std::string& where) {
    if (templateMeshes_.size() < templates_.size()) templateMeshes_.resize(templates_.size());
    if (!templateMeshes_[k]) {
        TemplateMesh tm;
        ObjectMesh unused;
        Target rec{unused, std::nullopt, &tm};
        VertexSource src;
        src.verts = &templateVertices_;
        src.what = "template vertex";
        geometry(templates_[k], src, false, rec, where + ", template " + std::to_string(k), false);
        templateMeshes_[k] = std::move(tm);
    }
    return *templateMeshes_[k];
}

size_t GeometryReader::instanceTriangles(const Json& g, const std::string& where) {
    const Json* tpl = templateOf(g, where);
    const TemplateMesh& tm = templateMesh(static_cast<size_t>(tpl - &templates_[0]), where);
    return tm.skippedType.empty() ? tm.triangles() : 0;
}

void GeometryReader::instance(const Json& g, const VertexSource& src, Target& tgt, const std::string& where) {
    const Json* tpl = templateOf(g, where);
    auto b = g.find("boundaries");
    if (b == g.end() || !b->is_array() || b->size() != 1)
        c_.fail("malformed GeometryInstance: boundaries is not one reference point", where);
    const glm::dvec3 ref = vertex((*b)[0], src, where);
    glm::dmat3 m(1.0);
    glm::dvec3 offset(0.0);
    if (auto mIt = g.find("transformationMatrix"); mIt != g.end()) instanceMatrix(c_, *mIt, m, offset, where);
    const auto k = static_cast<size_t>(tpl - &templates_[0]);
    const TemplateMesh& tm = templateMesh(k, where);
    if (!tm.skippedType.empty()) {
        ++counts_.skippedTypes[tm.skippedType];
        return;
    }
    // Refused before it is built: the template's triangles are known.
    const size_t total = counts_.triangles + tm.triangles();
    if (total > counts_.maxTriangles)
        c_.fail("instances of template " + std::to_string(k) + " (" + std::to_string(tm.triangles()) +
                    " triangles each) reach " + std::to_string(total) + " triangles, more than " +
                    std::to_string(counts_.maxTriangles) + " for a file of this size (templates or instances repeated "
                    "too often)",
                where);
    VertexSource inst;
    inst.m = m;
    inst.offset = offset + ref;
    placeTemplate(tm, inst, glm::determinant(m) < 0.0, tgt.land, tgt.om, counts_);
}

}  // namespace vedute::models::cityjson
