// 3D Tiles tilesets made by hand: availability honoured exactly (Morton
// order, content and tile bits), JSON and binary subtrees, and malformed
// input (a 15-number transform, a cycle of external tilesets, a truncated
// bitstream): one-line errors or warnings, never a crash.
#include "models/model.hpp"

#include "gltf_test_util.hpp"
#include "test_support.hpp"
#include "tileset_test_util.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace {

using gltf_test::json;
using gltf_test::TempDir;
using namespace tileset_test;
using vedute::models::loadModel;

// A glTF (Y-up) box covering tileset x in [x0, x1], y in [y0, y1], z in [0, 3].
std::string boxGltf(float x0, float x1, float y0, float y1) {
    return gltf_test::meshDoc(gltf_test::boxPositions({x0, 0.0f, -y1}, {x1, 3.0f, -y0}), gltf_test::kBoxIndices).dump();
}

// A binary subtree: header, JSON (padded to 8), binary chunk.
std::string binarySubtree(const json& doc, const std::string& bin) {
    std::string text = doc.dump();
    while (text.size() % 8) text += ' ';
    std::string out = "subt";
    const uint32_t version = 1;
    const uint64_t jsonLength = text.size(), binLength = bin.size();
    out.append(reinterpret_cast<const char*>(&version), 4);
    out.append(reinterpret_cast<const char*>(&jsonLength), 8);
    out.append(reinterpret_cast<const char*>(&binLength), 8);
    return out + text + bin;
}

json implicitTileset(int subtreeLevels, int availableLevels, const char* refine) {
    return {{"asset", {{"version", "1.1"}}},
            {"geometricError", 100},
            {"root",
             {{"boundingVolume", {{"box", {20, 20, 2, 20, 0, 0, 0, 20, 0, 0, 0, 2}}}},
              {"geometricError", 10},
              {"refine", refine},
              {"content", {{"uri", "c/{level}_{x}_{y}.gltf"}}},
              {"implicitTiling",
               {{"subdivisionScheme", "QUADTREE"},
                {"subtreeLevels", subtreeLevels},
                {"availableLevels", availableLevels},
                {"subtrees", {{"uri", "s/{level}.{x}.{y}.subtree"}}}}}}}};
}

// Boxes for the root and every level-1 tile: (x, y) in [10x, 10x + 8] x [10y, 10y + 8].
void writeBoxes(const TempDir& d) {
    std::filesystem::create_directories(d.path() / "c");
    std::filesystem::create_directories(d.path() / "s");
    d.file("c/0_0_0.gltf", boxGltf(0, 18, 0, 18));
    for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 2; ++y)
            d.file("c/1_" + std::to_string(x) + "_" + std::to_string(y) + ".gltf",
                   boxGltf(10.0f * float(x), 10.0f * float(x) + 8, 10.0f * float(y), 10.0f * float(y) + 8));
}

