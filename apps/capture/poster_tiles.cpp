#include "poster_tiles.hpp"

#include "job_key.hpp"

#include "common/work_manifest.hpp"

#include "core/error.hpp"
#include "image/image_io.hpp"
#include "image/image_stream.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace vedute::capture {

std::string defaultTilesDir(const std::string& out) { return out + ".tiles"; }

std::string tileFileName(const TileGrid& grid, uint64_t i) {
    char name[64];
    std::snprintf(name, sizeof name, "tile_r%04u_c%04u.exr", grid.row(i), grid.column(i));
    return name;
}

std::string posterJobKey(int argc, const char* const* argv, const render::Camera& cam) {
    const std::string key = jobKeyOf(argc, argv, outputOnlyOptions());
    const nlohmann::json camera = {cam.eye.x,  cam.eye.y,      cam.eye.z,      cam.target.x,   cam.target.y,
                                   cam.target.z, cam.up.x,     cam.up.y,       cam.up.z,       cam.fovYDeg,
                                   cam.orthographic, cam.orthoHeight, cam.nearPlane, cam.farPlane};
    return key + "camera " + camera.dump();
}

namespace {

std::string jobJsonOf(const TileGrid& g, const std::string& out, const std::string& key) {
    const nlohmann::json j = {{"kind", "poster"}, {"width", g.width}, {"height", g.height}, {"tile", g.tile},
                              {"columns", g.columns()}, {"rows", g.rows()}, {"out", out}, {"job_key", key}};
    return j.dump(2) + "\n";
}

class ShardSink : public TileSink {
public:
    ShardSink(const std::string& dir, const TileGrid& g, const cli::Shard& shard, const std::string& key,
              const std::string& out)
        : grid_(g), shard_(shard), manifest_(dir, key) {
        manifest_.cleanStaleTemporaries();
        manifest_.writeJob(jobJsonOf(g, out, key));
    }
    bool wanted(uint64_t i) override {
        return shard_.owns(int64_t(i), int64_t(grid_.count())) && !manifest_.complete(tileFileName(grid_, i));
    }
    void put(uint64_t i, const image::ImageRGBA& px) override {
        // Cut at the image's edge: the folder holds exactly the image's pixels.
        const image::ImageRGBA tile = cropPixels(px, grid_.widthOf(i), grid_.heightOf(i));
        manifest_.writeAtomically(tileFileName(grid_, i),
                                  [&](const std::string& tmp) { image::writeImage(tmp, tile); });
    }
    void finish() override {}

private:
    TileGrid grid_;
    cli::Shard shard_;
    cli::WorkManifest manifest_;
};

TileGrid gridOf(const std::string& dir, const nlohmann::json& j) {
    TileGrid g;
    try {
        g.width = j.at("width").get<uint32_t>();
        g.height = j.at("height").get<uint32_t>();
        g.tile = j.at("tile").get<uint32_t>();
    } catch (const nlohmann::json::exception&) {
        throw Error(dir + ": job.json: a poster needs whole numbers \"width\", \"height\" and \"tile\"");
    }
    if (g.width == 0 || g.height == 0 || g.tile == 0)
        throw Error(dir + ": job.json: \"width\", \"height\" and \"tile\" must be above 0");
    return g;
}

// Every tile complete, or an error naming the first that is not.
void checkComplete(const std::string& dir, const TileGrid& g, const cli::WorkManifest& m) {
    uint64_t missing = 0, first = 0;
    for (uint64_t i = 0; i < g.count(); ++i)
        if (!m.complete(tileFileName(g, i)) && missing++ == 0) first = i;
    if (missing == 0) return;
    throw Error(dir + ": tile " + tileFileName(g, first) + " (row " + std::to_string(g.row(first)) + ", column " +
                std::to_string(g.column(first)) + ") is missing or incomplete (" + std::to_string(missing) + " of " +
                std::to_string(g.count()) + " tiles): run the shards that own them again");
}

}  // namespace

std::unique_ptr<TileSink> shardSink(const std::string& dir, const TileGrid& grid, const cli::Shard& shard,
                                    const std::string& jobKey, const std::string& out) {
    return std::make_unique<ShardSink>(dir, grid, shard, jobKey, out);
}

void assemblePoster(const std::string& dir, const std::string& jobJson, std::string out, bool quiet) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(jobJson);
    } catch (const nlohmann::json::exception&) {
        throw Error(dir + ": job.json is not valid JSON");
    }
    const TileGrid g = gridOf(dir, j);
    if (out.empty()) out = j.value("out", std::string());
    if (out.empty()) throw Error(dir + ": job.json names no output: give --out FILE");
    const cli::WorkManifest m(dir, j.value("job_key", std::string()));
    checkComplete(dir, g, m);
    image::ImageStreamWriter writer(out, g.width, g.height, g.tile);
    for (uint64_t i = 0; i < g.count(); ++i) {
        const std::string name = tileFileName(g, i);
        const image::ImageRGBA tile = image::readImageRGBA(m.pathOf(name));
        if (tile.width != g.widthOf(i) || tile.height != g.heightOf(i))
            throw Error(dir + ": " + name + " is " + std::to_string(tile.width) + " x " + std::to_string(tile.height) +
                        " px, not the grid's " + std::to_string(g.widthOf(i)) + " x " + std::to_string(g.heightOf(i)));
        writer.writeTile(g.column(i), g.row(i), tile);
    }
    writer.finish();
    if (!quiet)
        std::printf("assembled %s (%ux%u) from %llu tiles in %s\n", out.c_str(), g.width, g.height,
                    (unsigned long long)g.count(), dir.c_str());
}

}  // namespace vedute::capture
