// vedute-citygen: generates a synthetic city (and optionally its meshes)
// without rendering, and reports its size, time and peak memory. The
// generator numbers in BENCHMARKS.md come from here.
#include "common/app_options.hpp"
#include "common/cli.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "core/error.hpp"

#include <nlohmann/json.hpp>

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
    if (p.isSet("json")) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("%zu buildings in %zu patches, %zu streets, %zu landmarks, %.0f x %.0f m\n", c.buildings.size(),
                    c.patches.size(), c.streets.size(), landmarks, double(j["extent_m"][0]), double(j["extent_m"][1]));
        std::printf("roofs: flat %zu, hip %zu, gable %zu, pyramid %zu\n", roofs[0], roofs[1], roofs[2], roofs[3]);
        std::printf("trees: %zu in parks, %zu along arterials\n", c.trees.size() - streetTrees, streetTrees);
        std::printf("generated in %.3f s, peak memory %.0f MiB\n", genS, genPeak);
        if (p.isSet("mesh"))
            std::printf("meshed in %.3f s: %zu triangles, %zu feature edges, peak memory %.0f MiB\n",
                        double(j["mesh_s"]), size_t(j["triangles"]), size_t(j["edges"]), double(j["mesh_peak_rss_mib"]));
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-citygen", [&] { return citygen(argc, argv); });
}
