#include "models/cityjson_attributes.hpp"

namespace vedute::models::cityjson {

namespace {

// "a, b, c" from an array of id strings; false when it is not one.
bool idList(const Json& v, std::string& out) {
    if (!v.is_array()) return false;
    out.clear();
    for (const Json& id : v) {
        if (!id.is_string()) return false;
        if (!out.empty()) out += ", ";
        out += id.get_ref<const std::string&>();
    }
    return true;
}

}  // namespace

std::string valueText(const Json& v) {
    if (v.is_string()) return v.get<std::string>();
    return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

size_t appendAttributes(const Json& obj, ObjectAttributes& out) {
    out.beginObject();
    size_t bad = 0;
    if (auto t = obj.find("type"); t != obj.end()) out.add("type", valueText(*t));
    std::string ids;
    for (const char* key : {"parents", "children"}) {
        auto it = obj.find(key);
        if (it == obj.end()) continue;
        if (idList(*it, ids)) out.add(key, ids);
        else ++bad;
    }
    auto attrs = obj.find("attributes");
    if (attrs == obj.end()) return bad;
    if (!attrs->is_object()) return bad + 1;
    for (auto it = attrs->begin(); it != attrs->end(); ++it) out.add(it.key(), valueText(it.value()));
    return bad;
}

}  // namespace vedute::models::cityjson
