#include "models/cityjson_reader.hpp"

#include "models/cityjson_attributes.hpp"
#include "models/cityjson_lod.hpp"
#include "models/cityjson_mesh.hpp"
#include "models/cityjson_semantics.hpp"

#include <algorithm>
#include <cmath>

namespace vedute::models::cityjson {

Reader::Reader(const std::string& path, const LoadOptions& opts, size_t fileBytes) : c_{path}, opts_(opts) {
    // Output budget: templates and instances can make a small file expand
    // without bound; real models stay far below 8 triangles a byte.
    counts_.maxTriangles = std::max<size_t>(1'000'000, 8 * fileBytes);
}

void Reader::header(const Json& doc, const std::string& where) {
    if (!doc.is_object()) c_.fail("not a CityJSON file: the top level is not an object", where);
    auto type = doc.find("type");
    if (type == doc.end() || !type->is_string())
        c_.fail("not a CityJSON file: no \"type\": \"CityJSON\"", where);
    if (*type != "CityJSON") {
        if (*type == "CityJSONFeature") c_.fail("a CityJSONFeature without the CityJSON header before it", where);
        c_.fail("not a CityJSON file: type is \"" + brief(*type) + "\"", where);
    }
    auto version = doc.find("version");
    if (version == doc.end()) c_.fail("no CityJSON version", where);
    const std::string v = version->is_string() ? version->get<std::string>() : brief(*version);
    const bool known = v == "1.0" || v == "1.1" || v == "2.0" || v.rfind("1.0.", 0) == 0 ||
                       v.rfind("1.1.", 0) == 0 || v.rfind("2.0.", 0) == 0;
    if (!known) c_.fail("unsupported CityJSON version " + v + " (1.0, 1.1 and 2.0 are read)", where);
    if (auto t = doc.find("transform"); t != doc.end()) transform(*t, where);
    if (auto t = doc.find("geometry-templates"); t != doc.end() && t->is_object()) {
        if (auto tp = t->find("templates"); tp != t->end() && tp->is_array()) templates_ = *tp;
        if (auto tv = t->find("vertices-templates"); tv != t->end())
            templateVertices_ = readVertices(*tv, false, "vertices-templates", where);
    }
}

// The header's transform: vertices are integers times scale plus translate.
void Reader::transform(const Json& t, const std::string& where) {
    auto vec3 = [&](const char* key, glm::dvec3 fallback) {
        auto it = t.find(key);
        if (it == t.end()) return fallback;
        if (!it->is_array() || it->size() != 3 || !(*it)[0].is_number() || !(*it)[1].is_number() ||
            !(*it)[2].is_number())
            c_.fail(std::string("malformed transform: ") + key + " is not 3 numbers", where);
        glm::dvec3 r((*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>());
        if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z))
            c_.fail(std::string("transform ") + key + " is not finite", where);
        return r;
    };
    scale_ = vec3("scale", glm::dvec3(1.0));
    translate_ = vec3("translate", glm::dvec3(0.0));
}

void Reader::feature(const Json& doc, const std::string& where) {
    if (!doc.is_object()) c_.fail("a CityJSONSeq line is not an object", where);
    auto type = doc.find("type");
    if (type == doc.end() || *type != "CityJSONFeature")
        c_.fail("a CityJSONSeq line is not a CityJSONFeature", where);
    objects(doc, where);
}

void Reader::objects(const Json& doc, const std::string& where) {
    std::vector<glm::dvec3> verts;
    if (auto v = doc.find("vertices"); v != doc.end()) verts = readVertices(*v, true, "vertex", where);
    auto objs = doc.find("CityObjects");
    if (objs == doc.end()) {
        if (doc.value("type", "") == "CityJSONFeature") c_.fail("a CityJSONFeature without CityObjects", where);
        return;  // a header that leaves it out; nothing drawn says so at the end
    }
    if (!objs->is_object()) c_.fail("CityObjects is not an object", where);
    counts_.objectCount += objs->size();
    std::vector<Drawn> drawn;
    for (auto it = objs->begin(); it != objs->end(); ++it)
        if (auto lod = objectLod(it.key(), it.value(), *objs, where)) drawn.push_back({&it.key(), &it.value(), *lod});
    checkInstances(drawn, where);
    VertexSource src;
    src.verts = &verts;
    for (const Drawn& d : drawn) object(*d.id, *d.obj, d.lod, src, where);
}

