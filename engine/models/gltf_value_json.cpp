#include "models/gltf_value_json.hpp"

#include <cstdio>
#include <cstdlib>

namespace vedute::models::gltf {

OrderedJson toJson(const tinygltf::Value& v) {
    if (v.IsBool()) return v.Get<bool>();
    if (v.IsInt()) return v.Get<int>();
    if (v.IsReal()) return v.Get<double>();
    if (v.IsString()) return v.Get<std::string>();
    if (v.IsArray()) {
        OrderedJson a = OrderedJson::array();
        for (size_t i = 0; i < v.ArrayLen(); ++i) a.push_back(toJson(v.Get(int(i))));
        return a;
    }
    if (v.IsObject()) {
        OrderedJson o = OrderedJson::object();
        for (const std::string& k : v.Keys()) o[k] = toJson(v.Get(k));
        return o;
    }
    if (v.IsBinary()) return "(binary)";
    return nullptr;
}

std::string jsonText(const OrderedJson& v) {
    if (v.is_string()) return v.get<std::string>();
    return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

const tinygltf::Value& member(const tinygltf::Value& v, const char* key) {
    static const tinygltf::Value none;
    return v.IsObject() ? v.Get(key) : none;
}

double shortestFloat(float f) {
    char text[32];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, double(f));
        if (std::strtof(text, nullptr) == f) return std::strtod(text, nullptr);
    }
    return double(f);
}

}  // namespace vedute::models::gltf
