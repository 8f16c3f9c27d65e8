// PNG files in-process through libpng, so the common format needs neither
// OpenImageIO nor its dependency tree. Pixels come out as OpenImageIO gave
// them before (see PngInfo), so reading a PNG back yields the same values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vedute::image::png {

// What a PNG holds once libpng's expansions are applied (the ones
// OpenImageIO applied): palette to RGB, grey under 8 bits to 8, a tRNS
// chunk to an alpha channel. 16-bit samples come in host byte order.
struct PngInfo {
    int width = 0, height = 0;
    int channels = 0;  // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
    int bitDepth = 8;  // 8 or 16
    bool interlaced = false;
    // OpenImageIO's oiio:Gamma: 1/gAMA rounded to 0.01 when the file has a
    // gAMA chunk and no sRGB chunk, else 1 (it only shapes alpha association).
    float gamma = 1.0f;
    int alphaChannel() const { return channels == 2 || channels == 4 ? channels - 1 : -1; }
    size_t rowBytes() const { return size_t(width) * size_t(channels) * size_t(bitDepth / 8); }
};

// A PNG open for reading rows top to bottom. Interlaced files are decoded
// whole on the first read (their rows only exist after the last pass).
class PngReader {
public:
    // ok() false and error() say why when the file cannot be opened or its
    // header is not a PNG's.
    explicit PngReader(const std::string& path);
    ~PngReader();
    PngReader(const PngReader&) = delete;
    PngReader& operator=(const PngReader&) = delete;

    bool ok() const { return opened_; }
    const std::string& error() const { return error_; }
    const PngInfo& info() const { return info_; }

    // Rows [y0, y1) as info().rowBytes() bytes each into `out`. Asking for a
    // row before the last one read starts the file again. False (error()
    // says why) when the file is damaged or ends early.
    bool readRows(int y0, int y1, void* out);
    void close();

    struct State;  // libpng's structures and the file: plain C data

private:
    bool open();
    bool fail(const std::string& why);

    std::string path_;
    State* state_ = nullptr;
    PngInfo info_;
    bool opened_ = false;
    int nextRow_ = 0;
    std::vector<uint8_t> whole_;  // an interlaced file, decoded at once
    std::string error_;
};

// Writes 8-bit pixels (1 grey, 2 grey+alpha, 3 RGB or 4 RGBA channels, rows
// top first) tagged sRGB, as OpenImageIO tagged them. Returns "" on success,
// else the reason (the caller names the file).
std::string writePng8(const std::string& path, uint32_t width, uint32_t height, int channels, const uint8_t* pixels);

// The same written a few rows at a time (a poster's bands of tiles), so the
// image is never whole in memory. ok() false and error() say why after a
// failure; destroyed unfinished, the file is left incomplete for the caller
// to remove (and libpng says nothing).
class PngRowWriter {
public:
    PngRowWriter(const std::string& path, uint32_t width, uint32_t height, int channels);
    ~PngRowWriter();
    PngRowWriter(const PngRowWriter&) = delete;
    PngRowWriter& operator=(const PngRowWriter&) = delete;

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    // `count` rows of width x channels bytes, following the rows written before.
    bool writeRows(const uint8_t* rows, uint32_t count);
    // After the last row: the file completed and closed.
    bool finish();

    struct State;  // libpng's structures and the file

private:
    bool fail(const std::string& why);
    void release();
    State* state_ = nullptr;
    uint32_t width_, height_, written_ = 0;
    int channels_;
    std::string error_;
};

}  // namespace vedute::image::png
