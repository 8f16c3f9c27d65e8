// A city written as a 3D Tiles 1.1 tileset (issue 15): a tree whose leaves
// hold every object exactly once, inner tiles the generalized prisms, the
// ground in an ADD root, boxes that hold what they bound, errors that shrink
// down the tree, the frame in the root transform; bad paths are one-line
// errors and leave no tileset.json.
#include "core/error.hpp"
#include "models/model.hpp"
#include "models/tileset_export.hpp"
#include "small_city.hpp"
#include "test_support.hpp"

#include "render/camera.hpp"
#include "render/style_file.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;
using namespace vedute;
using json = nlohmann::json;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("vedute_tileset_export_" + name);
    fs::remove_all(d);
    return d;
}

json readJson(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
}

// The GLB's JSON chunk.
json glbJson(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    const std::string s((std::istreambuf_iterator<char>(in)), {});
    uint32_t len = 0;
    std::memcpy(&len, s.data() + 12, 4);
    return json::parse(s.substr(20, len));
}

struct Walk {
    const fs::path dir;
    // Each content is one primitive whose objects are features
    // (EXT_mesh_features, a property table naming them): read back as one
    // object per feature, the names and classes from the table.
    void checkFeatures(const std::string& uri, const models::LoadedModel& m) const {
        const json j = glbJson(dir / uri);
        ASSERT_EQ(j["extensionsUsed"], json({"EXT_mesh_features", "EXT_structural_metadata"})) << uri;
        ASSERT_EQ(j["meshes"].size(), 1u) << uri;
        const json& prim = j["meshes"][0]["primitives"][0];
        const json& ids = prim["extensions"]["EXT_mesh_features"]["featureIds"][0];
        EXPECT_EQ(ids["attribute"], 0);
        EXPECT_TRUE(prim["attributes"].contains("_FEATURE_ID_0"));
        const json& table = j["extensions"]["EXT_structural_metadata"]["propertyTables"][0];
        EXPECT_EQ(ids["featureCount"], table["count"]);
        EXPECT_EQ(ids["featureCount"].get<size_t>(), m.mesh.buildings.size()) << uri << ": one object per feature";
        for (uint32_t i = 0; i < m.mesh.buildings.size(); ++i) {
            EXPECT_EQ(m.attributes.find(i, "name"), m.objectNames[i]);
            const std::string_view cls = m.attributes.find(i, "class");
            EXPECT_TRUE(cls == "building" || cls == "trees" || cls == "block" || cls == "district" || cls == "ground")
                << uri << " object " << i << ": " << cls;
            if (cls != "ground") {
                EXPECT_GT(std::stod(std::string(m.attributes.find(i, "height"))), 0.5) << uri << " object " << i;
            }
        }
    }
    std::multiset<std::string> leafNames, prismNames, districtNames;
    size_t leafGroundIndices = 0;  // the block surfaces the leaves hold
    std::map<std::string, std::string> roofs;  // by object name: the property table's
    uint32_t tiles = 0;
    void tile(const json& t, double parentError, const glm::vec3& parentLo, const glm::vec3& parentHi) {
        ++tiles;
        const double error = t.at("geometricError").get<double>();
        EXPECT_LE(error, parentError) << "errors shrink down the tree";
        const auto& box = t.at("boundingVolume").at("box");
        const glm::vec3 c(box[0].get<float>(), box[1].get<float>(), box[2].get<float>());
        const glm::vec3 h(box[3].get<float>(), box[7].get<float>(), box[11].get<float>());
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(c - h, parentLo - 0.01f)) &&
                    glm::all(glm::lessThanEqual(c + h, parentHi + 0.01f)))
            << "a child's box lies inside its parent's";
        const bool leaf = !t.contains("children");
        if (t.contains("content")) {
            const std::string uri = t["content"]["uri"];
            const models::LoadedModel m = models::loadModel((dir / uri).string(), [] {
                models::LoadOptions o;
                o.zUp = false;  // 3D Tiles content is Y-up
                return o;
            }());
            checkFeatures(uri, m);
            for (uint32_t i = 0; i < m.mesh.buildings.size(); ++i) {
                if (m.attributes.find(i, "class") == "ground") {
                    EXPECT_TRUE(leaf) << uri << ": ground below the root only in leaves";
                    EXPECT_EQ(m.mesh.buildings[i].edgeCount, 0u) << uri << ": no strokes on the ground";
                    leafGroundIndices += m.mesh.buildings[i].indexCount;
                    continue;
                }
                const bool district = m.attributes.find(i, "class") == "district";
                (leaf ? leafNames : district ? districtNames : prismNames).insert(m.objectNames[i]);
                roofs[m.objectNames[i]] = std::string(m.attributes.find(i, "roof"));
                // Every vertex inside the tile's box (content coordinates are the tileset's).
                const auto& r = m.mesh.buildings[i];
                for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
                    const glm::vec3 p = glm::vec3(m.origin) + m.mesh.vertices[m.mesh.indices[k]].pos;
                    ASSERT_TRUE(glm::all(glm::lessThanEqual(glm::abs(p - c), h + 0.02f))) << uri << " object " << i;
                }
            }
        }
        if (leaf) {
            EXPECT_EQ(error, 0.0);
            return;
        }
        EXPECT_EQ(t.value("refine", std::string()), "REPLACE");
        for (const auto& ch : t["children"]) tile(ch, error, c - h, c + h);
    }
};

}  // namespace

