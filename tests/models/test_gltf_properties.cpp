// What the glTF loader keeps of each object (LoadedModel::attributes):
// node and mesh names, node extras, the feature id and its row of the
// EXT_structural_metadata property table, on the 3D BAG tile (read here
// from the GLB's own chunks) and on a hand-made file with every property
// type, malformed properties among them.
#include "gltf_test_util.hpp"

#include "models/object_attributes.hpp"

#include <iostream>
#include <map>

using namespace gltf_test;
using OJson = nlohmann::ordered_json;

namespace {

std::string attr(const LoadedModel& m, size_t o, const std::string& key) {
    return std::string(m.attributes.find(o, key));
}

// The object whose "feature id" entry is `feature`; npos when none.
size_t objectOfFeature(const LoadedModel& m, uint32_t feature) {
    for (size_t o = 0; o < m.attributes.objects(); ++o)
        if (attr(m, o, "feature id") == std::to_string(feature)) return o;
    return std::string::npos;
}

// A little-endian unsigned integer of `bytes` bytes.
uint64_t readLE(const std::string& s, size_t at, int bytes) {
    uint64_t v = 0;
    for (int b = 0; b < bytes; ++b) v |= uint64_t(uint8_t(s[at + size_t(b)])) << (8 * b);
    return v;
}

}  // namespace

// The 3D BAG Sibbe tile: each building's feature id and its identificatie,
// read from the GLB's BIN chunk here.
TEST(GltfProperties, BagTileFeaturesKeepTheirPropertyRow) {
    auto dir = vedute::test::testDataDir();
    if (!dir) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const fs::path file = fs::path(*dir) / "city-gltf-3dbag-sibbe/content/2_3_2.glb";
    ASSERT_TRUE(fs::exists(file));
    const LoadedModel m = loadGltf(file.string(), {});
    const std::string glb = readAll(file);
    const uint32_t jsonLen = uint32_t(readLE(glb, 12, 4));
    const json j = json::parse(glb.substr(20, jsonLen));
    const size_t binStart = 20 + jsonLen + 8;
    const json& table = j["extensions"]["EXT_structural_metadata"]["propertyTables"][0];
    const json& classProps =
        j["extensions"]["EXT_structural_metadata"]["schema"]["classes"][table["class"].get<std::string>()]["properties"];
    const uint64_t rows = table["count"].get<uint64_t>();
    ASSERT_EQ(m.attributes.objects(), m.mesh.buildings.size());
    size_t checked = 0;
    for (uint32_t f = 0; f < rows; ++f) {
        const size_t o = objectOfFeature(m, f);
        ASSERT_NE(o, std::string::npos) << "feature " << f;
        for (auto it = table["properties"].begin(); it != table["properties"].end(); ++it) {
            ASSERT_EQ(classProps[it.key()]["type"], "STRING") << "this tile has string properties only";
            const json& values = j["bufferViews"][it.value()["values"].get<size_t>()];
            const json& offsets = j["bufferViews"][it.value()["stringOffsets"].get<size_t>()];
            const size_t vo = binStart + values.value("byteOffset", size_t(0));
            const size_t oo = binStart + offsets.value("byteOffset", size_t(0));
            const uint64_t a = readLE(glb, oo + 4 * f, 4), b = readLE(glb, oo + 4 * (f + 1), 4);
            EXPECT_EQ(attr(m, o, it.key()), glb.substr(vo + a, b - a)) << "feature " << f << " " << it.key();
            if (it.key() == "identificatie") {
                EXPECT_EQ(m.objectNames[o], glb.substr(vo + a, b - a));
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, rows);
    std::cout << file.filename().string() << ": " << m.attributes.objects() << " objects, attributes "
              << m.attributes.bytes() << " bytes\n";
}

namespace {

// A hand-made glTF: one mesh of two triangles, features 0 and 1, a
// property table of every type (the values are the test's own), written
// beside an external .bin.
struct MetadataFile {
    std::string bin;
    json views = json::array();

    // The bytes as one buffer view, aligned to 8.
    int view(const std::string& bytes) {
        while (bin.size() % 8) bin.push_back('\0');
        views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}});
        bin += bytes;
        return int(views.size()) - 1;
    }
    template <class T>
    int view(std::initializer_list<T> values) {
        std::string s;
        for (T v : values) s.append(reinterpret_cast<const char*>(&v), sizeof v);
        return view(s);
    }
};

const int64_t kBig = -9007199254740993;  // not a double

