// Image files through OpenImageIO: the format follows the extension.
// PNG/JPEG: 8-bit sRGB; TIFF: 16-bit sRGB; EXR: half-float linear RGBA.
#pragma once

#include "render/offscreen_target.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vedute::io {

// Throws vedute::Error (exit code kExitOutput) naming the path when the
// extension is unknown or the file can't be written. Writes to a temporary
// file beside `path` and renames it, so no half-written image is left.
void writeImage(const std::string& path, const render::ImageRGBA& img);

// Checks, before any expensive work, that `path` has a known image extension
// and its folder exists and is writable.
void checkImageOutput(const std::string& path);

// 8-bit sRGB RGB pixels (what PNG/JPEG get), row-major, top row first.
struct Image8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgb;
    const uint8_t* at(uint32_t x, uint32_t y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};
Image8 toSrgb8(const render::ImageRGBA& img);
// Reads any image OpenImageIO can read into 8-bit RGB.
Image8 readImage8(const std::string& path);
void writeImage8(const std::string& path, const Image8& img);

float linearToSrgb(float c);

}  // namespace vedute::io
