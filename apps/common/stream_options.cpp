#include "common/stream_options.hpp"

#include "core/error.hpp"
#include "models/tileset_loader.hpp"

namespace vedute::cli {

void addStreamOptions(Parser& p) {
    p.flag("stream", "stream a 3D Tiles tileset (--model DIR/tileset.json) tile by tile within the\n"
                     "                            budgets below, coarser tiles standing in until finer ones arrive,\n"
                     "                            instead of loading every tile first (cities larger than memory)");
    p.option("gpu-budget", "MIB", "1024", "with --stream: GPU memory for the tiles (pools, tile table), MiB");
    p.option("host-budget", "MIB", "2048",
             "with --stream: host memory for the tile table and tiles loaded but not yet on the GPU, MiB");
    p.option("upload-per-frame", "MIB", "32", "with --stream: at most this much placed on the GPU per frame, MiB");
    p.option("loader-threads", "N", "1", "with --stream: threads loading tiles in the background");
}

StreamOptions readStreamOptions(const Parser& p, const std::string& model) {
    StreamOptions o;
    o.enabled = p.isSet("stream");
    for (const char* name : {"gpu-budget", "host-budget", "upload-per-frame", "loader-threads"})
        if (!o.enabled && p.given(name)) throw Error(std::string("--") + name + ": only with --stream");
    if (!o.enabled) return o;
    if (model.empty()) throw Error("--stream: needs --model DIR/tileset.json (write one with vedute-citygen --tileset)");
    if (!models::isTileset(model)) throw Error("--stream: " + model + " is not a 3D Tiles tileset.json");
    if (p.declares("max-sse") && p.real("max-sse", 0.0, 10000.0) == 0.0)
        throw Error("--max-sse 0 loads every finest tile whole: not with --stream (give a screen-space error in px)");
    o.budgets.gpuBytes = uint64_t(p.integer("gpu-budget", 1, 1 << 20)) << 20;
    o.budgets.hostBytes = uint64_t(p.integer("host-budget", 1, 1 << 22)) << 20;
    o.budgets.uploadBytesPerFrame = uint64_t(p.integer("upload-per-frame", 1, 1 << 16)) << 20;
    o.budgets.loaderThreads = unsigned(p.integer("loader-threads", 1, 64));
    return o;
}

}  // namespace vedute::cli
