#include "city/city.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace vedute::city;

namespace {

Building box(float length, float width, RoofStyle roof, float pitch) {
    Building b;
    b.footprint.pts[0] = {0, 0};
    b.footprint.pts[1] = {length, 0};
    b.footprint.pts[2] = {length, width};
    b.footprint.pts[3] = {0, width};
    b.footprint.count = 4;
    b.axis = {1, 0};
    b.roof = roof;
    b.roofPitchDeg = pitch;
    return b;
}

}  // namespace

TEST(CityModel, RoofRiseFromTheShortSide) {
    EXPECT_EQ(roofRise(box(12, 8, RoofStyle::Flat, 0)), 0.0f);
    EXPECT_NEAR(roofRise(box(12, 8, RoofStyle::Gable, 45)), 4.0f, 1e-5f);
    EXPECT_NEAR(roofRise(box(12, 8, RoofStyle::Hip, 45)), 4.0f, 1e-5f);
    EXPECT_NEAR(roofRise(box(12, 8, RoofStyle::Pyramid, 30)), 4.0f * std::tan(30.0f * 3.14159265f / 180.0f), 1e-5f);
    // A gable's ridge follows the axis, so along the long side the short side sets the rise.
    Building b = box(8, 12, RoofStyle::Gable, 45);
    b.axis = {0, 1};
    EXPECT_NEAR(roofRise(b), 4.0f, 1e-5f);
}

TEST(CityModel, Names) {
    EXPECT_EQ(std::string(roofStyleName(RoofStyle::Gable)), "gable");
    EXPECT_EQ(std::string(roofStyleName(RoofStyle::Pyramid)), "pyramid");
    EXPECT_EQ(std::string(patchKindName(PatchKind::Square)), "square");
    EXPECT_EQ(std::string(patchKindName(PatchKind::Park)), "park");
}

TEST(CityModel, HashSeesEverySmallChange) {
    City c;
    c.nodes = {{glm::dvec2(0, 0)}, {glm::dvec2(10, 0)}};
    c.streets = {{0, 1, 12.0f, false}};
    c.patches.resize(1);
    c.buildings = {box(10, 6, RoofStyle::Hip, 30)};
    const uint64_t h = hashCity(c);
    EXPECT_EQ(hashCity(c), h);

    City d = c;
    d.buildings[0].height = std::nextafter(d.buildings[0].height, 100.0f);
    EXPECT_NE(hashCity(d), h);
    d = c;
    d.nodes[1].pos.y = 1e-12;
    EXPECT_NE(hashCity(d), h);
    d = c;
    d.streets[0].arterial = true;
    EXPECT_NE(hashCity(d), h);
    d = c;
    d.patches[0].kind = PatchKind::Park;
    EXPECT_NE(hashCity(d), h);
    d = c;
    d.buildings[0].landmark = true;
    EXPECT_NE(hashCity(d), h);
    d = c;
    d.maxHeight = 1.0f;
    EXPECT_NE(hashCity(d), h);
    d = c;
    d.trees.push_back(Tree{});
    const uint64_t withTree = hashCity(d);
    EXPECT_NE(withTree, h);
    City e = d;
    e.trees[0].crownRadius = std::nextafter(e.trees[0].crownRadius, 10.0f);
    EXPECT_NE(hashCity(e), withTree);
    e = d;
    e.trees[0].street = true;
    EXPECT_NE(hashCity(e), withTree);
    e = d;
    e.patches[0].treeCount = 1;
    EXPECT_NE(hashCity(e), withTree);
}
