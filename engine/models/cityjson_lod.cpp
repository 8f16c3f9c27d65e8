#include "models/cityjson_lod.hpp"

#include "models/cityjson_semantics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace vedute::models::cityjson {

double parseLod(const Json& g) {
    auto it = g.find("lod");
    if (it == g.end()) return -1.0;
    if (it->is_number()) return it->get<double>();
    if (it->is_string()) {
        const std::string& s = it->get_ref<const std::string&>();
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() && *end == '\0' && std::isfinite(v)) return v;
    }
    return -1.0;
}

double geometryLod(const Json& g, const Json& templates) {
    double lod = parseLod(g);
    if (lod < 0.0 && g.value("type", "") == "GeometryInstance") {
        auto t = g.find("template");
        if (t != g.end() && t->is_number_integer()) {
            const int64_t k = t->get<int64_t>();
            if (k >= 0 && static_cast<size_t>(k) < templates.size() && templates[static_cast<size_t>(k)].is_object())
                lod = parseLod(templates[static_cast<size_t>(k)]);
        }
    }
    return lod;
}

double chooseLod(const std::vector<double>& lods, int wantLod) {
    double best = -std::numeric_limits<double>::infinity();
    if (wantLod < 0) {
        for (double l : lods) best = std::max(best, l);
        return best;
    }
    const double want = wantLod;
    for (double l : lods)
        if (std::floor(l) == want) best = std::max(best, l);
    if (best > -std::numeric_limits<double>::infinity()) return best;
    for (double l : lods)
        if (l < want) best = std::max(best, l);
    if (best > -std::numeric_limits<double>::infinity()) return best;
    best = std::numeric_limits<double>::infinity();
    for (double l : lods) best = std::min(best, l);
    return best;
}

bool childHasSolidLod(const Json& obj, const Json& all, const Json& templates) {
    auto ch = obj.find("children");
    if (ch == obj.end() || !ch->is_array()) return false;
    for (const Json& id : *ch) {
        if (!id.is_string()) continue;
        auto c = all.find(id.get<std::string>());
        if (c == all.end() || !c->is_object()) continue;
        auto geo = c->find("geometry");
        if (geo == c->end() || !geo->is_array()) continue;
        for (const Json& g : *geo)
            if (g.is_object() && isSurfaceType(g.value("type", "")) && geometryLod(g, templates) >= 1.0) return true;
    }
    return false;
}

}  // namespace vedute::models::cityjson