TEST(TilesetExport, LeavesHoldEveryObjectOnceAndInnerTilesThePrisms) {
    const city::City c = test::generatedCity(600, 3);
    const city::CityMesh mesh = city::meshCity(c);
    std::multiset<std::string> objects, prisms;
    for (uint32_t i = 0; i < mesh.buildings.size(); ++i) {
        const auto& b = mesh.buildings[i];
        const std::string name = std::string(b.generalized ? "block " : b.trees ? "trees " : "building ") + std::to_string(i);
        (b.generalized ? prisms : objects).insert(name);
    }
    ASSERT_GT(prisms.size(), 4u);
    const fs::path dir = freshDir("city");
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 60;
    for (const auto& b : c.buildings) opts.facts.push_back({"building", b.height, city::roofStyleName(b.roof)});
    const glm::dvec3 origin(1000.0, -2000.0, 3.0);
    const models::TilesetExportSummary s = models::writeTileset((dir / "tileset.json").string(), mesh, origin, {}, {}, opts);
    EXPECT_GE(s.depth, 2);
    EXPECT_EQ(s.leafObjects, objects.size());
    EXPECT_EQ(s.prisms, prisms.size());

    const json ts = readJson(dir / "tileset.json");
    EXPECT_EQ(ts["asset"]["version"], "1.1");
    const json& root = ts["root"];
    EXPECT_EQ(root["refine"], "ADD");
    // The root transform is the origin's translation (no geocentric frame).
    const auto& m = root["transform"];
    ASSERT_EQ(m.size(), 16u);
    EXPECT_EQ(m[12].get<double>(), origin.x);
    EXPECT_EQ(m[13].get<double>(), origin.y);
    EXPECT_EQ(m[14].get<double>(), origin.z);
    EXPECT_EQ(m[0].get<double>(), 1.0);
    // The ground in the root's own content, one object of its own.
    const models::LoadedModel ground = models::loadModel((dir / root["content"]["uri"].get<std::string>()).string());
    ASSERT_EQ(ground.mesh.buildings.size(), 1u);
    EXPECT_EQ(ground.objectNames[0], "ground");
    EXPECT_LT(ground.mesh.indices.size(), mesh.groundIndexCount) << "the blocks' surfaces are in the leaves";
    for (const auto& v : ground.mesh.vertices) {
        ASSERT_NE(v.surface, city::SurfaceClass::Block) << "no block surface left in the root";
    }
    // No strokes guessed along its patches' borders (meshCity's ground has
    // none; they darkened a far view of a streamed city to a disk).
    EXPECT_EQ(ground.mesh.edges.size(), 0u);
    EXPECT_EQ(ground.mesh.buildings[0].edgeCount, 0u);

    Walk w{dir, {}, {}, {}, 0, {}, 0};
    ASSERT_EQ(root["children"].size(), 1u);
    const auto& box = root["boundingVolume"]["box"];
    const glm::vec3 c0(box[0].get<float>(), box[1].get<float>(), box[2].get<float>());
    const glm::vec3 h0(box[3].get<float>(), box[7].get<float>(), box[11].get<float>());
    w.tile(root["children"][0], root["geometricError"].get<double>(), c0 - h0, c0 + h0);
    EXPECT_EQ(w.leafNames, objects) << "every building and tree group in exactly one leaf";
    EXPECT_EQ(w.prismNames, prisms) << "every prism in exactly one inner tile";
    EXPECT_EQ(ground.mesh.indices.size() + w.leafGroundIndices, mesh.groundIndexCount) << "the ground, each triangle once";
    EXPECT_GT(s.districts, 0u) << "the tiles above the prisms' hold districts";
    EXPECT_EQ(w.districtNames.size(), s.districts);
    EXPECT_EQ(std::set<std::string>(w.districtNames.begin(), w.districtNames.end()).size(), s.districts) << "named once";
    for (size_t i = 0; i < c.buildings.size(); ++i)
        EXPECT_EQ(w.roofs["building " + std::to_string(i)], city::roofStyleName(c.buildings[i].roof)) << i;
    EXPECT_EQ(w.tiles + 1, s.tiles);
}