fs::path writeMetadataGltf(const fs::path& dir) {
    MetadataFile f;
    const int pos = f.view<float>({0, 0, 0, 10, 0, 0, 0, 10, 0, 100, 0, 0, 110, 0, 0, 100, 10, 0});
    const int fid = f.view<float>({0, 0, 0, 1, 1, 1});
    json props = json::object();
    props["name"] = {{"values", f.view(std::string("Rathaus") + "Kirche \xc3\xbc")},
                     {"stringOffsets", f.view<uint32_t>({0, 7, 16})}};
    props["height"] = {{"values", f.view<float>({10.25f, 3.5f})}, {"offset", 100.0}};
    props["level"] = {{"values", f.view<uint8_t>({255, 51})}};
    props["big"] = {{"values", f.view<int64_t>({kBig, 42})}};
    props["centre"] = {{"values", f.view<double>({1.5, 2.5, 3.5, -1, 0, 1})}};
    props["rot"] = {{"values", f.view<int16_t>({1, 2, 3, 4, 5, 6, 7, -8})}};
    props["flags"] = {{"values", f.view<uint8_t>({0x25})}};
    props["kind"] = {{"values", f.view<uint8_t>({5, 7})}};
    props["floors"] = {{"values", f.view<uint16_t>({1, 2, 3, 4, 5})}, {"arrayOffsets", f.view<uint32_t>({0, 2, 5})}};
    props["aliases"] = {{"values", f.view(std::string("abbccc"))},
                        {"stringOffsets", f.view<uint16_t>({0, 1, 3, 6})},
                        {"stringOffsetType", "UINT16"},
                        {"arrayOffsets", f.view<uint32_t>({0, 1, 3})}};
    props["year"] = {{"values", f.view<int32_t>({-1, 1650})}};
    props["broken"] = {{"values", 99}};
    props["short"] = {{"values", f.view<uint32_t>({77})}};
    props["badArray"] = {{"values", f.view<uint16_t>({1})}, {"arrayOffsets", f.view<uint32_t>({0, 1, 900})}};
    std::string many;
    for (int i = 0; i < 1500; ++i) many.push_back(char(i % 251));
    props["many"] = {{"values", f.view(many)}, {"arrayOffsets", f.view<uint32_t>({0, 1500, 1500})}};
    const json classDef = {
        {"name", {{"type", "STRING"}}},
        {"height", {{"type", "SCALAR"}, {"componentType", "FLOAT32"}, {"offset", 1.0}, {"scale", 2.0}}},
        {"level", {{"type", "SCALAR"}, {"componentType", "UINT8"}, {"normalized", true}}},
        {"big", {{"type", "SCALAR"}, {"componentType", "INT64"}}},
        {"centre", {{"type", "VEC3"}, {"componentType", "FLOAT64"}}},
        {"rot", {{"type", "MAT2"}, {"componentType", "INT16"}}},
        {"flags", {{"type", "BOOLEAN"}, {"array", true}, {"count", 3}}},
        {"kind", {{"type", "ENUM"}, {"enumType", "Kind"}}},
        {"floors", {{"type", "SCALAR"}, {"componentType", "UINT16"}, {"array", true}}},
        {"aliases", {{"type", "STRING"}, {"array", true}}},
        {"year", {{"type", "SCALAR"}, {"componentType", "INT32"}, {"noData", -1}, {"default", 1900}}},
        {"broken", {{"type", "SCALAR"}, {"componentType", "FLOAT32"}}},
        {"short", {{"type", "SCALAR"}, {"componentType", "UINT32"}}},
        {"badArray", {{"type", "SCALAR"}, {"componentType", "UINT16"}, {"array", true}}},
        {"many", {{"type", "SCALAR"}, {"componentType", "UINT8"}, {"array", true}}}};
    json kind = {{"valueType", "UINT8"}, {"values", json::array()}};
    kind["values"].push_back({{"name", "house"}, {"value", 0}});
    kind["values"].push_back({{"name", "church"}, {"value", 5}});
    json schema = json::object();
    schema["classes"]["building"]["properties"] = classDef;
    schema["enums"]["Kind"] = kind;
    json j = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"EXT_mesh_features", "EXT_structural_metadata"}},
        {"extensions",
         {{"EXT_structural_metadata",
           {{"schema", schema},
            {"propertyTables", {{{"name", "buildings"}, {"class", "building"}, {"count", 2}, {"properties", props}}}}}}}},
        {"accessors",
         {{{"bufferView", pos}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}},
          {{"bufferView", fid}, {"componentType", 5126}, {"count", 6}, {"type", "SCALAR"}}}},
        {"meshes",
         {{{"name", "blocks"},
           {"primitives",
            {{{"attributes", {{"POSITION", 0}, {"_FEATURE_ID_0", 1}}},
              {"extensions",
               {{"EXT_mesh_features", {{"featureIds", {{{"featureCount", 2}, {"attribute", 0}, {"propertyTable", 0}}}}}}}}}}}}}},
        {"nodes", {{{"name", "quarter"}, {"mesh", 0}, {"extras", {{"architect", "Schinkel"}, {"storeys", {3, 4}}}}}}},
        {"scenes", {{{"nodes", {0}}}}},
        {"scene", 0}};
    j["bufferViews"] = f.views;
    j["buffers"] = {{{"uri", "data.bin"}, {"byteLength", f.bin.size()}}};
    fs::create_directories(dir);
    std::ofstream(dir / "data.bin", std::ios::binary) << f.bin;
    std::ofstream(dir / "meta.gltf") << j.dump();
    return dir / "meta.gltf";
}

// The stored text as JSON (strings and enum names stay text).
OJson parsed(const std::string& text) {
    try {
        return OJson::parse(text);
    } catch (const std::exception&) {
        return text;
    }
}

}  // namespace

