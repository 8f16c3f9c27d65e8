// Writing an image too large to hold in memory (a poster) as it is
// rendered, tile by tile, through the OpenImageIO module; and reading a
// linear image back whole (a poster's stored tiles).
//
// The samples are those writeImage writes: PNG and JPEG 8-bit sRGB, TIFF
// 16-bit sRGB, EXR half-float linear RGBA. TIFF and EXR are stored tiled
// (each tile goes to the file as it comes); PNG and JPEG are scanline
// formats: one band of tiles (tile height x image width) is buffered and its
// rows written once its last tile came. PNG is written through libpng
// (png::PngRowWriter), the others through the OpenImageIO module. The file is written under a
// temporary name beside the output and renamed at finish(), so a failed or
// interrupted poster leaves nothing half-written.
#pragma once

#include "image/image.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct VeduteOiioWriter;
struct VeduteOiioApi;

namespace vedute::image {

namespace png { class PngRowWriter; }

class ImageStreamWriter {
public:
    // A width x height image arriving in tileSize x tileSize tiles (a
    // multiple of 16). Throws vedute::Error (kExitOutput) naming `path`
    // when it cannot be opened.
    ImageStreamWriter(const std::string& path, uint32_t width, uint32_t height, uint32_t tileSize);
    ~ImageStreamWriter();  // not finished: the temporary file is removed
    ImageStreamWriter(const ImageStreamWriter&) = delete;
    ImageStreamWriter& operator=(const ImageStreamWriter&) = delete;

    // Tile (column, row) from `tile`'s top-left corner: linear RGBA, at least
    // the part of the tile inside the image. Bands of tiles come top to
    // bottom (a scanline file needs a band whole before the next).
    void writeTile(uint32_t column, uint32_t row, const ImageRGBA& tile);
    // Every tile written: closes the file and renames it into place.
    void finish();

    bool tiled() const { return tiled_; }
    // Host memory the writer holds for a band (0 for a tiled file).
    size_t bufferedBytes() const { return band_.capacity(); }

private:
    void writeRegion(uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1, const void* samples);
    std::vector<uint8_t> samplesOf(const ImageRGBA& tile, uint32_t w, uint32_t h) const;
    void fail(const std::string& why, int err);

    std::string path_, tmp_;
    const VeduteOiioApi* api_ = nullptr;
    VeduteOiioWriter* out_ = nullptr;
    std::unique_ptr<png::PngRowWriter> png_;  // PNG: libpng, not the module
    uint32_t width_, height_, tile_;
    int channels_ = 3, dataType_ = 0;
    size_t sampleBytes_ = 1;
    bool tiled_ = false, finished_ = false;
    std::vector<uint8_t> band_;  // scanline files: the current band's samples
    uint32_t bandRow_ = 0, bandTiles_ = 0;
};

// An image file read whole as linear RGBA floats (EXR as stored; other
// formats' samples as OpenImageIO reads them). Throws vedute::Error naming
// the file when it cannot be read.
ImageRGBA readImageRGBA(const std::string& path);

}  // namespace vedute::image
