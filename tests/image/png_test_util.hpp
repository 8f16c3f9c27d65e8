// PNG files of every kind for the image tests, written with libpng itself
// (OpenImageIO writes neither palettes, sub-byte grey nor interlacing).
#pragma once

#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace vedute::test {

struct TestPng {
    int width = 0, height = 0;
    int colourType = PNG_COLOR_TYPE_RGB;
    int bitDepth = 8;
    bool interlaced = false;
    std::vector<uint8_t> rows;  // as stored: packed sub-byte samples, 16-bit big-endian
    std::vector<png_color> palette;
    std::vector<uint8_t> paletteAlpha;  // tRNS of a palette
    bool colourKey = false;             // tRNS of grey or RGB: `key` is transparent
    png_color_16 key{};
    double gamma = 0.0;  // > 0: a gAMA chunk (and no sRGB chunk)
    bool srgb = false;   // an sRGB chunk

    int channels() const {
        switch (colourType) {
            case PNG_COLOR_TYPE_GRAY: case PNG_COLOR_TYPE_PALETTE: return 1;
            case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
            case PNG_COLOR_TYPE_RGB: return 3;
            default: return 4;
        }
    }
    size_t rowBytes() const { return (size_t(width) * size_t(channels()) * size_t(bitDepth) + 7) / 8; }
};

namespace png_detail {

struct WriteJob {
    png_structp png;
    png_infop info;
    const TestPng* p;
};

inline void onError(png_structp png, png_const_charp) { png_longjmp(png, 1); }

// Plain C between setjmp and libpng's longjmp: nothing with a destructor.
inline void writeStep(WriteJob* j) {
    const TestPng& p = *j->p;
    png_set_IHDR(j->png, j->info, png_uint_32(p.width), png_uint_32(p.height), p.bitDepth, p.colourType,
                 p.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (!p.palette.empty()) png_set_PLTE(j->png, j->info, p.palette.data(), int(p.palette.size()));
    if (!p.paletteAlpha.empty())
        png_set_tRNS(j->png, j->info, p.paletteAlpha.data(), int(p.paletteAlpha.size()), nullptr);
    if (p.colourKey) png_set_tRNS(j->png, j->info, nullptr, 0, &p.key);
    if (p.gamma > 0.0) png_set_gAMA(j->png, j->info, p.gamma);
    if (p.srgb) png_set_sRGB(j->png, j->info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(j->png, j->info);
    const int passes = png_set_interlace_handling(j->png);
    for (int pass = 0; pass < passes; ++pass)
        for (int y = 0; y < p.height; ++y)
            png_write_row(j->png, p.rows.data() + size_t(y) * p.rowBytes());
    png_write_end(j->png, j->info);
}

inline bool guardedWrite(WriteJob* j) {
    if (setjmp(png_jmpbuf(j->png))) return false;
    writeStep(j);
    return true;
}

}  // namespace png_detail

// Writes `p` to `path`; false if libpng refused.
inline bool writeTestPng(const std::string& path, const TestPng& p) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_detail::onError, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    bool ok = info != nullptr;
    if (ok) {
        png_init_io(png, f);
        png_detail::WriteJob job{png, info, &p};
        ok = png_detail::guardedWrite(&job);
    }
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    return std::fclose(f) == 0 && ok;
}

// Sample `i` of a row-major list of `bitDepth`-bit samples, packed as PNG
// stores them, set to v.
inline void putSample(std::vector<uint8_t>& row, int bitDepth, size_t i, unsigned v) {
    if (bitDepth == 16) {
        row[i * 2] = uint8_t(v >> 8);
        row[i * 2 + 1] = uint8_t(v);
    } else if (bitDepth == 8) {
        row[i] = uint8_t(v);
    } else {
        const size_t bit = i * size_t(bitDepth);
        const int shift = 8 - bitDepth - int(bit % 8);
        row[bit / 8] = uint8_t(row[bit / 8] | (v << shift));
    }
}

}  // namespace vedute::test