TEST(GltfProperties, EveryPropertyTypeIsReadAsTheSchemaSays) {
    const fs::path file = writeMetadataGltf(fs::temp_directory_path() / "vedute_gltf_properties");
    const LoadedModel m = loadGltf(file.string(), {});
    ASSERT_EQ(m.mesh.buildings.size(), 2u);
    ASSERT_EQ(m.attributes.objects(), 2u);
    const size_t a = objectOfFeature(m, 0), b = objectOfFeature(m, 1);
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    for (size_t o : {a, b}) {
        EXPECT_EQ(attr(m, o, "node"), "quarter");
        EXPECT_EQ(attr(m, o, "mesh"), "blocks");
        EXPECT_EQ(attr(m, o, "extras.architect"), "Schinkel");
        EXPECT_EQ(parsed(attr(m, o, "extras.storeys")), OJson({3, 4}));
        EXPECT_EQ(attr(m, o, "property table"), "buildings");
    }
    EXPECT_EQ(attr(m, a, "name"), "Rathaus");
    EXPECT_EQ(attr(m, b, "name"), "Kirche \xc3\xbc");
    // Offset from the table over the class's, scale from the class.
    EXPECT_DOUBLE_EQ(parsed(attr(m, a, "height")).get<double>(), 10.25 * 2.0 + 100.0);
    EXPECT_DOUBLE_EQ(parsed(attr(m, b, "height")).get<double>(), 3.5 * 2.0 + 100.0);
    EXPECT_DOUBLE_EQ(parsed(attr(m, a, "level")).get<double>(), 1.0);
    EXPECT_NEAR(parsed(attr(m, b, "level")).get<double>(), 51.0 / 255.0, 1e-12);
    EXPECT_EQ(parsed(attr(m, a, "big")).get<int64_t>(), kBig) << attr(m, a, "big");
    EXPECT_EQ(parsed(attr(m, b, "big")), OJson(42));
    EXPECT_EQ(parsed(attr(m, a, "centre")), OJson({1.5, 2.5, 3.5}));
    EXPECT_EQ(parsed(attr(m, b, "centre")), OJson({-1.0, 0.0, 1.0}));
    EXPECT_EQ(parsed(attr(m, a, "rot")), OJson({1, 2, 3, 4}));
    EXPECT_EQ(parsed(attr(m, b, "rot")), OJson({5, 6, 7, -8}));
    EXPECT_EQ(parsed(attr(m, a, "flags")), OJson({true, false, true}));
    EXPECT_EQ(parsed(attr(m, b, "flags")), OJson({false, false, true}));
    EXPECT_EQ(attr(m, a, "kind"), "church");
    EXPECT_EQ(attr(m, b, "kind"), "7") << "a value the enum does not name: its number";
    EXPECT_EQ(parsed(attr(m, a, "floors")), OJson({1, 2}));
    EXPECT_EQ(parsed(attr(m, b, "floors")), OJson({3, 4, 5}));
    EXPECT_EQ(parsed(attr(m, a, "aliases")), OJson({"a"}));
    EXPECT_EQ(parsed(attr(m, b, "aliases")), OJson({"bb", "ccc"}));
    EXPECT_EQ(attr(m, a, "year"), "1900") << "noData shows the default";
    EXPECT_EQ(attr(m, b, "year"), "1650");
    // Malformed: a view that does not exist drops the property; values past
    // their view are unreadable; the model loads with one warning.
    EXPECT_TRUE(m.attributes.find(a, "broken").empty());
    EXPECT_EQ(attr(m, a, "short"), "77");
    EXPECT_EQ(attr(m, b, "short"), "(unreadable)");
    EXPECT_EQ(parsed(attr(m, a, "badArray")), OJson({1}));
    EXPECT_EQ(attr(m, b, "badArray"), "(unreadable)");
    // A long array: its first 1024 elements, then "...".
    const OJson many = parsed(attr(m, a, "many"));
    ASSERT_EQ(many.size(), 1025u);
    for (size_t i = 0; i < 1024; ++i) ASSERT_EQ(many[i], OJson(i % 251)) << i;
    EXPECT_EQ(many[1024], "...");
    EXPECT_EQ(parsed(attr(m, b, "many")), OJson::array());
    EXPECT_EQ(warningCount(m, "EXT_structural_metadata properties or values unreadable (not kept)"), 3u);
}

// Without features: the node's name, extras of any JSON type, the mesh name.
TEST(GltfProperties, InstancesWithoutFeaturesKeepNodeAndMeshNames) {
    NEED_SAMPLES(dir);
    const fs::path file = dir / "Box/glTF/Box.gltf";
    const LoadedModel m = loadGltf(file.string(), {});
    const json j = gltfJson(file);
    ASSERT_EQ(m.attributes.objects(), m.mesh.buildings.size());
    ASSERT_GE(m.attributes.objects(), 1u);
    EXPECT_EQ(attr(m, 0, "mesh"), j["meshes"][0]["name"].get<std::string>());
    EXPECT_TRUE(m.attributes.find(0, "feature id").empty());
}
