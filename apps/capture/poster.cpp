#include "poster.hpp"

#include "common/cli.hpp"

#include "core/error.hpp"
#include "image/image_stream.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace vedute::capture {

uint32_t TileGrid::widthOf(uint64_t i) const { return std::min(tile, width - column(i) * tile); }
uint32_t TileGrid::heightOf(uint64_t i) const { return std::min(tile, height - row(i) * tile); }

render::ImageWindow TileGrid::window(uint64_t i) const {
    return {width, height, int64_t(column(i)) * tile, int64_t(row(i)) * tile, tile, tile};
}

image::ImageRGBA cropPixels(const image::ImageRGBA& img, uint32_t w, uint32_t h) {
    if (w == img.width && h == img.height) return img;
    image::ImageRGBA out{w, h, std::vector<float>(size_t(w) * h * 4)};
    for (uint32_t y = 0; y < h; ++y) std::memcpy(&out.pixels[size_t(y) * w * 4], img.at(0, y), size_t(w) * 16);
    return out;
}

namespace {

constexpr size_t kTileStatsKept = 64;

class StreamSink : public TileSink {
public:
    StreamSink(const std::string& out, const TileGrid& g) : grid_(g), writer_(out, g.width, g.height, g.tile) {}
    bool wanted(uint64_t) override { return true; }
    void put(uint64_t i, const image::ImageRGBA& px) override { writer_.writeTile(grid_.column(i), grid_.row(i), px); }
    void finish() override { writer_.finish(); }
    size_t bufferedBytes() const override { return writer_.bufferedBytes(); }

private:
    TileGrid grid_;
    image::ImageStreamWriter writer_;
};

// The high-water mark of this process's resident memory: VmHWM, else getrusage's.
double peakHostMiB() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:  123456 kB"
    return cli::peakRssMiB();
}

// "tile 5/16, ETA 0:42" on stderr, rewritten in place; only on a terminal.
// The ETA is from this run's rendered tiles and the ones it still has to render.
class TileProgress {
public:
    TileProgress(uint64_t toRender, bool enabled) : toRender_(toRender), enabled_(enabled && ::isatty(2) != 0) {}
    void rendered(uint64_t done) {
        if (!enabled_) return;
        const double eta = cli::secondsSince(start_) / double(done) * double(toRender_ - done);
        std::fprintf(stderr, "\rvedute-capture: tile %llu/%llu, ETA %d:%02d   ", (unsigned long long)done,
                     (unsigned long long)toRender_, int(eta) / 60, int(eta) % 60);
        shown_ = true;
    }
    ~TileProgress() {
        if (shown_) std::fprintf(stderr, "\n");
    }

private:
    uint64_t toRender_;
    bool enabled_, shown_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

std::unique_ptr<TileSink> streamSink(const std::string& out, const TileGrid& grid) {
    return std::make_unique<StreamSink>(out, grid);
}

void renderPoster(vk::Context& ctx, const PosterJob& job, TileSink& sink, CaptureRecord& r) {
    const auto t0 = std::chrono::steady_clock::now();
    const TileGrid& g = job.grid;
    const VkSampleCountFlagBits samples = render::supportedSamples(ctx, job.msaa);
    r.samples = int(samples);
    PosterRecord p = r.poster.value_or(PosterRecord{});
    p.tile = g.tile;
    p.columns = g.columns();
    p.rows = g.rows();
    p.tiles = g.count();
    // One target and renderer for every tile: the scene's GPU state, the
    // pipelines and the shadow map are made once.
    render::OffscreenTarget target(ctx, g.tile, g.tile, samples);
    render::Renderer renderer(ctx, target.formats());
    cli::configure(renderer, job.switches);
    uint64_t toRender = 0;  // counted first, for the ETA
    for (uint64_t i = 0; i < g.count(); ++i) toRender += sink.wanted(i) ? 1 : 0;
    p.skipped = g.count() - toRender;
    TileProgress progress(toRender, !job.quiet);
    for (uint64_t i = 0; i < g.count(); ++i) {
        if (!sink.wanted(i)) continue;
        render::FrameStats s = renderer.renderOffscreen(target, job.scene, job.cam, job.style, g.window(i));
        // The first tiles' statistics only: memory must not grow with the poster.
        if (r.frames.size() < kTileStatsKept) r.frames.push_back(std::move(s));
        sink.put(i, target.read());
        progress.rendered(++p.rendered);
    }
    p.bandMiB = double(sink.bufferedBytes()) / (1024.0 * 1024.0);
    p.tileBuffersMiB = double(g.tile) * g.tile * 40.0 / (1024.0 * 1024.0) + p.bandMiB;
    sink.finish();
    if (!r.frames.empty()) r.median = medianFrame(r.frames);
    p.renderS = cli::secondsSince(t0);
    p.peakHostMiB = peakHostMiB();
    p.peakGpuMiB = double(ctx.peakAllocatedBytes()) / (1024.0 * 1024.0);
    r.poster = p;
}

}  // namespace vedute::capture
