// Loads a Style from JSON. Strict: unknown keys, wrong types and values out
// of range are errors naming the file and the key ("pencil.json: /tone/levels:
// must be 2 or 3 (got 4)").
#pragma once

#include "render/style.hpp"

#include <string>
#include <vector>

namespace vedute::render {

// `spec` is a file path, or the name of a style built into the binary
// (the files of styles/, embedded at build time), e.g. "panorama".
render::Style loadStyle(const std::string& spec);
render::Style parseStyle(const std::string& json, const std::string& origin);
std::vector<std::string> builtinStyleNames();
inline constexpr const char* kDefaultStyle = "panorama";

}  // namespace vedute::render
