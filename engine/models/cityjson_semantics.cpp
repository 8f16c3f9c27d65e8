#include "models/cityjson_semantics.hpp"

#include "models/model.hpp"

namespace vedute::models::cityjson {

using city::SurfaceClass;

SurfaceClass faceClass(glm::vec3 normal, std::optional<SurfaceClass> sem, std::optional<SurfaceClass> land) {
    if (sem) return *sem;
    const SurfaceClass guess = guessSurface(normal);
    return land && guess == SurfaceClass::Roof ? *land : guess;
}

bool isBuildingType(const std::string& t) { return t.rfind("Building", 0) == 0; }

std::optional<SurfaceClass> landClass(const std::string& t) {
    if (t == "Road" || t == "Railway" || t == "TransportSquare" || t == "Waterway") return SurfaceClass::Street;
    if (t == "PlantCover" || t == "SolitaryVegetationObject") return SurfaceClass::Park;
    if (t == "LandUse" || t == "TINRelief") return SurfaceClass::Block;
    if (t == "WaterBody") return SurfaceClass::Square;
    return std::nullopt;
}

std::optional<SurfaceClass> semanticClass(const std::string& t) {
    if (t == "RoofSurface") return SurfaceClass::Roof;
    if (t == "WallSurface") return SurfaceClass::Wall;
    if (t == "Window") return SurfaceClass::Window;
    if (t == "Door") return SurfaceClass::Door;
    if (t == "GroundSurface") return SurfaceClass::Ground;
    return std::nullopt;
}

bool isSurfaceType(const std::string& t) {
    return t == "MultiSurface" || t == "CompositeSurface" || t == "Solid" || t == "MultiSolid" ||
           t == "CompositeSolid" || t == "GeometryInstance";
}

const Json* element(const Json* arr, size_t i) {
    if (!arr || !arr->is_array() || i >= arr->size()) return nullptr;
    const Json& e = (*arr)[i];
    return e.is_null() ? nullptr : &e;
}

std::optional<SurfaceClass> semantic(const Json* value, const Json* surfaces) {
    if (!value || !value->is_number_integer() || !surfaces || !surfaces->is_array()) return std::nullopt;
    const int64_t k = value->get<int64_t>();
    if (k < 0 || static_cast<size_t>(k) >= surfaces->size()) return std::nullopt;
    const Json& s = (*surfaces)[static_cast<size_t>(k)];
    if (!s.is_object()) return std::nullopt;
    auto t = s.find("type");
    if (t == s.end() || !t->is_string()) return std::nullopt;
    return semanticClass(t->get<std::string>());
}

}  // namespace vedute::models::cityjson
