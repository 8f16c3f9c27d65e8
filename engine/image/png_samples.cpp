#include "image/png_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedute::image::png {

namespace {

// OpenImageIO's PNG associateAlpha: integer premultiplication for files
// without a gamma of their own, through gamma otherwise.
template <class T>
void associate(T* data, size_t pixels, int channels, int alpha, float gamma) {
    const T max = std::numeric_limits<T>::max();
    for (size_t x = 0; x < pixels; ++x, data += channels) {
        if (gamma == 1.0f) {
            for (int c = 0; c < channels; ++c)
                if (c != alpha) data[c] = T((unsigned(data[c]) * data[alpha]) / max);
        } else {
            const float invMax = float(1.0 / max);
            const float a = std::pow(float(data[alpha]) * invMax, gamma);
            for (int c = 0; c < channels; ++c)
                if (c != alpha) data[c] = static_cast<T>(float(data[c]) * a);
        }
    }
}

template <class T>
void toFloat(const T* s, size_t count, float* out) {
    const float scale = 1.0f / float(std::numeric_limits<T>::max());
    for (size_t i = 0; i < count; ++i) out[i] = float(s[i]) * scale;
}

}  // namespace

void associateAlpha(const PngInfo& info, void* rows, size_t pixels) {
    const int alpha = info.alphaChannel();
    if (alpha < 0) return;
    if (info.bitDepth == 16)
        associate(static_cast<uint16_t*>(rows), pixels, info.channels, alpha, info.gamma);
    else
        associate(static_cast<uint8_t*>(rows), pixels, info.channels, alpha, info.gamma);
}

void samplesToFloat(const PngInfo& info, const void* samples, size_t count, float* out) {
    if (info.bitDepth == 16)
        toFloat(static_cast<const uint16_t*>(samples), count, out);
    else
        toFloat(static_cast<const uint8_t*>(samples), count, out);
}

void samplesTo8(const PngInfo& info, const void* samples, size_t count, uint8_t* out) {
    if (info.bitDepth != 16) {
        std::copy_n(static_cast<const uint8_t*>(samples), count, out);
        return;
    }
    // Through float, rounded half up, as OpenImageIO converted 16 to 8 bits.
    const auto* s = static_cast<const uint16_t*>(samples);
    const float scale = 1.0f / 65535.0f;
    for (size_t i = 0; i < count; ++i) {
        const float f = float(s[i]) * scale;
        out[i] = uint8_t(std::clamp(f * 255.0f + 0.5f, 0.0f, 255.0f));
    }
}

}  // namespace vedute::image::png
