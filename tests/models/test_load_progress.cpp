// The model loaders' progress callback (LoadOptions::progress, for the
// viewer's background loading): reported from 0 to 1, never decreasing,
// more than the two ends; the loaded model the same with and without it;
// and what the callback throws (the viewer's cancellation) comes out of
// loadModel unchanged, not as a load error.
#include "models/model.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace vedute;

struct Abandoned {};  // not a std::exception, as the viewer's cancellation

void expectSameModel(const models::LoadedModel& a, const models::LoadedModel& b) {
    ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
    EXPECT_EQ(a.mesh.indices, b.mesh.indices);
    ASSERT_EQ(a.mesh.edges.size(), b.mesh.edges.size());
    for (size_t i = 0; i < a.mesh.vertices.size(); ++i) ASSERT_EQ(a.mesh.vertices[i].pos, b.mesh.vertices[i].pos) << i;
    EXPECT_EQ(a.mesh.buildings.size(), b.mesh.buildings.size());
    EXPECT_EQ(a.objectNames, b.objectNames);
    EXPECT_EQ(a.warnings, b.warnings);
    EXPECT_EQ(a.origin, b.origin);
}

class LoadProgress : public ::testing::TestWithParam<const char*> {};

TEST_P(LoadProgress, GoesFromZeroToOneAndLeavesTheModelAlone) {
    const auto dir = test::testDataDir();
    if (!dir) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const std::string file = *dir + "/" + GetParam();
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    std::vector<float> seen;
    models::LoadOptions withProgress;
    withProgress.progress = [&](float f) { seen.push_back(f); };
    const models::LoadedModel a = models::loadModel(file, withProgress);
    const models::LoadedModel b = models::loadModel(file);
    expectSameModel(a, b);
    ASSERT_GE(seen.size(), 3u) << "only the two ends reported";
    EXPECT_EQ(seen.front(), 0.0f);
    EXPECT_EQ(seen.back(), 1.0f);
    for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]) << i;
}

TEST_P(LoadProgress, WhatTheCallbackThrowsAbandonsTheLoad) {
    const auto dir = test::testDataDir();
    if (!dir) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    models::LoadOptions o;
    int calls = 0;
    o.progress = [&](float f) {
        if (f > 0.0f) throw Abandoned{};  // the first report after the start
        ++calls;
    };
    EXPECT_THROW(models::loadModel(*dir + "/" + GetParam(), o), Abandoned);
    EXPECT_EQ(calls, 1);
}

INSTANTIATE_TEST_SUITE_P(Formats, LoadProgress,
                         ::testing::Values("city-gltf-cityjson2gltf/delft/delft.gltf", "cityjson-cjio-testdata/delft.json",
                                           "cityjson-3dbag-samples/cjseq/3dbag_b2.city.jsonl",
                                           "osm-buildings/osmnx_planet_10.068_48.135_10.071_48.137.osm"));

}  // namespace
