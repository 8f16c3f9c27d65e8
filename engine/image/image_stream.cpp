#include "image/image_stream.hpp"

#include "core/error.hpp"
#include "image/image_io.hpp"
#include "image/oiio_loader.hpp"
#include "image/png_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace vedute::image {

namespace {

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

std::string temporaryBeside(const std::string& path) {
    const fs::path p(path);
    return (p.parent_path() / ("." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + p.extension().string()))
        .string();
}

}  // namespace

ImageStreamWriter::ImageStreamWriter(const std::string& path, uint32_t width, uint32_t height, uint32_t tileSize)
    : path_(path), tmp_(temporaryBeside(path)), width_(width), height_(height), tile_(tileSize) {
    checkImageOutput(path);
    const std::string format = formatOf(path);
    if (format == "PNG") {
        png_ = std::make_unique<png::PngRowWriter>(tmp_, width, height, 3);
        band_.resize(size_t(std::min(tile_, height_)) * width_ * 3);
        if (png_->ok()) return;
        const std::string why = png_->error();
        png_.reset();
        std::error_code ec;
        fs::remove(tmp_, ec);
        fail(why, 0);
    }
    api_ = &oiioModule(path + ": cannot write " + format, kExitOutput);
    int fileType = VEDUTE_OIIO_UINT8;
    dataType_ = VEDUTE_OIIO_UINT8;
    const char* colorSpace = "sRGB";
    if (format == "TIFF") {  // 16-bit sRGB for print work, as writeImage
        fileType = dataType_ = VEDUTE_OIIO_UINT16;
        sampleBytes_ = 2;
    } else if (format == "EXR") {  // half-float linear RGBA
        fileType = VEDUTE_OIIO_HALF;
        dataType_ = VEDUTE_OIIO_FLOAT;
        sampleBytes_ = 4;
        channels_ = 4;
        colorSpace = "Linear";
    }
    char why[512] = {};
    int err = 0, tiled = 0;
    out_ = api_->openWriter(tmp_.c_str(), int(width), int(height), channels_, fileType, colorSpace, int(tileSize),
                            &tiled, why, sizeof why, &err);
    if (!out_) {
        std::error_code ec;
        fs::remove(tmp_, ec);
        fail(why, err);
    }
    tiled_ = tiled != 0;
    if (!tiled_) band_.resize(size_t(std::min(tile_, height_)) * width_ * size_t(channels_) * sampleBytes_);
}

ImageStreamWriter::~ImageStreamWriter() {
    if (finished_) return;
    png_.reset();
    char why[512] = {};
    int err = 0;
    if (out_) api_->closeWriter(out_, why, sizeof why, &err);
    std::error_code ec;
    fs::remove(tmp_, ec);
}

void ImageStreamWriter::fail(const std::string& reason, int err) {
    std::string why = oneLine(reason);
    // The library's words, without the temporary file's name (the user never gave it).
    for (size_t at; (at = why.find(tmp_)) != std::string::npos;) why.replace(at, tmp_.size(), path_);
    if (why.empty() || why.find_first_not_of(path_ + ": \"'") == std::string::npos)
        why = err ? std::strerror(err) : "the image library gave no reason";
    throw Error(path_ + ": cannot write: " + why, kExitOutput);
}

std::vector<uint8_t> ImageStreamWriter::samplesOf(const ImageRGBA& tile, uint32_t w, uint32_t h) const {
    std::vector<uint8_t> out(size_t(w) * h * size_t(channels_) * sampleBytes_);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const float* p = tile.at(x, y);
            const size_t i = (size_t(y) * w + x) * size_t(channels_);
            if (sampleBytes_ == 4) {
                std::memcpy(&out[i * 4], p, 16);  // EXR: the floats as they are
            } else if (sampleBytes_ == 2) {
                auto* s = reinterpret_cast<uint16_t*>(out.data()) + i;
                for (int c = 0; c < 3; ++c) s[c] = uint16_t(std::lround(linearToSrgb(p[c]) * 65535.0f));
            } else {
                for (int c = 0; c < 3; ++c) out[i + size_t(c)] = uint8_t(std::lround(linearToSrgb(p[c]) * 255.0f));
            }
        }
    return out;
}

