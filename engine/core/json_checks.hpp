// Strict JSON reading for style and camera path files: every error names the
// file and the JSON pointer of the offending key ("pencil.json: /tone/levels:
// ...").
#pragma once

#include <nlohmann/json.hpp>

#include <glm/vec3.hpp>

#include <initializer_list>
#include <string>

namespace vedute::json_checks {

using nlohmann::json;

struct Ctx {
    std::string origin;  // the file (or built-in style) being read
    [[noreturn]] void fail(const std::string& path, const std::string& why) const;
};

// Parses text or throws "origin: malformed JSON: parse error at ..." (one line).
json parse(const std::string& text, const std::string& origin);
const char* typeName(const json& j);
// Fails on any key of obj not in keys (and when obj is not an object).
void allowKeys(const Ctx& c, const json& obj, const std::string& path, std::initializer_list<const char*> keys);
float number(const Ctx& c, const json& j, const std::string& path, float lo, float hi);
bool boolean(const Ctx& c, const json& j, const std::string& path);
std::string string(const Ctx& c, const json& j, const std::string& path);
// "#rrggbb" or [r, g, b] in 0..1, sRGB; returned linear.
glm::vec3 color(const Ctx& c, const json& j, const std::string& path);
float srgbToLinear(float c);

}  // namespace vedute::json_checks
