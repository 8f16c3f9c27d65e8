// Images in memory, free of Vulkan: what a render target reads back and what
// image files hold, so image I/O and its users need no GPU headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vedute::image {

struct ImageRGBA {
    uint32_t width = 0, height = 0;
    std::vector<float> pixels;  // linear RGBA, row-major, top row first
    const float* at(uint32_t x, uint32_t y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

// 8-bit sRGB RGB pixels (what PNG/JPEG get), row-major, top row first.
struct Image8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgb;
    const uint8_t* at(uint32_t x, uint32_t y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

}  // namespace vedute::image