TEST(TilesetExport, AGeocentricModelKeepsItsFrameInTheRootTransform) {
    const city::City c = test::generatedCity(40, 5);
    const city::CityMesh mesh = city::meshCity(c);
    const models::GeoFrame f = models::enuFrameAt(models::geodeticToEcef(35.68, 139.77, 40.0));
    const fs::path dir = freshDir("geo");
    const glm::dvec3 origin(5.0, 6.0, 0.0);
    models::writeTileset((dir / "tileset.json").string(), mesh, origin, f);
    const json m = readJson(dir / "tileset.json")["root"]["transform"];
    glm::dmat4 t;
    for (int k = 0; k < 16; ++k) t[k / 4][k % 4] = m[size_t(k)].get<double>();
    // The model's local point p is ECEF localToEcef * (origin + p).
    const glm::dvec3 p(12.0, -3.0, 7.5);
    const glm::dvec3 want(f.localToEcef * glm::dvec4(origin + p, 1.0));
    const glm::dvec3 got(t * glm::dvec4(p, 1.0));
    EXPECT_LT(glm::length(got - want), 1e-6);
}

TEST(TilesetExport, BadPathsAreOneLineErrorsAndLeaveNoTileset) {
    const city::CityMesh mesh = city::meshCity(test::generatedCity(20, 1));
    const fs::path dir = freshDir("bad");
    const std::string notJson = (dir / "city.glb").string();
    const std::string e1 = test::errorOf([&] { models::writeTileset(notJson, mesh, {}, {}); });
    EXPECT_NE(e1.find(notJson), std::string::npos) << e1;
    EXPECT_EQ(e1.find('\n'), std::string::npos);
    // A folder where the content folder should be a file: cannot create it.
    fs::create_directories(dir);
    std::ofstream(dir / "content") << "a file";
    const std::string target = (dir / "tileset.json").string();
    const std::string e2 = test::errorOf([&] { models::writeTileset(target, mesh, {}, {}); });
    EXPECT_NE(e2.find("cannot write"), std::string::npos) << e2;
    EXPECT_FALSE(fs::exists(target));
}

// Implicit tiling: one subtree whose availability marks the quadtree's
// nodes (some quadrants are empty), contents by the URI template; read
// back through our loader, the same objects as the explicit tileset.
TEST(TilesetExport, ImplicitTilingReadsBackToTheSameObjects) {
    const city::CityMesh mesh = city::meshCity(test::generatedCity(500, 4));
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 30;
    const fs::path ex = freshDir("explicit"), im = freshDir("implicit");
    const auto se = models::writeTileset((ex / "tileset.json").string(), mesh, {}, {}, {}, opts);
    opts.implicitTiling = true;
    const auto si = models::writeTileset((im / "tileset.json").string(), mesh, {}, {}, {}, opts);
    EXPECT_EQ(si.tiles, se.tiles);
    EXPECT_EQ(si.contentFiles, se.contentFiles);
    ASSERT_GE(si.depth, 2);

    const json ts = readJson(im / "tileset.json");
    const json& tile = ts["root"]["children"][0];
    ASSERT_TRUE(tile.contains("implicitTiling"));
    EXPECT_EQ(tile["implicitTiling"]["subdivisionScheme"], "QUADTREE");
    EXPECT_EQ(tile["implicitTiling"]["availableLevels"], si.depth + 1);
    EXPECT_EQ(tile["content"]["uri"], "content/{level}/{x}/{y}.glb");
    EXPECT_TRUE(fs::exists(im / "subtrees/0/0/0.subtree"));
    // Not every tile of the full quadtree is available (leaves stop early, empty quadrants are left out).
    uint64_t full = 0;
    for (int l = 0; l <= si.depth; ++l) full += uint64_t(1) << (2 * l);
    EXPECT_LT(si.tiles - 1, full);

    const models::LoadedModel a = models::loadModel((ex / "tileset.json").string());
    const models::LoadedModel b = models::loadModel((im / "tileset.json").string());
    EXPECT_EQ(b.mesh.buildings.size(), si.leafObjects + si.grounds) << "every object once, and the ground's parts";
    // The same objects; the ground cut differently (implicit tiles take only
    // the block surfaces that lie inside their squares), the same triangles.
    auto objectsOf = [](const models::LoadedModel& m) {
        std::multiset<std::string> names;
        for (const std::string& n : m.objectNames)
            if (n != "ground") names.insert(n);
        return names;
    };
    EXPECT_EQ(objectsOf(a), objectsOf(b));
    EXPECT_EQ(a.mesh.indices.size(), b.mesh.indices.size());
    for (const auto& w : b.warnings) ADD_FAILURE() << "warning: " << w;
}

