// meshCity's optional progress (the viewer's progress bar and cancellation):
// from the buildings' share to 1, never decreasing; the mesh the same with
// and without it; what the callback throws abandons the meshing.
#include "city/generator.hpp"
#include "city/mesh.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace vedute::city;

struct Abandoned {};

TEST(MeshProgress, ReportsUpToOneAndLeavesTheMeshAlone) {
    GeneratorConfig cfg;
    cfg.buildings = 5000;
    cfg.seed = 4;
    const City c = generateCity(cfg);
    std::vector<float> seen;
    const CityMesh a = meshCity(c, [&](float f) { seen.push_back(f); });
    const CityMesh b = meshCity(c);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t i = 0; i < a.vertices.size(); ++i) ASSERT_EQ(a.vertices[i].pos, b.vertices[i].pos) << i;
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.edges.size(), b.edges.size());
    EXPECT_EQ(a.buildings.size(), b.buildings.size());
    ASSERT_EQ(seen.size(), 5000u / 1024u + 1u);  // every 1024 buildings, and the end
    for (size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i], seen[i - 1]) << i;
    EXPECT_GT(seen.front(), 0.0f);
    EXPECT_EQ(seen.back(), 1.0f);
}

TEST(MeshProgress, WhatTheCallbackThrowsAbandonsTheMeshing) {
    GeneratorConfig cfg;
    cfg.buildings = 3000;
    const City c = generateCity(cfg);
    int calls = 0;
    EXPECT_THROW(meshCity(c,
                          [&](float) {
                              if (++calls == 2) throw Abandoned{};
                          }),
                 Abandoned);
    EXPECT_EQ(calls, 2);
}

}  // namespace
