#include "models/cityjson_common.hpp"

#include "core/error.hpp"

namespace vedute::models::cityjson {

void Ctx::fail(const std::string& what, const std::string& where) const {
    throw Error(path + ": " + what + (where.empty() ? std::string() : " (" + where + ")"));
}

std::string brief(const Json& j) {
    if (!j.is_primitive()) return std::string("(") + j.type_name() + ")";
    std::string s = j.is_string() ? j.get<std::string>() : j.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

void appendPolygon(ObjectMesh& om, std::span<const glm::dvec3> pts, std::span<const uint32_t> triangles,
                   glm::vec3 normal, city::SurfaceClass cls, bool reversed, std::vector<int64_t>& remap) {
    remap.assign(pts.size(), -1);
    for (size_t i = 0; i + 2 < triangles.size(); i += 3) {
        const uint32_t corners[3] = {triangles[i], triangles[reversed ? i + 2 : i + 1],
                                     triangles[reversed ? i + 1 : i + 2]};
        for (uint32_t k : corners) {
            if (remap[k] < 0) {
                remap[k] = static_cast<int64_t>(om.pos.size());
                om.pos.push_back(pts[k]);
                om.normal.push_back(normal);
                om.cls.push_back(cls);
            }
            om.indices.push_back(static_cast<uint32_t>(remap[k]));
        }
    }
}

std::string Counts::skippedSummary() const {
    size_t n = 0;
    std::string names;
    for (const auto& [t, c] : skippedTypes) {
        n += c;
        names += (names.empty() ? "" : ", ") + t;
    }
    return std::to_string(n) + " geometries not drawn (no surfaces): " + names;
}

}  // namespace vedute::models::cityjson
