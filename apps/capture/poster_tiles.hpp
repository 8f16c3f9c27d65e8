// A sharded poster: each process (--shard i/n, or a Slurm or Kubernetes
// index) renders its tiles into one folder, each tile an EXR file (half
// float: exactly the render target's pixels) written atomically and
// recorded with its checksum (common/work_manifest.hpp), so a rerun skips
// the complete ones; `vedute-capture --assemble DIR` then streams the tiles
// into the one image, as the unsharded poster would have written it.
//
// The folder: tile_rROW_cCOLUMN.exr per tile, .vedute-manifest/ with the
// records and job.json: {"kind": "poster", "width", "height", "tile",
// "columns", "rows", "out", "job_key"}.
#pragma once

#include "poster.hpp"

#include "common/shard.hpp"

#include <memory>
#include <string>

namespace vedute::capture {

// The default tile folder of a sharded poster written to `out`.
std::string defaultTilesDir(const std::string& out);
// Tile i's file name in the folder.
std::string tileFileName(const TileGrid& grid, uint64_t i);

// The key of a sharded poster's inputs: jobKeyOf the command line (the
// options that change pixels, a style file's bytes, a model's size and
// time) and the resolved camera, so a tile rendered under other options is
// never taken as complete.
std::string posterJobKey(int argc, const char* const* argv, const render::Camera& cam);

// The shard's tiles into `dir`, skipping those complete under `jobKey`
// (every input that changes a tile's pixels). Throws vedute::Error
// (kExitOutput) when the folder cannot be made or written.
std::unique_ptr<TileSink> shardSink(const std::string& dir, const TileGrid& grid, const cli::Shard& shard,
                                    const std::string& jobKey, const std::string& out);

// --assemble for a poster's folder, `jobJson` its job.json: streams every
// tile into `out` (the job's "out" when empty). Throws vedute::Error naming
// the first missing or incomplete tile (and how many are) before writing anything.
void assemblePoster(const std::string& dir, const std::string& jobJson, std::string out, bool quiet);

}  // namespace vedute::capture
