#include "common/frame_output.hpp"

#include "image/image_io.hpp"

namespace vedute::cli {

void writeFrame(const std::string& path, const render::OffscreenTarget& target) {
    if (image::isEightBitFormat(path))
        image::writeImage8(path, target.readSrgb8());
    else
        image::writeImage(path, target.read());
}

}  // namespace vedute::cli
