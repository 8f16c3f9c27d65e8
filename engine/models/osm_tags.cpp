#include "models/osm_tags.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace vedute::models::osm {

namespace {

// A number at the start of s; rest receives what follows.
std::optional<double> leadingNumber(const std::string& s, std::string& rest) {
    std::string t = s;
    if (t.find('.') == std::string::npos) std::replace(t.begin(), t.end(), ',', '.');  // "12,5"
    const char* b = t.c_str();
    char* end = nullptr;
    const double v = std::strtod(b, &end);
    if (end == b || !std::isfinite(v)) return std::nullopt;
    rest = trim(std::string(end));
    return v;
}

}  // namespace

std::string trim(std::string s) {
    auto sp = [](unsigned char c) { return std::isspace(c) != 0; };
    while (!s.empty() && sp(static_cast<unsigned char>(s.back()))) s.pop_back();
    size_t k = 0;
    while (k < s.size() && sp(static_cast<unsigned char>(s[k]))) ++k;
    return s.substr(k);
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool isBuildingValue(const Tags& t, const char* key) {
    auto it = t.find(key);
    return it != t.end() && !it->second.empty() && lower(it->second) != "no";
}

std::optional<double> parseLength(const std::string& raw) {
    std::string rest;
    auto v = leadingNumber(trim(raw), rest);
    if (!v) return std::nullopt;
    rest = lower(rest);
    double m;
    if (rest.empty() || rest == "m" || rest == "meter" || rest == "meters" || rest == "metre" || rest == "metres") {
        m = *v;
    } else if (rest == "ft" || rest == "feet" || rest == "foot" || rest == "'") {
        m = *v * 0.3048;
    } else if (rest[0] == '\'') {  // feet and inches
        std::string inchRest;
        auto inches = leadingNumber(rest.substr(1), inchRest);
        if (!inches || (inchRest != "\"" && inchRest != "in" && !inchRest.empty())) return std::nullopt;
        m = *v * 0.3048 + *inches * 0.0254;
    } else {
        return std::nullopt;
    }
    if (!(m >= 0.0) || m > 2000.0) return std::nullopt;
    return m;
}

std::optional<double> parseCount(const std::string& raw) {
    std::string rest;
    auto v = leadingNumber(trim(raw), rest);
    if (!v || !rest.empty() || *v < 0.0 || *v > 500.0) return std::nullopt;
    return *v;
}

std::optional<std::string> tag(const Tags& t, const char* k) {
    auto it = t.find(k);
    if (it == t.end() || trim(it->second).empty()) return std::nullopt;
    return it->second;
}

Heights readHeights(const Tags& t, size_t& badTags) {
    auto read = [&](const char* k, std::optional<double> (*parse)(const std::string&)) -> std::optional<double> {
        auto v = tag(t, k);
        if (!v) return std::nullopt;
        auto m = parse(*v);
        if (!m) ++badTags;
        return m;
    };
    Heights h;
    h.height = read("height", parseLength);
    h.levels = read("building:levels", parseCount);
    h.minHeight = read("min_height", parseLength);
    h.minLevel = read("building:min_level", parseCount);
    h.roofHeight = read("roof:height", parseLength);
    h.roofLevels = read("roof:levels", parseCount);
    return h;
}

}  // namespace vedute::models::osm
