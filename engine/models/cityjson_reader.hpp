// A CityJSON document, or a CityJSONSeq header and its features, read into
// objects: the header's version, transform and geometry templates; every
// CityObject with drawable geometry one object (BuildingParts objects of
// their own), drawn at the chosen LoD. Internal to engine/models.
#pragma once

#include "models/cityjson_common.hpp"
#include "models/cityjson_geometry.hpp"
#include "models/model.hpp"
#include "models/object_attributes.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vedute::models::cityjson {

class Reader {
public:
    Reader(const std::string& path, const LoadOptions& opts, size_t fileBytes);
    Reader(const Reader&) = delete;  // geometry_ refers to the members
    Reader& operator=(const Reader&) = delete;

    // The CityJSON document itself or a CityJSONSeq header.
    void header(const Json& doc, const std::string& where);
    // One CityJSONSeq line after the header.
    void feature(const Json& doc, const std::string& where);
    // CityObjects with the document's vertices.
    void objects(const Json& doc, const std::string& where);
    // Everything read, as the loaded model.
    LoadedModel finish();

private:
    void transform(const Json& t, const std::string& where);
    std::vector<glm::dvec3> readVertices(const Json& arr, bool transformed, const char* what,
                                         const std::string& where) const;
    // An object to draw, at its LoD.
    struct Drawn {
        const std::string* id;
        const Json* obj;
        double lod;
    };
    static std::string objectWhere(const std::string& id, const std::string& where);
    // The LoD obj is drawn at; nullopt: nothing to draw (counted).
    std::optional<double> objectLod(const std::string& id, const Json& obj, const Json& all,
                                    const std::string& where);
    // Fails before anything is built when the drawn objects' geometry
    // instances alone would exceed the triangle budget.
    void checkInstances(const std::vector<Drawn>& drawn, const std::string& where);
    void object(const std::string& id, const Json& obj, double lod, const VertexSource& src, const std::string& where);
    // The LoDs of obj's surface geometries (others counted as skipped).
    std::vector<double> surfaceLods(const Json& geo, const std::string& where);

    Ctx c_;
    LoadOptions opts_;
    Counts counts_;
    glm::dvec3 scale_{1.0}, translate_{0.0};
    Json templates_ = Json::array();
    std::vector<glm::dvec3> templateVertices_;
    std::vector<ObjectMesh> meshes_;
    ObjectAttributes attributes_;  // per entry of meshes_
    GeometryReader geometry_{c_, templates_, templateVertices_, counts_};
};

}  // namespace vedute::models::cityjson
