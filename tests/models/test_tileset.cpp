// 3D Tiles tilesets loaded whole (issue 15): the real 3D BAG tileset of
// Sibbe (implicit quadtree, root.transform to ECEF, content files missing)
// and CesiumGS samples (a sparse implicit quadtree, multiple contents).
#include "models/geo_frame.hpp"
#include "models/model.hpp"
#include "models/tileset_loader.hpp"

#include "test_support.hpp"
#include "tileset_test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace {

namespace fs = std::filesystem;
using namespace tileset_test;
using vedute::models::loadModel;


TEST(Tileset, Sibbe3dBagStandsUprightTilesSideBySide) {
    VEDUTE_REQUIRE_DATA("city-gltf-3dbag-sibbe/tileset.json");
    EXPECT_TRUE(vedute::models::isTileset(file));
    const LoadedModel m = loadModel(file);
    EXPECT_EQ(m.format, "3D Tiles");
    ASSERT_TRUE(m.geoFrame.geocentric) << m.geoFrame.describe();
    EXPECT_NEAR(m.geoFrame.latitudeDeg, 50.84, 0.05);  // Sibbe, Limburg
    EXPECT_NEAR(m.geoFrame.longitudeDeg, 5.85, 0.05);
    EXPECT_GE(uprightShare(m, 10.0), 0.75);
    EXPECT_NEAR(m.mesh.boundsMin.z, 0.0f, 1e-3f);  // the frame's origin at the model's bottom

    // ADD refinement: the two present contents (levels 1 and 2), the four absent ones warned of.
    EXPECT_EQ(m.mesh.buildings.size(), 23u + 171u);
    const auto boxes = contentBoxes(m);
    ASSERT_EQ(boxes.size(), 2u);
    ASSERT_TRUE(boxes.count("1_1_0.glb") && boxes.count("2_3_2.glb"));
    for (const char* missing : {"1_0_0.glb", "1_0_1.glb", "2_2_3.glb", "2_3_3.glb"})
        EXPECT_EQ(warningsMentioning(m, missing), 1u) << missing;
    EXPECT_EQ(warningsMentioning(m, "tile 2/2/3"), 1u);  // the tile named too

    // Not stacked: the contents' centres lie apart, each in its quadrant of
    // the root region (x: west -> east, y: south -> north), every vertex inside it.
    const glm::dvec3 a = boxes.at("1_1_0.glb").centre(), b = boxes.at("2_3_2.glb").centre();
    EXPECT_GT(glm::length(glm::dvec2(a - b)), 50.0);
    std::ifstream in(file);
    const auto region = nlohmann::json::parse(in)["root"]["boundingVolume"]["region"];
    const double west = region[0], south = region[1], east = region[2], north = region[3];
    auto fraction = [&](glm::dvec3 local) {  // (east share, north share) of the region
        const glm::dvec3 ecef = glm::dvec3(m.geoFrame.localToEcef * glm::dvec4(local, 1.0));
        double lat, lon, h;
        vedute::models::ecefToGeodetic(ecef, lat, lon, h);
        return glm::dvec2((lon * M_PI / 180 - west) / (east - west), (lat * M_PI / 180 - south) / (north - south));
    };
    const glm::dvec2 fa = fraction(a), fb = fraction(b);
    EXPECT_TRUE(fa.x > 0.5 && fa.x < 1.0 && fa.y > 0.0 && fa.y < 0.5) << fa.x << " " << fa.y;     // level 1 (1, 0)
    EXPECT_TRUE(fb.x > 0.75 && fb.x < 1.0 && fb.y > 0.5 && fb.y < 0.75) << fb.x << " " << fb.y;  // level 2 (3, 2)
    for (size_t k = 0; k < m.mesh.vertices.size(); k += 97) {
        const glm::dvec2 f = fraction(glm::dvec3(m.mesh.vertices[k].pos));
        ASSERT_TRUE(f.x > -0.02 && f.x < 1.02 && f.y > -0.02 && f.y < 1.02) << k << ": " << f.x << " " << f.y;
    }
}

