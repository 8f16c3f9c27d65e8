// --guess-edges (issue 15): the shared model options ask the glTF loader to
// guess edges from crease angles even where the file names them.
#include "common/app_options.hpp"
#include "common/cli.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace vedute;

namespace {

cli::CityOptions cityOptions(const std::vector<std::string>& args) {
    cli::Parser p("test", "[options]", "A test.");
    cli::addCityOptions(p);
    std::vector<const char*> argv = {"test"};
    for (const auto& a : args) argv.push_back(a.c_str());
    p.parse(int(argv.size()), argv.data());
    return cli::readCityOptions(p);
}

TEST(GuessEdgesOption, SetsTheLoadOption) {
    EXPECT_FALSE(cityOptions({}).load.guessEdges);
    EXPECT_TRUE(cityOptions({"--guess-edges"}).load.guessEdges);
    EXPECT_TRUE(cityOptions({"--model", "x.glb", "--guess-edges", "--lod", "2"}).load.guessEdges);
}

}  // namespace
