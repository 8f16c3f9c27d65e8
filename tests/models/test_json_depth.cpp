// Deeply nested JSON (a few KB of "[[[[...") overflowed the stack inside
// tinygltf's and nlohmann's recursive parsers. Every model loader now checks
// the nesting depth first: such a file is a one-line error naming the file,
// and a normal file nesting a few dozen levels still loads.
#include "gltf_test_util.hpp"

#include "models/model.hpp"

using namespace gltf_test;
using vedute::models::loadCityJson;
using vedute::test::errorOf;

namespace {

std::string nested(size_t depth) { return std::string(depth, '[') + "0" + std::string(depth, ']'); }

// A one-box glTF with `extras` at its root (JSON text).
std::string boxGltf(const std::string& extras) {
    std::string text = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices).dump();
    return "{\"extras\": " + extras + ", " + text.substr(1);
}

// A GLB holding `jsonText` as its JSON chunk and no BIN chunk.
std::string glb(std::string jsonText) {
    while (jsonText.size() % 4) jsonText += ' ';
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    return "glTF" + u32(2) + u32(uint32_t(12 + 8 + jsonText.size())) + u32(uint32_t(jsonText.size())) + "JSON" + jsonText;
}

void expectNestedError(const std::string& err, const fs::path& file) {
    EXPECT_EQ(err.rfind(file.string() + ": JSON nested deeper than 512 levels", 0), 0u) << err;
    EXPECT_NE(err.find("nested"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

const char* kCityHeader =
    R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},"CityObjects":{},"vertices":[]})";

// A CityJSON 2.0 document (or CityJSONSeq feature) with one triangle and `attribute` on its object.
std::string cityTriangle(const std::string& attribute, bool feature = false) {
    const std::string object = R"({"t":{"type":"Building","attributes":{"deep":)" + attribute +
                               R"(},"geometry":[{"type":"MultiSurface","lod":"1","boundaries":[[[0,1,2]]]}]}})";
    const std::string vertices = R"([[0,0,0],[1,0,0],[0,1,0]])";
    if (feature) return R"({"type":"CityJSONFeature","id":"t","CityObjects":)" + object + R"(,"vertices":)" + vertices + "}";
    return R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},"CityObjects":)" +
           object + R"(,"vertices":)" + vertices + "}";
}

}  // namespace

TEST(ModelJsonDepth, GltfWithDeeplyNestedExtrasIsAOneLineError) {
    TempDir t;
    const std::string text = boxGltf(nested(15'000));
    EXPECT_LT(text.size(), 40'000u);  // the 30 KB file that crashed
    const fs::path f = t.file("deep.gltf", text);
    expectNestedError(errorOf([&] { loadGltf(f.string(), {}); }), f);
    // loadModel picks the glTF loader by extension: the same error.
    expectNestedError(errorOf([&] { vedute::models::loadModel(f.string()); }), f);
}

TEST(ModelJsonDepth, GlbWithDeeplyNestedJsonChunkIsAOneLineError) {
    TempDir t;
    const fs::path f = t.file("deep.glb", glb(boxGltf(nested(15'000))));
    const std::string err = errorOf([&] { loadGltf(f.string(), {}); });
    expectNestedError(err, f);
    EXPECT_NE(err.find("GLB JSON chunk"), std::string::npos) << err;
}

TEST(ModelJsonDepth, GltfNestingThirtyLevelsStillLoads) {
    TempDir t;
    const std::string extras = nested(30) + R"(, "s": "[[[[\"{{{{")";  // brackets in strings do not count
    for (const fs::path& f : {t.file("ok.gltf", boxGltf("{\"a\": " + extras + "}")),
                              t.file("ok.glb", glb(boxGltf("{\"a\": " + extras + "}")))}) {
        SCOPED_TRACE(f.string());
        const LoadedModel m = loadGltf(f.string(), {});
        EXPECT_EQ(m.mesh.indices.size() / 3, 12u);
    }
    // Right at the limit (the root object is one of the 512 levels), and one over.
    const fs::path f = t.file("limit.gltf", boxGltf(nested(511)));
    EXPECT_EQ(loadGltf(f.string(), {}).mesh.indices.size() / 3, 12u);
    expectNestedError(errorOf([&] { loadGltf(t.file("over.gltf", boxGltf(nested(512))).string(), {}); }),
                      t.path() / "over.gltf");
}

TEST(ModelJsonDepth, CityJsonWithDeeplyNestedArraysIsAOneLineError) {
    TempDir t;
    const fs::path f = t.file("deep.city.json", cityTriangle(nested(160'000)));
    expectNestedError(errorOf([&] { loadCityJson(f.string(), {}); }), f);
    expectNestedError(errorOf([&] { vedute::models::loadModel(f.string()); }), f);
}

TEST(ModelJsonDepth, CityJsonSeqLineWithDeeplyNestedArraysIsAOneLineError) {
    TempDir t;
    const std::string ok = cityTriangle("1", true);
    const fs::path f = t.file("deep.city.jsonl", std::string(kCityHeader) + "\n" + ok + "\n" +
                                                     cityTriangle(nested(160'000), true) + "\n" + ok + "\n");
    const std::string err = errorOf([&] { loadCityJson(f.string(), {}); });
    expectNestedError(err, f);
    EXPECT_NE(err.find("line 3"), std::string::npos) << err;  // the feature's line
}

TEST(ModelJsonDepth, CityJsonNestingThirtyLevelsStillLoads) {
    TempDir t;
    const std::string attribute = "[" + nested(30) + R"(, "[[[[\"{{{{"])";
    const LoadedModel doc = loadCityJson(t.file("ok.city.json", cityTriangle(attribute)).string(), {});
    EXPECT_EQ(doc.mesh.indices.size() / 3, 1u);
    const fs::path seq =
        t.file("ok.city.jsonl", std::string(kCityHeader) + "\n" + cityTriangle(attribute, true) + "\n");
    EXPECT_EQ(loadCityJson(seq.string(), {}).mesh.indices.size() / 3, 1u);
}
