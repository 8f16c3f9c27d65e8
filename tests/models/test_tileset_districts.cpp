// District boxes (tileset_districts.hpp, issue 15): the inner tiles of a
// written city above its generalized prisms draw a box per cell of their
// square, so a far view that stops refining there still shows the city.
#include "models/tileset_districts.hpp"

#include <gtest/gtest.h>

using namespace vedute;
using models::tileset_export::Box;
using models::tileset_export::DistrictBox;

namespace {

Box box(glm::vec2 lo, glm::vec2 hi, float height) {
    Box b;
    b.grow(glm::vec3(lo, 0.0f));
    b.grow(glm::vec3(hi, height));
    return b;
}

}  // namespace

TEST(TilesetDistricts, ACellIsTheUnionOfItsPrismsAsTallAsTheirAreaWeightedMean) {
    // A 100 m square in a 2x2 grid: cells of 50 m.
    const std::vector<Box> prisms = {
        box({5, 5}, {15, 15}, 10.0f),   // 100 m², 10 m
        box({20, 5}, {40, 20}, 20.0f),  // 300 m², 20 m: the same cell
        box({60, 60}, {70, 70}, 30.0f), // the far cell
        box({40, 70}, {58, 80}, 5.0f),  // centre in the upper-left cell, reaching into the next: not cut
    };
    const auto d = models::tileset_export::districtBoxes(prisms, {0, 1, 2, 3}, {0.0f, 0.0f}, 100.0f, 2);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d[0].lo, glm::vec2(5, 5));
    EXPECT_EQ(d[0].hi, glm::vec2(40, 20));
    EXPECT_FLOAT_EQ(d[0].height, (10.0f * 100.0f + 20.0f * 300.0f) / 400.0f);
    EXPECT_EQ(d[1].lo, glm::vec2(40, 70));
    EXPECT_EQ(d[1].hi, glm::vec2(58, 80)) << "a cell holds its prisms whole";
    EXPECT_FLOAT_EQ(d[1].height, 5.0f);
    EXPECT_EQ(d[2].lo, glm::vec2(60, 60));
    EXPECT_FLOAT_EQ(d[2].height, 30.0f);
}

TEST(TilesetDistricts, OnlyThePrismsAskedForCountAndEachBoxIsAClosedPrism) {
    const std::vector<Box> prisms = {box({0, 0}, {10, 10}, 10.0f), box({80, 80}, {90, 90}, 50.0f)};
    const auto d = models::tileset_export::districtBoxes(prisms, {1}, {0.0f, 0.0f}, 100.0f);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_FLOAT_EQ(d[0].height, 50.0f);
    city::CityMesh mesh;
    models::tileset_export::meshDistricts(d, mesh);
    ASSERT_EQ(mesh.buildings.size(), 1u);
    // Four walls, a roof and a bottom: 6 quads; 12 edges (4 around the top and bottom, 4 corners).
    EXPECT_EQ(mesh.buildings[0].indexCount, 36u);
    EXPECT_EQ(mesh.buildings[0].edgeCount, 12u);
    EXPECT_EQ(mesh.vertices[mesh.indices[0]].pos.z, 0.0f) << "standing on the ground";
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (uint32_t k : mesh.indices) lo = glm::min(lo, mesh.vertices[k].pos), hi = glm::max(hi, mesh.vertices[k].pos);
    EXPECT_EQ(lo, glm::vec3(80, 80, 0));
    EXPECT_EQ(hi, glm::vec3(90, 90, 50));
}
