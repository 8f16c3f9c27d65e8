// vedute-capture's poster options: print sizes (--paper A0 --dpi 300
// [--landscape]) and the tile size (--tile) for images larger than the
// device renders at once, and the folder a sharded poster's tiles go to.
#pragma once

#include "common/cli.hpp"
#include "common/shard.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace vedute::capture {

// The largest image side vedute-capture accepts (--width, --height, --paper x --dpi).
inline constexpr uint32_t kMaxImageSide = 1000000;
// The tile size when --tile is not given (or the device's largest image, if smaller).
inline constexpr uint32_t kDefaultTile = 2048;

struct PosterOptions {
    std::optional<uint32_t> tile;  // --tile (a multiple of 16)
    bool paper = false;            // --paper gave the image size
    std::string tilesDir;          // --tiles-dir (sharded posters; default OUT.tiles)
    cli::Shard shard;              // --shard, or a scheduler's index (common/shard.hpp)
    // Tiles go to the tile folder, not the image: --shard or --tiles-dir
    // given, or a scheduler's index of more than one shard.
    bool sharded = false;
};

// A paper size in pixels: name A0..A6, letter or tabloid (case-insensitive),
// portrait unless landscape. Throws vedute::Error for an unknown name.
struct PaperPixels {
    uint32_t width, height;
};
PaperPixels paperPixels(const std::string& name, double dpi, bool landscape);

// Also --shard, --shard-count and --assemble, unless the parser has them (the sequences declare them too).
void addPosterOptions(cli::Parser& p);
// Reads --tile and --tiles-dir, and with --paper sets width x height from
// the paper and --dpi (an error with --width or --height, or --dpi or
// --landscape without --paper).
PosterOptions readPosterOptions(const cli::Parser& p, uint32_t& width, uint32_t& height);

// The tile size to render with on a device whose largest 2D image is
// `deviceMax` px: --tile, or kDefaultTile (at most deviceMax). Throws
// vedute::Error (kExitUsage) when --tile is beyond the device.
uint32_t tileSizeFor(const PosterOptions& o, uint32_t deviceMax, const std::string& deviceName);

}  // namespace vedute::capture
