#include "image/image_reader.hpp"

#include "core/error.hpp"
#include "image/image_io.hpp"
#include "image/oiio_loader.hpp"
#include "image/png_file.hpp"
#include "image/png_samples.hpp"

#include <vector>

namespace vedute::image {

// One of two sources: libpng for PNG, the OpenImageIO module for the rest.
struct ImageReader::Impl {
    std::unique_ptr<png::PngReader> png;
    std::vector<uint8_t> samples;  // PNG rows as stored, before conversion
    const VeduteOiioApi* oiio = nullptr;
    VeduteOiioReader* in = nullptr;
};

ImageReader::ImageReader(const std::string& path) {
    if (isPngFile(path)) {
        auto in = std::make_unique<png::PngReader>(path);
        if (!in->ok()) {
            error_ = in->error();
            return;
        }
        const png::PngInfo& info = in->info();
        // Straight alpha as PNG stores it (OpenImageIO said so for every PNG).
        layout_ = {info.width, info.height, info.channels, info.alphaChannel(), true, false};
        impl_ = std::make_unique<Impl>();
        impl_->png = std::move(in);
        return;
    }
    const VeduteOiioApi* oiio = nullptr;
    try {
        oiio = &oiioModule(formatOf(path), kExitUsage);
    } catch (const Error& e) {
        error_ = e.what();
        return;
    }
    char why[512] = {};
    VeduteOiioLayout l{};
    VeduteOiioReader* in = oiio->open(path.c_str(), 1, &l, why, sizeof why);
    if (!in) {
        error_ = why;
        return;
    }
    layout_ = {l.width, l.height, l.channels, l.alphaChannel, l.straightAlpha != 0, l.tiled != 0};
    impl_ = std::make_unique<Impl>();
    impl_->oiio = oiio;
    impl_->in = in;
}

ImageReader::~ImageReader() { close(); }

bool ImageReader::readRows(int y0, int y1, float* out) {
    if (!impl_) return false;
    if (impl_->png) {
        png::PngReader& in = *impl_->png;
        const png::PngInfo& info = in.info();
        impl_->samples.resize(info.rowBytes() * size_t(y1 - y0));
        if (!in.readRows(y0, y1, impl_->samples.data())) {
            error_ = in.error();
            return false;
        }
        png::samplesToFloat(info, impl_->samples.data(), size_t(info.width) * size_t(info.channels) * size_t(y1 - y0),
                            out);
        return true;
    }
    if (!impl_->in) return false;
    char why[512] = {};
    const bool ok = impl_->oiio->readRows(impl_->in, y0, y1, VEDUTE_OIIO_FLOAT, out, why, sizeof why) != 0;
    if (!ok) error_ = why;
    return ok;
}

void ImageReader::close() {
    if (!impl_) return;
    if (impl_->png) impl_->png->close();
    if (impl_->in) impl_->oiio->close(impl_->in);
    impl_->in = nullptr;
    impl_->samples = {};
}

}  // namespace vedute::image
