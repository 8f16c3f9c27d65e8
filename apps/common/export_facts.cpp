#include "common/export_facts.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace vedute::cli {

namespace {

// The first of `keys` the object has.
std::string_view firstOf(const models::ObjectAttributes& a, size_t object, std::initializer_list<std::string_view> keys) {
    for (std::string_view k : keys)
        if (std::string_view v = a.find(object, k); !v.empty()) return v;
    return {};
}

float heightOf(std::string_view text) {
    float v = -1.0f;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    return r.ec == std::errc() && std::isfinite(v) && v >= 0.0f ? v : -1.0f;
}

}  // namespace

std::vector<models::ObjectFacts> exportFacts(const LoadedScene& scene) {
    std::vector<models::ObjectFacts> facts(scene.mesh.buildings.size());
    for (size_t i = 0; i < facts.size(); ++i) {
        if (i < scene.buildings.size()) {  // the synthetic city's buildings
            facts[i].roof = city::roofStyleName(scene.buildings[i].roof);
            continue;
        }
        if (!scene.isModel || i >= scene.attributes.objects()) continue;
        facts[i].cls = std::string(firstOf(scene.attributes, i, {"class", "type"}));
        facts[i].height = heightOf(firstOf(scene.attributes, i, {"height", "measuredHeight"}));
        facts[i].roof = std::string(firstOf(scene.attributes, i, {"roof", "roofType"}));
    }
    return facts;
}

}  // namespace vedute::cli
