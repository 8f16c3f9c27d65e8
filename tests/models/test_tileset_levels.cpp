// Tilesets loaded with every level (LoadOptions::tileLod, issue 15): the
// tile tree kept (bounding spheres, geometric errors, refinement, parents,
// children breadth first), every object tagged with its tile and inside
// that tile's sphere; tiles whose content is missing dropped (their parent
// stands alone); the real 3D BAG tileset still upright.
#include "models/model.hpp"
#include "models/tileset_export.hpp"
#include "small_city.hpp"
#include "test_support.hpp"
#include "tileset_test_util.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace vedute;

namespace {

models::LoadOptions byLevel() {
    models::LoadOptions o;
    o.tileLod = true;
    return o;
}

// The table's own consistency: breadth first, children consecutive and
// pointing back, depths, errors not growing down the tree, objects
// consecutive per tile and inside its sphere (1 cm of slack).
void expectConsistentTable(const city::CityMesh& mesh) {
    const auto& tiles = mesh.tiles;
    ASSERT_FALSE(tiles.empty());
    EXPECT_EQ(tiles[0].parent, city::kNoTile);
    EXPECT_EQ(tiles[0].depth, 0u);
    for (uint32_t i = 0; i < tiles.size(); ++i) {
        const city::MeshTile& t = tiles[i];
        if (i > 0) {
            ASSERT_LT(t.parent, i) << "tile " << i << ": its parent comes first";
            EXPECT_EQ(t.depth, tiles[t.parent].depth + 1) << "tile " << i;
            EXPECT_LE(t.geometricError, tiles[t.parent].geometricError) << "tile " << i;
        }
        for (uint32_t c = t.firstChild; c < t.firstChild + t.childCount; ++c) {
            ASSERT_LT(c, tiles.size());
            EXPECT_EQ(tiles[c].parent, i) << "child " << c << " of tile " << i;
        }
        for (uint32_t b = t.firstObject; b < t.firstObject + t.objectCount; ++b) {
            ASSERT_EQ(mesh.buildings.at(b).tile, i) << "object " << b;
            const city::BuildingRange& r = mesh.buildings[b];
            for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k)
                ASSERT_LE(glm::length(mesh.vertices[mesh.indices[k]].pos - t.centre), t.radius + 0.01f)
                    << "object " << b << " of tile " << i << " outside its sphere";
        }
    }
    uint32_t tagged = 0;
    for (const auto& r : mesh.buildings) tagged += r.tile < tiles.size();
    EXPECT_EQ(tagged, mesh.buildings.size()) << "every object has its tile";
}

