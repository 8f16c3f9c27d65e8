// vedute-capture's posters: images larger than the device renders at once,
// rendered tile by tile with one renderer and one tile-sized target (each
// tile a window of the whole image: render/image_window.hpp), and streamed
// to the output as the tiles finish (image/image_stream.hpp), or, sharded,
// into a folder of tiles for --assemble (poster_tiles.hpp).
//
// Host memory: the scene, one tile's read-back (8 bytes a pixel in the
// target's buffer, 16 as linear floats, the file's samples) and, for PNG and
// JPEG only, one band of tiles (tile x image width x 3 bytes); nothing
// grows with the image's height, and with TIFF or EXR nothing with its width.
#pragma once

#include "report.hpp"

#include "common/render_switches.hpp"

#include "image/image.hpp"
#include "render/camera.hpp"
#include "render/scene_buffers.hpp"
#include "render/style.hpp"
#include "vk/context.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace vedute::capture {

// A poster's tiles, row-major; the last column and row are cut at the image's edge.
struct TileGrid {
    uint32_t width = 0, height = 0, tile = 0;
    uint32_t columns() const { return (width + tile - 1) / tile; }
    uint32_t rows() const { return (height + tile - 1) / tile; }
    uint64_t count() const { return uint64_t(columns()) * rows(); }
    uint32_t column(uint64_t i) const { return uint32_t(i % columns()); }
    uint32_t row(uint64_t i) const { return uint32_t(i / columns()); }
    uint32_t widthOf(uint64_t i) const;   // inside the image
    uint32_t heightOf(uint64_t i) const;
    // The tile's window: tile x tile px (past the image's edge for the last ones).
    render::ImageWindow window(uint64_t i) const;
};

// Where finished tiles go: the output image (streamed) or a shard's folder.
class TileSink {
public:
    virtual ~TileSink() = default;
    // Whether tile i is to be rendered (this shard's, and not complete yet).
    virtual bool wanted(uint64_t i) = 0;
    // Tile i's pixels (linear RGBA, the target's tile x tile read-back).
    virtual void put(uint64_t i, const image::ImageRGBA& pixels) = 0;
    virtual void finish() = 0;
    virtual size_t bufferedBytes() const { return 0; }
};
// Streams every tile into `out` (tiled TIFF or EXR, PNG or JPEG by bands).
std::unique_ptr<TileSink> streamSink(const std::string& out, const TileGrid& grid);

struct PosterJob {
    const render::SceneBuffers& scene;
    const render::Camera& cam;
    const render::Style& style;
    const cli::RenderSwitches& switches;
    uint32_t msaa = 1;
    TileGrid grid;
    bool quiet = false;  // no progress line
};

// Renders the wanted tiles of the grid into the sink; fills r.frames (the
// first 64 tiles rendered) and r.poster.
void renderPoster(vk::Context& ctx, const PosterJob& job, TileSink& sink, CaptureRecord& r);

// The first `w` x `h` pixels of a read-back (a tile cut at the image's edge).
image::ImageRGBA cropPixels(const image::ImageRGBA& img, uint32_t w, uint32_t h);

}  // namespace vedute::capture
