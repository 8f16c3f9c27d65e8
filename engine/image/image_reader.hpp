// An image file read band by band as float channels, for callers that
// resample large images without ever holding them whole (stroke textures).
// PNG through libpng; other formats through the OpenImageIO module (loaded
// on first use), which stays behind this interface.
#pragma once

#include <memory>
#include <string>

namespace vedute::image {

// What the file holds (as OpenImageIO reports it for formats other than PNG;
// PNG is described as OpenImageIO described it).
struct ImageLayout {
    int width = 0, height = 0, channels = 0;
    int alphaChannel = -1;       // -1: none
    bool straightAlpha = false;  // alpha stored unassociated (not premultiplied)
    bool tiled = false;          // tiled files are read whole, not in bands
};

class ImageReader {
public:
    // Opens `path`, asking for straight alpha as stored (formats that only
    // store associated alpha, such as EXR, leave straightAlpha false). PNG
    // is expanded as libpng's png_set_expand does: palette to RGB, grey
    // under 8 bits to 8, tRNS to alpha; interlaced PNGs are decoded whole.
    // ok() false and error() say when it could not be opened.
    explicit ImageReader(const std::string& path);
    ~ImageReader();
    ImageReader(const ImageReader&) = delete;
    ImageReader& operator=(const ImageReader&) = delete;

    bool ok() const { return impl_ != nullptr; }
    const std::string& error() const { return error_; }
    const ImageLayout& layout() const { return layout_; }

    // Rows [y0, y1) as `channels` floats a pixel, row-major, into `out`; a
    // tiled file gives all its rows whatever y0 and y1 say. False (and
    // error() says why) when the file cannot be read.
    bool readRows(int y0, int y1, float* out);
    void close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    ImageLayout layout_;
    std::string error_;
};

}  // namespace vedute::image