TEST(TilesetImplicit, LoadsExactlyTheTilesWithAvailableContent) {
    TempDir d;
    writeBoxes(d);  // content files exist for every tile; availability decides
    // Tiles: root, level-1 Morton 0, 1, 3 available; content: Morton 1 (1, 0) and 3 (1, 1) only.
    // A JSON subtree whose bitstreams lie in an external buffer.
    const std::string bits = std::string(1, char(0x17)) + std::string(7, '\0') + std::string(1, char(0x14));
    d.file("s/sub.bin", bits);
    const json sub = {{"buffers", {{{"uri", "sub.bin"}, {"byteLength", 9}}}},
                      {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 1}},
                                       {{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 1}}}},
                      {"tileAvailability", {{"bitstream", 0}}},
                      {"contentAvailability", {{{"bitstream", 1}}}},
                      {"childSubtreeAvailability", {{"constant", 0}}}};
    d.file("s/0.0.0.subtree", sub.dump());
    const auto file = d.file("tileset.json", implicitTileset(2, 2, "REPLACE").dump());
    const LoadedModel m = loadModel(file.string());
    const auto boxes = contentBoxes(m);
    ASSERT_EQ(boxes.size(), 2u);  // REPLACE: the root's content replaced by its children's
    ASSERT_TRUE(boxes.count("1_1_0.gltf") && boxes.count("1_1_1.gltf"));
    EXPECT_NEAR(boxes.at("1_1_0.gltf").centre().x, 14.0, 1e-3);
    EXPECT_NEAR(boxes.at("1_1_0.gltf").centre().y, 4.0, 1e-3);
    EXPECT_NEAR(boxes.at("1_1_1.gltf").centre().y, 14.0, 1e-3);
    EXPECT_NEAR(boxes.at("1_1_1.gltf").lo.z, 0.0, 1e-3);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(TilesetImplicit, TruncatedBitstreamIsAWarningTheRestLoads) {
    TempDir d;
    writeBoxes(d);
    // Root subtree (1 level): root available with content, child subtrees 0 (0, 0) and 1 (1, 0).
    const json root = {{"buffers", {{{"byteLength", 1}}}},
                       {"bufferViews", {{{"buffer", 0}, {"byteLength", 1}}}},
                       {"tileAvailability", {{"constant", 1}}},
                       {"contentAvailability", {{{"constant", 1}}}},
                       {"childSubtreeAvailability", {{"bitstream", 0}}}};
    d.file("s/0.0.0.subtree", binarySubtree(root, std::string(1, char(0x03)) + std::string(7, '\0')));
    const json ok = {{"tileAvailability", {{"constant", 1}}},
                     {"contentAvailability", {{{"constant", 1}}}},
                     {"childSubtreeAvailability", {{"constant", 0}}}};
    d.file("s/1.0.0.subtree", binarySubtree(ok, ""));
    // Its tile bitstream: a view of 0 bytes where 1 is needed.
    const json cut = {{"buffers", {{{"byteLength", 0}}}},
                      {"bufferViews", {{{"buffer", 0}, {"byteLength", 0}}}},
                      {"tileAvailability", {{"bitstream", 0}}},
                      {"contentAvailability", {{{"constant", 1}}}},
                      {"childSubtreeAvailability", {{"constant", 0}}}};
    d.file("s/1.1.0.subtree", binarySubtree(cut, ""));
    const auto file = d.file("tileset.json", implicitTileset(1, 2, "ADD").dump());
    const LoadedModel m = loadModel(file.string());
    const auto boxes = contentBoxes(m);
    EXPECT_EQ(boxes.size(), 2u);  // ADD: the root and tile 1/0/0
    EXPECT_TRUE(boxes.count("0_0_0.gltf") && boxes.count("1_0_0.gltf"));
    ASSERT_EQ(m.warnings.size(), 1u);
    const std::string& w = m.warnings[0];
    EXPECT_NE(w.find("tile 1/1/0"), std::string::npos) << w;
    EXPECT_NE(w.find("1.1.0.subtree"), std::string::npos) << w;
    EXPECT_NE(w.find("truncated"), std::string::npos) << w;

    // The root subtree's chunks cut short: nothing loads, one line.
    const std::string whole = binarySubtree(root, std::string(8, '\x03'));
    d.file("s/0.0.0.subtree", whole.substr(0, whole.size() - 4));
    const std::string err = vedute::test::errorOf([&] { loadModel(file.string()); });
    EXPECT_NE(err.find("truncated"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

TEST(TilesetImplicit, OctreeChildSubtreeInMortonOrder) {
    TempDir d;
    std::filesystem::create_directories(d.path() / "c");
    std::filesystem::create_directories(d.path() / "s");
    for (int k = 0; k < 8; ++k)  // a content file for every octant; only Morton 5 (x 1, y 0, z 1) is available
        d.file("c/1_" + std::to_string(k & 1) + "_" + std::to_string((k >> 1) & 1) + "_" + std::to_string(k >> 2) + ".gltf",
               boxGltf(10.0f * float(k & 1), 10.0f * float(k & 1) + 8, 10.0f * float((k >> 1) & 1),
                       10.0f * float((k >> 1) & 1) + 8));
    const json root = {{"buffers", {{{"byteLength", 8}}}},
                       {"bufferViews", {{{"buffer", 0}, {"byteLength", 1}}}},
                       {"tileAvailability", {{"constant", 1}}},
                       {"contentAvailability", {{{"constant", 0}}}},
                       {"childSubtreeAvailability", {{"bitstream", 0}}}};
    d.file("s/0.0.0.0.subtree", binarySubtree(root, std::string(1, char(1 << 5)) + std::string(7, '\0')));
    const json leaf = {{"tileAvailability", {{"constant", 1}}},
                       {"contentAvailability", {{{"constant", 1}}}},
                       {"childSubtreeAvailability", {{"constant", 0}}}};
    d.file("s/1.1.0.1.subtree", binarySubtree(leaf, ""));
    json t = implicitTileset(1, 2, "REPLACE");
    t["root"]["implicitTiling"]["subdivisionScheme"] = "OCTREE";
    t["root"]["implicitTiling"]["subtrees"]["uri"] = "s/{level}.{x}.{y}.{z}.subtree";
    t["root"]["content"]["uri"] = "c/{level}_{x}_{y}_{z}.gltf";
    const auto file = d.file("tileset.json", t.dump());
    const LoadedModel m = loadModel(file.string());
    const auto boxes = contentBoxes(m);
    ASSERT_EQ(boxes.size(), 1u);
    ASSERT_TRUE(boxes.count("1_1_0_1.gltf"));
    EXPECT_NEAR(boxes.at("1_1_0_1.gltf").centre().x, 14.0, 1e-3);
    EXPECT_NEAR(boxes.at("1_1_0_1.gltf").centre().y, 4.0, 1e-3);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

json explicitTileset(const json& root);

TEST(TilesetMerge, ObjectsRangesAndHintColoursOfManyContents) {
    TempDir d;
    // 300 tiles, each a box with its own colour: more colours than a mesh's hint table holds.
    json children = json::array();
    for (int k = 0; k < 300; ++k) {
        json doc = json::parse(boxGltf(float(k) * 2, float(k) * 2 + 1, 0, 1));
        doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {float(k) / 300.0f, 0.5, 1.0 - float(k) / 300.0f, 1}}}}}};
        doc["meshes"][0]["primitives"][0]["material"] = 0;
        d.file("b" + std::to_string(k) + ".gltf", doc.dump());
        children.push_back({{"geometricError", 0}, {"content", {{"uri", "b" + std::to_string(k) + ".gltf"}}}});
    }
    const auto file = d.file("tileset.json", explicitTileset({{"geometricError", 1}, {"refine", "ADD"}, {"children", children}}).dump());
    const LoadedModel m = loadModel(file.string());
    ASSERT_EQ(m.mesh.buildings.size(), 300u);
    EXPECT_EQ(m.objectNames.size(), 300u);
    EXPECT_EQ(m.attributes.objects(), 300u);
    EXPECT_EQ(m.mesh.hintColors.size(), vedute::city::kMaxHintColors);
    for (size_t k = 0; k < m.mesh.buildings.size(); ++k) {
        const auto& r = m.mesh.buildings[k];
        ASSERT_EQ(r.indexCount, 36u);
        EXPECT_EQ(contentOf(m, k), "b" + std::to_string(k) + ".gltf");
        for (uint32_t i = r.firstIndex; i < r.firstIndex + r.indexCount; ++i) {
            const auto& v = m.mesh.vertices[m.mesh.indices[i]];
            ASSERT_EQ(v.building, k);
            ASSERT_GE(v.hint, 1u);
            // Its own colour, or past the table's end the nearest one there.
            const glm::vec3 want(float(k) / 300.0f, 0.5f, 1.0f - float(k) / 300.0f);
            float nearest = 1e30f;
            for (const auto& c : m.mesh.hintColors) nearest = std::min(nearest, glm::length(c - want));
            const float got = glm::length(m.mesh.hintColors[v.hint - 1u] - want);
            if (k < vedute::city::kMaxHintColors) EXPECT_LT(got, 1e-6f) << k;
            else EXPECT_LE(got, nearest) << k;
            EXPECT_NEAR(m.origin.x + v.pos.x, double(k) * 2 + 0.5, 0.5 + 1e-4);
        }
    }
}

