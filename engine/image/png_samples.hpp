// PNG samples turned into what callers get, computed the way OpenImageIO
// 2.4 computed them, so the values read back did not change when PNG moved
// off OpenImageIO: float = sample * (1 / max), 16 to 8 bits through that
// float, and (unless straight alpha is asked for) colour premultiplied by
// alpha in the file's integers.
#pragma once

#include "image/png_file.hpp"

#include <cstddef>
#include <cstdint>

namespace vedute::image::png {

// Premultiplies `pixels` PNG pixels of `rows` (info's layout) in place.
void associateAlpha(const PngInfo& info, void* rows, size_t pixels);

// `count` samples of info's bit depth to floats in [0, 1].
void samplesToFloat(const PngInfo& info, const void* samples, size_t count, float* out);

// `count` samples of info's bit depth to 8 bits.
void samplesTo8(const PngInfo& info, const void* samples, size_t count, uint8_t* out);

}  // namespace vedute::image::png
