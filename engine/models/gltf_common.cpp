#include "models/gltf_common.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cctype>

namespace vedute::models::gltf {

std::string oneLine(std::string s) {
    for (char& ch : s)
        if (ch == '\n' || ch == '\r' || ch == '\t') ch = ' ';
    std::string out;
    out.reserve(s.size());
    for (char ch : s) {
        if (ch == ' ' && (out.empty() || out.back() == ' ')) continue;
        out += ch;
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
    return out;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    return s;
}

void Ctx::fail(const std::string& what, const std::string& where) const {
    std::string m = file + ": " + what;
    if (!where.empty()) m += " (" + where + ")";
    throw Error(oneLine(m), kExitUsage);
}

}  // namespace vedute::models::gltf
