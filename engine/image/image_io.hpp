// Image files; the format follows the extension.
// PNG/JPEG: 8-bit sRGB; TIFF: 16-bit sRGB; EXR: half-float linear RGBA.
// PNG is read and written in-process through libpng; every other format goes
// through OpenImageIO in libvedute_image_oiio.so, loaded on first use (see
// image/oiio_loader.hpp), so a PNG-only run never maps OpenImageIO.
#pragma once

#include "image/image.hpp"

#include <string>

namespace vedute::image {

// Throws vedute::Error (exit code kExitOutput) naming the path when the
// extension is unknown or the file can't be written. Writes to a temporary
// file beside `path` and renames it, so no half-written image is left.
void writeImage(const std::string& path, const ImageRGBA& img);

// Checks, before any expensive work, that `path` has a known image extension,
// its folder exists and is writable, and (for formats other than PNG) the
// OpenImageIO module loads.
void checkImageOutput(const std::string& path);

// 8-bit sRGB of linear pixels (alpha dropped).
Image8 toSrgb8(const ImageRGBA& img);
// The same from half-float linear RGBA (a render target's read-back), with
// no float copy of the image in between: equal to toSrgb8 of the unpacked
// floats, value for value.
Image8 toSrgb8FromHalf(const uint16_t* rgbaHalf, uint32_t width, uint32_t height);
// Whether `path` names a format written as 8-bit sRGB (PNG, JPEG).
bool isEightBitFormat(const std::string& path);
// Reads an image into 8-bit RGB: PNG through libpng, anything else
// OpenImageIO can read through the module. Colour comes premultiplied by
// alpha where the file has alpha; fewer than three channels repeat the last.
Image8 readImage8(const std::string& path);
void writeImage8(const std::string& path, const Image8& img);

// Whether `path` is read as PNG: a .png name, or a PNG signature inside.
bool isPngFile(const std::string& path);

// The format a file's extension names, for messages ("PNG", "TIFF", "BMP").
std::string formatOf(const std::string& path);

float linearToSrgb(float c);

}  // namespace vedute::image
