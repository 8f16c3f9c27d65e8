// Strict JSON reading for style and camera path files: every error names the
// file and the JSON pointer of the offending key ("pencil.json: /tone/levels:
// ..."). Also the nesting-depth check every JSON reader runs first.
#pragma once

#include <nlohmann/json.hpp>

#include <glm/vec3.hpp>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>

namespace vedute::json_checks {

using nlohmann::json;

struct Ctx {
    std::string origin;  // the file (or built-in style) being read
    [[noreturn]] void fail(const std::string& path, const std::string& why) const;
};

// Deepest [ / { nesting any JSON we read may have. The parsers we use
// (nlohmann, tinygltf) recurse once per level, so a file of a few KB with
// thousands of levels overflows the stack; real glTF and CityJSON files nest
// fewer than 20 levels.
inline constexpr int kMaxJsonDepth = 512;

// Byte offset of the first [ or { that opens level maxDepth + 1 (brackets
// inside strings not counted), or std::string_view::npos. One pass, no
// recursion; does not validate the JSON otherwise. Several top-level values
// (CityJSONSeq) each start again from depth 0.
size_t findJsonDepthExcess(std::string_view text, int maxDepth = kMaxJsonDepth);

// Throws vedute::Error (kExitUsage) "<file>: JSON nested deeper than <N>
// levels (<part>, line L, column C)" when text nests deeper than maxDepth.
// Run it before any recursive parser sees the text. `part` names a piece of
// the file (e.g. "GLB JSON chunk", whose lines count from the chunk's start).
void checkJsonDepth(std::string_view text, const std::string& file, int maxDepth = kMaxJsonDepth,
                    const std::string& part = {});

// Parses text or throws "origin: malformed JSON: parse error at ..." (one line).
// Checks the depth first (checkJsonDepth).
json parse(const std::string& text, const std::string& origin);
const char* typeName(const json& j);
// Fails on any key of obj not in keys (and when obj is not an object).
void allowKeys(const Ctx& c, const json& obj, const std::string& path, std::initializer_list<const char*> keys);
float number(const Ctx& c, const json& j, const std::string& path, float lo, float hi);
bool boolean(const Ctx& c, const json& j, const std::string& path);
std::string string(const Ctx& c, const json& j, const std::string& path);
// "#rrggbb" or [r, g, b] in 0..1, sRGB, or {"linear": [r, g, b]}; returned linear.
glm::vec3 color(const Ctx& c, const json& j, const std::string& path);
float srgbToLinear(float c);

}  // namespace vedute::json_checks
