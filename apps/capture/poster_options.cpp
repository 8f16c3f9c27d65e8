#include "poster_options.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

namespace vedute::capture {

namespace {

struct Paper {
    const char* name;
    double shortMm, longMm;
};
// ISO 216 A sizes, and the two North American sizes asked for most.
constexpr std::array<Paper, 9> kPapers = {{{"a0", 841, 1189},
                                           {"a1", 594, 841},
                                           {"a2", 420, 594},
                                           {"a3", 297, 420},
                                           {"a4", 210, 297},
                                           {"a5", 148, 210},
                                           {"a6", 105, 148},
                                           {"letter", 215.9, 279.4},
                                           {"tabloid", 279.4, 431.8}}};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

}  // namespace

PaperPixels paperPixels(const std::string& name, double dpi, bool landscape) {
    const std::string want = lower(name);
    for (const Paper& p : kPapers) {
        if (want != p.name) continue;
        auto px = [&](double mm) { return uint32_t(std::lround(mm / 25.4 * dpi)); };
        const uint32_t a = px(p.shortMm), b = px(p.longMm);
        return landscape ? PaperPixels{b, a} : PaperPixels{a, b};
    }
    throw Error("--paper: unknown paper size '" + name + "' (use A0..A6, letter or tabloid)");
}

void addPosterOptions(cli::Parser& p) {
    p.option("paper", "SIZE", "", "image size from a paper size at --dpi: A0..A6, letter or tabloid (portrait;\n"
             "                            A0 at 300 dpi is 9933 x 14043 px); instead of --width and --height");
    p.option("dpi", "N", "300", "dots per inch for --paper (10..2400)");
    p.flag("landscape", "--paper in landscape orientation");
    p.option("tile", "PX", "", "render in tiles of PX x PX (a multiple of 16, at most the device's largest image;\n"
             "                            default 2048): images larger than a tile always are, streamed to --out");
    p.option("tiles-dir", "DIR", "", "with --shard: the folder this shard's tiles go to (default: OUT.tiles),\n"
             "                            stitched into one image with --assemble DIR");
    if (!p.declares("shard")) {
        p.option("shard", "I/N", "", "render only shard I (from 0) of N: tiles I, I+N, I+2N, ... into the tile folder\n"
                 "                            (default: from SLURM_ARRAY_TASK_ID/_COUNT or JOB_COMPLETION_INDEX with\n"
                 "                            --shard-count, else all, into --out)");
        p.option("shard-count", "N", "", "the number of shards of a Kubernetes Indexed Job (its completions)");
    }
    if (!p.declares("assemble"))
        p.option("assemble", "DIR", "", "stitch the tiles a sharded poster wrote to DIR into one image (--out, default:\n"
                 "                            the poster's own --out)");
}

PosterOptions readPosterOptions(const cli::Parser& p, uint32_t& width, uint32_t& height) {
    PosterOptions o;
    if (p.given("tile")) {
        const int64_t t = p.integer("tile", 16, kMaxImageSide);
        if (t % 16 != 0) throw Error("--tile: must be a multiple of 16 (got " + std::to_string(t) + ")");
        o.tile = uint32_t(t);
    }
    o.tilesDir = p.str("tiles-dir");
    o.shard = cli::shardFrom(p.str("shard"), p.str("shard-count"));
    // A scheduler's index alone shards only what is a poster anyway: a
    // screen-sized still in a Slurm array (a sweep of seeds or styles) is
    // each task's own image, not a share of one.
    auto sharded = [&] {
        const bool poster = o.tile || o.paper || std::max(width, height) > kDefaultTile;
        return p.given("shard") || !o.tilesDir.empty() || (o.shard.count > 1 && poster);
    };
    const bool paper = !p.str("paper").empty();
    if (!paper) {
        if (p.given("dpi")) throw Error("--dpi: only with --paper");
        if (p.isSet("landscape")) throw Error("--landscape: only with --paper");
        o.sharded = sharded();
        return o;
    }
    if (p.given("width") || p.given("height")) throw Error("--paper: gives the image size: not with --width or --height");
    const double dpi = p.real("dpi", 10.0, 2400.0);
    // At most 2400 dpi: A0's long side is 112,346 px, within kMaxImageSide.
    const PaperPixels px = paperPixels(p.str("paper"), dpi, p.isSet("landscape"));
    width = px.width;
    height = px.height;
    o.paper = true;
    o.sharded = sharded();
    return o;
}

uint32_t tileSizeFor(const PosterOptions& o, uint32_t deviceMax, const std::string& deviceName) {
    if (!o.tile) return std::max(16u, std::min(kDefaultTile, deviceMax) / 16 * 16);
    if (*o.tile > deviceMax)
        throw Error("--tile: " + std::to_string(*o.tile) + " px is beyond the largest image " + deviceName +
                    " renders (" + std::to_string(deviceMax) + " px a side)");
    return *o.tile;
}

}  // namespace vedute::capture