namespace {
class TilesetRoundTrip : public vedute::test::GpuTest {};
}  // namespace

// Written and read back, the city covers the same pixels as rendered
// directly: the tileset reader takes the finest tiles (every building and
// tree group once, no prisms) and places them in the tileset's frame.
// Tolerance: 0.3 % of the pixels differ in coverage, 0.05 % in colour (a
// channel off by more than 0.02; room for rounding of the re-based float
// positions at silhouettes; measured on lavapipe: no pixel differs at all):
// the contents carry each vertex's surface class (_VEDUTE_SURFACE), so
// ground, parks and squares come back as what they are, not guessed from
// normals as flat roofs (before: only coverage could be compared).
TEST_F(TilesetRoundTrip, TheTilesetReadBackCoversTheSamePixels) {
    const city::City c = test::generatedCity(300, 8);
    const city::CityMesh mesh = city::meshCity(c);
    const fs::path dir = freshDir("roundtrip");
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 40;
    const glm::dvec3 origin(250.0, -120.0, 0.0);
    const models::TilesetExportSummary s = models::writeTileset((dir / "tileset.json").string(), mesh, origin, {}, {}, opts);
    ASSERT_GE(s.depth, 2);
    const models::LoadedModel back = models::loadModel((dir / "tileset.json").string());
    EXPECT_GT(s.grounds, 1u) << "the ground is cut with the leaves";
    EXPECT_EQ(back.mesh.buildings.size(), s.leafObjects + s.grounds) << "every object once, and the ground's parts";
    // Each building's storey height read back (the windows' rows), from the property table.
    size_t storeys = 0;
    for (size_t i = 0; i < back.objectNames.size(); ++i) {
        const std::string& n = back.objectNames[i];
        if (n.rfind("building ", 0) != 0) continue;
        const uint32_t k = uint32_t(std::stoul(n.substr(9)));
        ASSERT_LT(k, mesh.buildings.size());
        ASSERT_GT(mesh.buildings[k].floorHeight, 0.0f);
        EXPECT_FLOAT_EQ(back.mesh.buildings[i].floorHeight, mesh.buildings[k].floorHeight) << n;
        ++storeys;
    }
    EXPECT_GT(storeys, 100u);
    EXPECT_FALSE(back.geoFrame.geocentric);
    size_t objectIndices = 0;  // the buildings' and trees' triangles, not the prisms'
    for (const auto& b : mesh.buildings) objectIndices += b.generalized ? 0 : b.indexCount;
    EXPECT_EQ(back.mesh.indices.size(), objectIndices + mesh.groundIndexCount);

    const render::Style style = test::testStyle();
    const uint32_t w = 240, h = 160;
    const render::Framing f = render::framingOfBox(mesh.boundsMin, mesh.boundsMax);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, f, float(w) / float(h));
    // The read-back model's local coordinates are relative to its own origin.
    render::Camera camBack = cam;
    const glm::vec3 shift = glm::vec3(origin - back.origin);
    camBack.eye += shift;
    camBack.target += shift;
    const image::ImageRGBA a = test::renderMesh(mesh, cam, style, w, h);
    const image::ImageRGBA b = test::renderMesh(back.mesh, camBack, style, w, h);
    auto covered = [&](const image::ImageRGBA& img, size_t i) {
        const float* p = &img.pixels[i * 4];
        return std::abs(p[0] - style.sky.r) + std::abs(p[1] - style.sky.g) + std::abs(p[2] - style.sky.b) > 0.01f;
    };
    auto colourDiffers = [&](size_t i) {
        float d = 0.0f;
        for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.pixels[i * 4 + size_t(k)] - b.pixels[i * 4 + size_t(k)]));
        return d > 0.02f;
    };
    size_t differ = 0, any = 0, colour = 0;
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        differ += covered(a, i) != covered(b, i);
        any += covered(a, i);
        colour += colourDiffers(i);
    }
    EXPECT_GT(any, size_t(w) * h / 4) << "the city fills the view";
    EXPECT_LE(differ, size_t(w) * h * 3 / 1000) << differ << " pixels differ in coverage";
    EXPECT_LE(colour, size_t(w) * h / 2000) << colour << " pixels differ in colour";
}
