// Image files through OpenImageIO: the format follows the extension.
// PNG/JPEG: 8-bit sRGB; TIFF: 16-bit sRGB; EXR: half-float linear RGBA.
#pragma once

#include "image/image.hpp"

#include <string>

namespace vedute::image {

// Throws vedute::Error (exit code kExitOutput) naming the path when the
// extension is unknown or the file can't be written. Writes to a temporary
// file beside `path` and renames it, so no half-written image is left.
void writeImage(const std::string& path, const ImageRGBA& img);

// Checks, before any expensive work, that `path` has a known image extension
// and its folder exists and is writable.
void checkImageOutput(const std::string& path);

// 8-bit sRGB of linear pixels (alpha dropped).
Image8 toSrgb8(const ImageRGBA& img);
// Reads any image OpenImageIO can read into 8-bit RGB.
Image8 readImage8(const std::string& path);
void writeImage8(const std::string& path, const Image8& img);

float linearToSrgb(float c);

}  // namespace vedute::image