void ImageStreamWriter::writeRegion(uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1, const void* samples) {
    if (png_) {
        if (!png_->writeRows(static_cast<const uint8_t*>(samples), y1 - y0)) fail(png_->error(), 0);
        return;
    }
    char why[512] = {};
    int err = 0;
    if (!api_->writeRegion(out_, int(x0), int(x1), int(y0), int(y1), dataType_, samples, why, sizeof why, &err))
        fail(why, err);
}

void ImageStreamWriter::writeTile(uint32_t column, uint32_t row, const ImageRGBA& tile) {
    const uint32_t x0 = column * tile_, y0 = row * tile_;
    if (x0 >= width_ || y0 >= height_ || finished_) throw Error(path_ + ": tile outside the image");
    const uint32_t w = std::min(tile_, width_ - x0), h = std::min(tile_, height_ - y0);
    if (tile.width < w || tile.height < h) throw Error(path_ + ": a tile smaller than the grid's");
    const std::vector<uint8_t> samples = samplesOf(tile, w, h);
    if (tiled_) return writeRegion(x0, x0 + w, y0, y0 + h, samples.data());
    if (row != bandRow_) throw Error(path_ + ": tiles of a scanline image must come band by band");
    const size_t pixelBytes = size_t(channels_) * sampleBytes_;
    for (uint32_t y = 0; y < h; ++y)
        std::memcpy(&band_[(size_t(y) * width_ + x0) * pixelBytes], &samples[size_t(y) * w * pixelBytes],
                    w * pixelBytes);
    const uint32_t columns = (width_ + tile_ - 1) / tile_;
    if (++bandTiles_ < columns) return;
    writeRegion(0, width_, y0, y0 + h, band_.data());
    bandTiles_ = 0;
    ++bandRow_;
}

void ImageStreamWriter::finish() {
    if (png_) {
        if (!png_->finish()) fail(png_->error(), 0);
    } else {
        char why[512] = {};
        int err = 0;
        VeduteOiioWriter* out = out_;
        out_ = nullptr;
        if (!api_->closeWriter(out, why, sizeof why, &err)) fail(why, err);
    }
    std::error_code ec;
    fs::rename(tmp_, path_, ec);
    if (ec) fail(ec.message(), 0);
    finished_ = true;
    band_ = {};
}

ImageRGBA readImageRGBA(const std::string& path) {
    const VeduteOiioApi& oiio = oiioModule(path + ": cannot read " + formatOf(path), kExitUsage);
    char why[512] = {};
    VeduteOiioLayout layout{};
    VeduteOiioReader* in = oiio.open(path.c_str(), 1, &layout, why, sizeof why);
    if (!in) throw Error(path + ": cannot read image: " + oneLine(why));
    const size_t pixels = size_t(layout.width) * size_t(layout.height);
    std::vector<float> all(pixels * size_t(layout.channels));
    const bool ok = oiio.readRows(in, 0, layout.height, VEDUTE_OIIO_FLOAT, all.data(), why, sizeof why);
    oiio.close(in);
    if (!ok) throw Error(path + ": cannot read image: " + oneLine(why));
    ImageRGBA img{uint32_t(layout.width), uint32_t(layout.height), std::vector<float>(pixels * 4, 1.0f)};
    const int n = std::min(layout.channels, 4);
    for (size_t i = 0; i < pixels; ++i)
        for (int c = 0; c < n; ++c) img.pixels[i * 4 + size_t(c)] = all[i * size_t(layout.channels) + size_t(c)];
    return img;
}

}  // namespace vedute::image