json explicitTileset(const json& root) { return {{"asset", {{"version", "1.0"}}}, {"geometricError", 10}, {"root", root}}; }

TEST(TilesetMalformed, TransformOfFifteenNumbersIsOneLine) {
    TempDir d;
    d.file("box.gltf", boxGltf(0, 1, 0, 1));
    json t = explicitTileset({{"geometricError", 0}, {"content", {{"uri", "box.gltf"}}}, {"transform", json::array()}});
    for (int k = 0; k < 15; ++k) t["root"]["transform"].push_back(k % 5 == 0 ? 1.0 : 0.0);
    const auto file = d.file("tileset.json", t.dump());
    const std::string err = vedute::test::errorOf([&] { loadModel(file.string()); });
    EXPECT_NE(err.find("tileset.json: /root/transform: must be an array of 16 numbers"), std::string::npos) << err;
    EXPECT_NE(err.find("got 15"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

TEST(TilesetMalformed, ExternalTilesetCycleIsAWarning) {
    TempDir d;
    d.file("box.gltf", boxGltf(0, 1, 0, 1));
    // a -> b -> a; b also has a box, moved by b's own transform (composed: 100 + 5 in x).
    json a = explicitTileset({{"geometricError", 0}, {"content", {{"uri", "b.json"}}}});
    a["root"]["transform"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 100, 0, 0, 1};
    json b = explicitTileset({{"geometricError", 0},
                              {"transform", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1}},
                              {"contents", {{{"uri", "a.json"}}, {{"uri", "box.gltf"}}}}});
    d.file("b.json", b.dump());
    const auto file = d.file("a.json", a.dump());
    const LoadedModel m = loadModel(file.string());
    EXPECT_EQ(m.mesh.buildings.size(), 1u);
    EXPECT_NEAR(m.origin.x, 105.5, 1e-9);
    ASSERT_EQ(warningsMentioning(m, "cycle"), 1u);
    EXPECT_EQ(m.warnings.size(), 1u) << m.warnings.back();

    // The cycle alone: nothing to load, one line.
    b["root"]["contents"] = {{{"uri", "a.json"}}};
    d.file("b.json", b.dump());
    const std::string err = vedute::test::errorOf([&] { loadModel(file.string()); });
    EXPECT_NE(err.find("a.json"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

TEST(TilesetMalformed, BadInputIsOneLineNeverACrash) {
    TempDir d;
    d.file("box.gltf", boxGltf(0, 1, 0, 1));
    const json ok = {{"geometricError", 0}, {"content", {{"uri", "box.gltf"}}}};
    const std::vector<std::pair<json, std::string>> cases = {
        {{{"asset", {{"version", "2.0"}}}, {"root", ok}}, "/asset/version"},
        {explicitTileset({{"geometricError", 0}, {"refine", "MAYBE"}}), "/root/refine"},
        {explicitTileset({{"children", json::array({1})}}), "/root/children/0"},
        {explicitTileset({{"content", {{"uri", 7}}}}), "/root/content/uri"},
        {explicitTileset({{"content", {{"uri", "missing.glb"}}}}), "missing.glb"},
        {explicitTileset({{"content", {{"uri", "{level}.glb"}}}, {"implicitTiling", {{"subdivisionScheme", "BSP"}}}}),
         "/root/implicitTiling/subdivisionScheme"},
        {explicitTileset({{"content", {{"uri", "{level}.glb"}}},
                          {"implicitTiling", {{"subdivisionScheme", "OCTREE"}, {"subtreeLevels", 40}}}}),
         "/root/implicitTiling/subtreeLevels"},
        {explicitTileset({{"content", {{"uri", "x.glb"}}},
                          {"implicitTiling",
                           {{"subdivisionScheme", "OCTREE"}, {"subtreeLevels", 2}, {"availableLevels", 3},
                            {"subtrees", {{"uri", "none/{level}.subtree"}}}}}}),
         "none/0.subtree"},
        // The draft's maximumLevel at the largest int64: no overflow, the range check names it.
        {explicitTileset({{"content", {{"uri", "x.glb"}}},
                          {"implicitTiling",
                           {{"subdivisionScheme", "QUADTREE"}, {"subtreeLevels", 2},
                            {"maximumLevel", std::numeric_limits<int64_t>::max()},
                            {"subtrees", {{"uri", "{level}.subtree"}}}}}}),
         "availableLevels"},
        // What the level of detail reads (tileset_volume.hpp).
        {explicitTileset({{"geometricError", -1}}), "/root/geometricError: must be a finite number, at least 0"},
        {explicitTileset({{"boundingVolume", {{"box", {1, 2}}}}}), "/root/boundingVolume/box: must be an array of 12 numbers"},
        {explicitTileset({{"boundingVolume", {{"sphere", {0, 0, 0, -5}}}}}), "/root/boundingVolume/sphere/3"},
        {explicitTileset({{"boundingVolume", {{"region", {0, 0, 1, 1, 0, "high"}}}}}), "/root/boundingVolume/region/5"},
    };
    for (const auto& [doc, expected] : cases) {
        const auto file = d.file("tileset.json", doc.dump());
        const std::string err = vedute::test::errorOf([&] { loadModel(file.string()); });
        EXPECT_NE(err.find(expected), std::string::npos) << doc.dump() << " -> " << err;
        EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    }
    const auto file = d.file("tileset.json", "{\"asset\": {\"version\": \"1.1\"}, \"root\": {");
    EXPECT_NE(vedute::test::errorOf([&] { loadModel(file.string()); }).find("malformed JSON"), std::string::npos);
}

}  // namespace
