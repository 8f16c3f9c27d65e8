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
