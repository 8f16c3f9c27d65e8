// vedute-citygen --tileset (issue 15): a synthetic city written straight to
// a tileset, tile by tile, reads back with every building; a bad path is a
// one-line error.
#include "app_run.hpp"

#include "models/model.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using vedute::test::CliResult;

namespace {

CliResult citygen(const std::string& args) { return vedute::test::runCommand(std::string(VEDUTE_CITYGEN_EXE) + " " + args); }

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("vedute_citygen_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

}  // namespace

TEST(CitygenCli, WritesATilesetThatReadsBackWithEveryBuilding) {
    for (const char* tiling : {"explicit", "implicit"}) {
        SCOPED_TRACE(tiling);
        const fs::path dir = freshDir(tiling);
        const CliResult r = citygen("--buildings 2500 --seed 3 --json --export-tiling " + std::string(tiling) +
                                    " --tileset " + (dir / "tileset.json").string());
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const nlohmann::json j = nlohmann::json::parse(r.output);
        EXPECT_GE(j["tileset"]["depth"].get<int>(), 1);
        EXPECT_GT(j["tileset"]["contents"].get<int>(), 2);
        EXPECT_GT(j["city_model_bytes_per_building"].get<double>(), 50.0);
        const vedute::models::LoadedModel m = vedute::models::loadModel((dir / "tileset.json").string());
        const size_t buildings = size_t(std::count_if(m.objectNames.begin(), m.objectNames.end(),
                                                      [](const std::string& n) { return n.rfind("building ", 0) == 0; }));
        EXPECT_EQ(buildings, 2500u);
        EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
        fs::remove_all(dir);
    }
    const CliResult bad = citygen("--buildings 10 --tileset /tmp/city.glb");
    EXPECT_EQ(bad.exitCode, 3) << bad.output;
    EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1) << bad.output;
    EXPECT_NE(bad.output.find("/tmp/city.glb: --tileset writes a tileset's .json"), std::string::npos) << bad.output;
}
