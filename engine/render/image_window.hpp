// A window onto a larger image, for rendering an image bigger than a render
// target in tiles (vedute-capture's posters). The projection math is in
// render/camera.hpp (windowViewProjection).
#pragma once

#include <cstdint>

namespace vedute::render {

// A window onto a larger virtual image (a poster's tile): the whole image's
// size and the rectangle of it a target holds, in the image's pixels (y
// down). A window rendered with the whole image's camera holds the pixels
// the whole image has there: its projection is the camera's cropped
// (off-axis; windowViewProjection), and whatever is chosen by the image
// (stroke widths in pixels, LOD by projected size, shadow cascades) is
// chosen for the whole image (render::Renderer::renderOffscreen).
struct ImageWindow {
    uint32_t imageWidth = 0, imageHeight = 0;  // the whole image
    int64_t x = 0, y = 0;                      // the window's top-left pixel in the image
    uint32_t width = 0, height = 0;            // the window: the target's size
    bool whole() const { return x == 0 && y == 0 && width == imageWidth && height == imageHeight; }
    float aspect() const { return float(imageWidth) / float(imageHeight); }
};

inline ImageWindow wholeImage(uint32_t width, uint32_t height) { return {width, height, 0, 0, width, height}; }

}  // namespace vedute::render