LoadedModel Reader::finish() {
    LoadedModel model = buildModel(c_, meshes_, counts_, opts_);
    attributes_.shrink();
    model.attributes = std::move(attributes_);
    return model;
}

std::vector<glm::dvec3> Reader::readVertices(const Json& arr, bool transformed, const char* what,
                                             const std::string& where) const {
    if (!arr.is_array()) c_.fail(std::string(what) + " list is not an array", where);
    std::vector<glm::dvec3> out;
    out.reserve(arr.size());
    for (size_t i = 0; i < arr.size(); ++i) {
        const Json& v = arr[i];
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
            c_.fail(std::string(what) + " " + std::to_string(i) + " is not 3 numbers", where);
        glm::dvec3 p(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
        if (transformed) p = p * scale_ + translate_;
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            c_.fail(std::string(what) + " " + std::to_string(i) + " is not finite", where);
        out.push_back(p);
    }
    return out;
}

std::vector<double> Reader::surfaceLods(const Json& geo, const std::string& where) {
    std::vector<double> lods;
    for (const Json& g : geo) {
        if (!g.is_object()) c_.fail("malformed geometry: not an object", where);
        if (isSurfaceType(g.value("type", ""))) lods.push_back(geometryLod(g, templates_));
        else ++counts_.skippedTypes[g.value("type", "(no type)")];
    }
    return lods;
}

std::string Reader::objectWhere(const std::string& id, const std::string& where) {
    return (where.empty() ? std::string() : where + ", ") + "CityObject '" + id + "'";
}

std::optional<double> Reader::objectLod(const std::string& id, const Json& obj, const Json& all,
                                        const std::string& where) {
    if (!obj.is_object()) c_.fail("CityObject is not an object", objectWhere(id, where));
    auto geo = obj.find("geometry");
    if (geo == obj.end()) return std::nullopt;
    if (!geo->is_array()) c_.fail("malformed CityObject: geometry is not an array", objectWhere(id, where));
    if (geo->empty()) return std::nullopt;
    ++counts_.withGeometry;
    const std::vector<double> lods = surfaceLods(*geo, objectWhere(id, where));
    if (lods.empty()) return std::nullopt;
    const double lod = chooseLod(lods, opts_.lod);
    counts_.lods.insert(lods.begin(), lods.end());
    if (opts_.lod >= 0 && std::floor(lod) != opts_.lod) ++counts_.otherLodObjects;
    // An LoD0 footprint over children with solids (3D BAG) is drawn by them.
    if (lod >= 0.0 && lod < 1.0 && opts_.lod != 0 && childHasSolidLod(obj, all, templates_)) return std::nullopt;
    return lod;
}

void Reader::checkInstances(const std::vector<Drawn>& drawn, const std::string& where) {
    size_t total = counts_.triangles;
    bool any = false;
    for (const Drawn& d : drawn) {
        const Json& geo = d.obj->at("geometry");
        for (size_t k = 0; k < geo.size(); ++k) {
            const Json& g = geo[k];
            if (g.value("type", "") != "GeometryInstance" || geometryLod(g, templates_) != d.lod) continue;
            total += geometry_.instanceTriangles(g, objectWhere(*d.id, where) + ", geometry " + std::to_string(k));
            any = true;
        }
    }
    if (any && total > counts_.maxTriangles)
        c_.fail("geometry instances would make " + std::to_string(total) + " triangles, more than " +
                    std::to_string(counts_.maxTriangles) + " for a file of this size (templates or instances repeated "
                    "too often)",
                where);
}

void Reader::object(const std::string& id, const Json& obj, double lod, const VertexSource& src,
                    const std::string& where) {
    const Json& geo = obj.at("geometry");
    ObjectMesh om;
    om.name = id;
    const std::string type = obj.value("type", "");
    const bool building = isBuildingType(type);
    Target tgt{om, building ? std::nullopt : landClass(type)};
    for (size_t k = 0; k < geo.size(); ++k) {
        const Json& g = geo[k];
        if (!isSurfaceType(g.value("type", "")) || geometryLod(g, templates_) != lod) continue;
        geometry_.geometry(g, src, false, tgt, objectWhere(id, where) + ", geometry " + std::to_string(k), true);
        if (!building && g.contains("semantics")) om.refineEdges = true;
    }
    if (building) om.refineEdges = true;
    if (om.indices.empty()) {
        ++counts_.emptyObjects;
        return;
    }
    meshes_.push_back(std::move(om));
    counts_.badAttributes += appendAttributes(obj, attributes_);
}

}  // namespace vedute::models::cityjson
