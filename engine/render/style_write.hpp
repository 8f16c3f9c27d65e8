// Writes a Style as the documented style JSON (README, Styles), every key
// explicit: parseStyle(writeStyle(s)) gives s back field by field, so a
// style saved from the viewer's panel loads back to the same image.
#pragma once

#include "render/style.hpp"

#include <string>

namespace vedute::render {

// Numbers as the shortest decimal that reads back as the same float;
// colours as "#rrggbb" when 8 bits hold them exactly, else [r, g, b] sRGB
// that reads back to the same linear floats, else {"linear": [r, g, b]}. Stroke image paths are
// written absolute (the file may be saved elsewhere than it was loaded from).
std::string writeStyle(const Style& s);

// writeStyle to a file: a temporary file beside it, renamed, so a watcher
// never reads half a file. Throws vedute::Error naming the file.
void saveStyle(const Style& s, const std::string& path);

}  // namespace vedute::render
