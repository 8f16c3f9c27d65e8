// vedute-citygen: generates a synthetic city (and optionally its meshes, or
// a 3D Tiles tileset of it written tile by tile) without rendering, and
// reports its size, time and peak memory. The generator numbers in
// BENCHMARKS.md come from here.
#include "common/app_options.hpp"
#include "common/cli.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "core/error.hpp"
#include "models/city_tileset.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <sys/resource.h>

using namespace vedute;

namespace {

using cli::peakRssMiB;
using cli::secondsSince;

int citygen(int argc, char** argv) {
    cli::Parser p("vedute-citygen", "[options]",
                  "Generates a synthetic city and reports its size, generation time and peak memory (no GPU needed).");
    p.option("buildings", "N", "5000", "number of buildings (1..16000000)");
    p.option("seed", "S", "1", "seed (same seed, same city)");
    cli::addTreeOptions(p);
    p.flag("mesh", "also build the meshes (faces and feature edges) and report their size");
    p.option("tileset", "FILE", "", "also write the city as a 3D Tiles 1.1 tileset (DIR/tileset.json), meshed one tile\n"
             "                            at a time (never the whole city at once: for cities larger than memory)");
    p.option("export-tiling", "T", "explicit", "the tileset's tree: explicit or implicit (3D Tiles implicit tiling)");
    p.flag("json", "print the report as JSON");
    p.flag("quiet", "no progress line");
    if (!p.parse(argc, argv)) return 0;
    city::GeneratorConfig cfg;
    cfg.buildings = uint64_t(p.integer("buildings", 1, int64_t(city::kMaxBuildings)));
    cfg.seed = uint64_t(p.integer("seed", 0, INT64_MAX));
    const cli::TreeOptions trees = cli::readTreeOptions(p);
    cfg.parkTreeDensity = trees.parkTreeDensity;
    cfg.streetTreeSpacing = trees.streetTreeSpacing;
    const bool quiet = p.isSet("quiet") || p.isSet("json");
    const std::string tilesetPath = p.str("tileset"), tiling = p.str("export-tiling");
    if (tiling != "explicit" && tiling != "implicit")
        throw Error("--export-tiling: \"" + tiling + "\" is not explicit or implicit", kExitUsage);
    if (!tilesetPath.empty() && (tilesetPath.size() < 6 || tilesetPath.compare(tilesetPath.size() - 5, 5, ".json") != 0))
        throw Error(tilesetPath + ": --tileset writes a tileset's .json (DIR/tileset.json)", kExitOutput);

    cli::ProgressLine progress("generating " + std::to_string(cfg.buildings) + " buildings", !quiet);
    auto t0 = std::chrono::steady_clock::now();
    city::City c = city::generateCity(cfg, progress);
    double genS = secondsSince(t0);
    double genPeak = peakRssMiB();

    nlohmann::json j;
    j["seed"] = cfg.seed;
    j["buildings"] = c.buildings.size();
    j["patches"] = c.patches.size();
    j["streets"] = c.streets.size();
    size_t streetTrees = 0;
    for (const auto& t : c.trees) streetTrees += t.street;
    j["trees"] = {{"park", c.trees.size() - streetTrees}, {"street", streetTrees}};
    std::array<size_t, city::kRoofStyleCount> roofs{};
    size_t landmarks = 0;
    for (const auto& b : c.buildings) {
        roofs[size_t(b.roof)]++;
        landmarks += b.landmark;
    }
    for (int r = 0; r < city::kRoofStyleCount; ++r) j["roofs"][city::roofStyleName(city::RoofStyle(r))] = roofs[r];
    j["landmarks"] = landmarks;
    j["extent_m"] = {c.bounds.max.x - c.bounds.min.x, c.bounds.max.y - c.bounds.min.y};
    j["generate_s"] = genS;
    j["generate_peak_rss_mib"] = genPeak;
    if (p.isSet("mesh")) {
        t0 = std::chrono::steady_clock::now();
        city::CityMesh m = city::meshCity(c);
        j["mesh_s"] = secondsSince(t0);
        j["triangles"] = m.indices.size() / 3;
        j["vertices"] = m.vertices.size();
        j["edges"] = m.edges.size();
        j["mesh_peak_rss_mib"] = peakRssMiB();
    }
    const size_t modelBytes = models::cityModelBytes(c);
    j["city_model_bytes"] = modelBytes;
    j["city_model_bytes_per_building"] = double(modelBytes) / double(std::max<size_t>(c.buildings.size(), 1));
    if (!tilesetPath.empty()) {
        t0 = std::chrono::steady_clock::now();
        cli::ProgressLine writing("writing " + tilesetPath, !quiet);
        models::TilesetExportOptions opts;
        opts.implicitTiling = tiling == "implicit";
        opts.progress = [&](size_t done, size_t total) { writing(float(done) / float(std::max<size_t>(total, 1))); };
        const models::TilesetExportSummary s = models::writeCityTileset(tilesetPath, c, opts);
        j["tileset"] = {{"path", tilesetPath}, {"tiles", s.tiles}, {"contents", s.contentFiles}, {"depth", s.depth},
                        {"write_s", secondsSince(t0)}, {"peak_rss_mib", peakRssMiB()}};
    }
    if (p.isSet("json")) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("%zu buildings in %zu patches, %zu streets, %zu landmarks, %.0f x %.0f m\n", c.buildings.size(),
                    c.patches.size(), c.streets.size(), landmarks, double(j["extent_m"][0]), double(j["extent_m"][1]));
        std::printf("roofs: flat %zu, hip %zu, gable %zu, pyramid %zu\n", roofs[0], roofs[1], roofs[2], roofs[3]);
        std::printf("trees: %zu in parks, %zu along arterials\n", c.trees.size() - streetTrees, streetTrees);
        std::printf("generated in %.3f s, peak memory %.0f MiB; the city model holds %.0f bytes a building\n", genS,
                    genPeak, double(j["city_model_bytes_per_building"]));
        if (p.isSet("mesh"))
            std::printf("meshed in %.3f s: %zu triangles, %zu feature edges, peak memory %.0f MiB\n",
                        double(j["mesh_s"]), size_t(j["triangles"]), size_t(j["edges"]), double(j["mesh_peak_rss_mib"]));
        if (j.contains("tileset"))
            std::printf("wrote %s in %.3f s: %u tiles, %u content files, depth %d, peak memory %.0f MiB\n",
                        tilesetPath.c_str(), double(j["tileset"]["write_s"]), unsigned(j["tileset"]["tiles"]),
                        unsigned(j["tileset"]["contents"]), int(j["tileset"]["depth"]), double(j["tileset"]["peak_rss_mib"]));
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-citygen", [&] { return citygen(argc, argv); });
}