TEST(TilesetLevels, AWrittenCityKeepsEveryLevelEachObjectTaggedWithItsTile) {
    const city::City c = test::generatedCity(300, 3);
    const city::CityMesh mesh = city::meshCity(c);
    const fs::path dir = fs::temp_directory_path() / ("vedute_tileset_levels_city_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 60;
    const auto summary = models::writeTileset((dir / "tileset.json").string(), mesh, glm::dvec3(0.0), {}, {}, opts);
    ASSERT_GE(summary.depth, 2);

    const models::LoadedModel finest = models::loadModel((dir / "tileset.json").string());
    EXPECT_TRUE(finest.mesh.tiles.empty()) << "without tileLod: no tile table";
    const models::LoadedModel all = models::loadModel((dir / "tileset.json").string(), byLevel());
    // Every level: the ground (root), the prisms and districts (inner tiles) and the leaves' objects.
    EXPECT_EQ(finest.mesh.buildings.size(), summary.leafObjects + summary.grounds);
    EXPECT_GT(summary.districts, 0u);
    EXPECT_EQ(all.mesh.buildings.size(), summary.leafObjects + summary.prisms + summary.districts + summary.grounds);
    EXPECT_EQ(all.mesh.tiles.size(), summary.tiles);
    expectConsistentTable(all.mesh);
    EXPECT_TRUE(all.mesh.tiles[0].add) << "the writer's root is ADD";
    EXPECT_GT(all.mesh.tiles[0].objectCount, 0u);
    size_t leaves = 0;
    for (size_t i = 1; i < all.mesh.tiles.size(); ++i) {
        const city::MeshTile& t = all.mesh.tiles[i];
        EXPECT_FALSE(t.add) << "tile " << i << " REPLACE";
        EXPECT_TRUE(t.resident);
        // Every tile draws something (objects, prisms or districts): each
        // inner square of this city holds prism centres (a property of the
        // city, not a rule of the writer).
        EXPECT_GT(t.objectCount, 0u) << "tile " << i;
        if (t.childCount == 0) {
            ++leaves;
            EXPECT_EQ(t.geometricError, 0.0f);
        } else {
            EXPECT_GT(t.geometricError, 0.0f);
        }
    }
    EXPECT_GT(leaves, 2u);
    // Above the prisms' tiles each level's error is at least twice its children's.
    size_t checked = 0;
    for (const city::MeshTile& t : all.mesh.tiles) {
        bool innerChildren = t.childCount > 0;
        float childError = 0.0f;
        for (uint32_t k = t.firstChild; k < t.firstChild + t.childCount; ++k) {
            innerChildren = innerChildren && all.mesh.tiles[k].childCount > 0;
            childError = std::max(childError, all.mesh.tiles[k].geometricError);
        }
        if (!innerChildren || t.add) continue;
        EXPECT_GE(t.geometricError, 2.0f * childError);
        ++checked;
    }
    EXPECT_GT(checked, 0u);
    // The same frame either way: the finest level's vertices are the tagged load's leaves'.
    EXPECT_EQ(all.origin, finest.origin);
    EXPECT_NEAR(all.mesh.boundsMin.z, finest.mesh.boundsMin.z, 1e-3f);
}

TEST(TilesetLevels, DiscreteLodMissingFinestFileLeavesTwoLevels) {
    VEDUTE_REQUIRE_DATA("3dtiles-samples/1.0/TilesetWithDiscreteLOD/tileset.json");
    const models::LoadedModel m = models::loadModel(file, byLevel());
    EXPECT_EQ(tileset_test::warningsMentioning(m, "dragon_high.b3dm"), 1u);
    // dragon_low (error 1) over dragon_medium (0.1); the missing dragon_high's tile dropped.
    ASSERT_EQ(m.mesh.tiles.size(), 2u);
    EXPECT_FLOAT_EQ(m.mesh.tiles[0].geometricError, 1.0f);
    EXPECT_FLOAT_EQ(m.mesh.tiles[1].geometricError, 0.1f);
    EXPECT_EQ(m.mesh.tiles[0].childCount, 1u);
    EXPECT_EQ(m.mesh.tiles[1].childCount, 0u);
    expectConsistentTable(m.mesh);
    for (uint32_t i = 0; i < m.mesh.buildings.size(); ++i) {
        const std::string content = tileset_test::contentOf(m, i);
        EXPECT_EQ(m.mesh.buildings[i].tile, content == "dragon_low.b3dm" ? 0u : 1u) << content;
    }
}

TEST(TilesetLevels, Sibbe3dBagByLevelStillUprightEveryObjectTagged) {
    VEDUTE_REQUIRE_DATA("city-gltf-3dbag-sibbe/tileset.json");
    const models::LoadedModel whole = models::loadModel(file);
    const models::LoadedModel m = models::loadModel(file, byLevel());
    ASSERT_TRUE(m.geoFrame.geocentric);
    // ADD all the way: the same two contents either way, in the same frame.
    EXPECT_EQ(m.mesh.buildings.size(), whole.mesh.buildings.size());
    EXPECT_EQ(m.mesh.vertices.size(), whole.mesh.vertices.size());
    EXPECT_NEAR(glm::length(m.geoFrame.originEcef - whole.geoFrame.originEcef), 0.0, 1e-3);
    // The same vertices as the whole load, which stands upright (test_tileset.cpp).
    EXPECT_LT(glm::length(m.mesh.boundsMin - whole.mesh.boundsMin), 1e-3f);
    EXPECT_LT(glm::length(m.mesh.boundsMax - whole.mesh.boundsMax), 1e-3f);
    // The region's spheres in the local frame: the root's holds everything.
    expectConsistentTable(m.mesh);
    for (const auto& t : m.mesh.tiles) EXPECT_TRUE(t.add);
    const city::MeshTile& root = m.mesh.tiles[0];
    for (size_t k = 0; k < m.mesh.vertices.size(); k += 7)
        ASSERT_LE(glm::length(m.mesh.vertices[k].pos - root.centre), root.radius) << k;
    EXPECT_LT(root.radius, 3000.0f) << "the root region: about 4 km a side";
    EXPECT_GT(root.radius, 2500.0f);
    // Levels 0..2 of the implicit tree, errors halving from the root's 2000 m.
    EXPECT_FLOAT_EQ(root.geometricError, 2000.0f);
    uint32_t deepest = 0;
    for (const auto& t : m.mesh.tiles) {
        deepest = std::max(deepest, t.depth);
        EXPECT_FLOAT_EQ(t.geometricError, 2000.0f / float(1u << t.depth));
    }
    EXPECT_EQ(deepest, 2u);
}

}  // namespace
