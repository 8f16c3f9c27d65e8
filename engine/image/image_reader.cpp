#include "image/image_reader.hpp"

#include <OpenImageIO/imageio.h>

namespace vedute::image {

struct ImageReader::Impl {
    OIIO::ImageInput::unique_ptr in;
    OIIO::ImageSpec spec;
};

ImageReader::ImageReader(const std::string& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        error_ = OIIO::geterror();
        return;
    }
    impl_ = std::make_unique<Impl>();
    impl_->spec = in->spec();
    impl_->in = std::move(in);
    const OIIO::ImageSpec& spec = impl_->spec;
    layout_.width = spec.width;
    layout_.height = spec.height;
    layout_.channels = spec.nchannels;
    layout_.alphaChannel = spec.alpha_channel;
    layout_.straightAlpha = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
    layout_.tiled = spec.tile_width > 0;
}

ImageReader::~ImageReader() { close(); }

bool ImageReader::readRows(int y0, int y1, float* out) {
    if (!impl_ || !impl_->in) return false;
    const OIIO::ImageSpec& spec = impl_->spec;
    const int nch = spec.nchannels;
    const bool ok = layout_.tiled ? impl_->in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, out)
                                  : impl_->in->read_scanlines(0, 0, spec.y + y0, spec.y + y1, spec.z, 0, nch,
                                                              OIIO::TypeDesc::FLOAT, out);
    if (!ok) error_ = impl_->in->geterror();
    return ok;
}

void ImageReader::close() {
    if (impl_ && impl_->in) {
        impl_->in->close();
        impl_->in.reset();
    }
}

}  // namespace vedute::image