TEST(Tileset, SparseImplicitQuadtreeLoadsExactlyTheAvailableContents) {
    VEDUTE_REQUIRE_DATA("3dtiles-samples/1.1/SparseImplicitQuadtree/tileset.json");
    const LoadedModel m = loadModel(file);
    EXPECT_FALSE(m.geoFrame.geocentric);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    // The sample's README: 32 tiles of level 5 have content, no other tile has.
    const auto boxes = contentBoxes(m);
    EXPECT_EQ(boxes.size(), 32u);
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(fs::path(file).parent_path() / "content")) files.insert(e.path().filename().string());
    std::set<std::string> loaded;
    const std::regex name("content_5__([0-9]+)_([0-9]+)\\.glb");
    for (const auto& [f, box] : boxes) {
        loaded.insert(f);
        std::smatch xy;
        ASSERT_TRUE(std::regex_match(f, xy, name)) << f;
        // Its quadrant of the unit square (the root box), 1/32 a side at level 5.
        const double x = std::stod(xy[1]), y = std::stod(xy[2]), cell = 1.0 / 32;
        const glm::dvec3 c = box.centre();
        EXPECT_TRUE(c.x > x * cell && c.x < (x + 1) * cell && c.y > y * cell && c.y < (y + 1) * cell)
            << f << " centre " << c.x << ", " << c.y;
    }
    EXPECT_EQ(loaded, files);
}

TEST(Tileset, MultipleContentsPointContentSkippedWithWarning) {
    VEDUTE_REQUIRE_DATA("3dtiles-samples/1.1/MultipleContents/tileset.json");
    const LoadedModel m = loadModel(file);
    const auto boxes = contentBoxes(m);
    ASSERT_EQ(boxes.size(), 1u);
    EXPECT_TRUE(boxes.count("planeTriangles.glb"));
    ASSERT_EQ(warningsMentioning(m, "planePoints.glb"), 1u);
    EXPECT_EQ(warningsMentioning(m, "point"), 1u);
}

TEST(Tileset, DiscreteLodWithMissingFinestLevelFallsBackToTheNextOne) {
    VEDUTE_REQUIRE_DATA("3dtiles-samples/1.0/TilesetWithDiscreteLOD/tileset.json");
    // REPLACE with dragon_high.b3dm absent: the medium dragon stands in, the low one is replaced.
    const LoadedModel m = loadModel(file);
    EXPECT_EQ(warningsMentioning(m, "dragon_high.b3dm"), 1u);
    const auto boxes = tileset_test::contentBoxes(m);
    ASSERT_EQ(boxes.size(), 1u);
    EXPECT_NE(boxes.begin()->first.find("dragon_medium.b3dm"), std::string::npos) << boxes.begin()->first;
    const LoadedModel medium = loadModel(file.substr(0, file.rfind('/')) + "/dragon_medium.b3dm");
    EXPECT_EQ(m.mesh.indices.size(), medium.mesh.indices.size());
}

// b3dm contents through the tileset: one object per batch id of each tile.
TEST(Tileset, B3dmTilesGiveOneObjectPerBatchId) {
    VEDUTE_REQUIRE_DATA("3dtiles-samples/1.0/TilesetWithRequestVolume/city/tileset.json");
    const LoadedModel m = loadModel(file);
    const std::string dir = file.substr(0, file.rfind('/'));
    size_t objects = 0;
    for (const char* tile : {"ll", "lr", "ul", "ur"})
        objects += loadModel(dir + "/" + tile + ".b3dm").mesh.buildings.size();
    EXPECT_GT(objects, 4u);
    EXPECT_EQ(m.mesh.buildings.size(), objects);
    EXPECT_EQ(tileset_test::contentBoxes(m).size(), 4u);
    EXPECT_TRUE(m.geoFrame.geocentric) << "the city sits on the Earth (RTC_CENTER in ECEF)";
}

}  // namespace
