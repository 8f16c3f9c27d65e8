// glTF loader: colour hints from materials, and bad input (edge-case files,
// the validator suite, hand-made broken files) failing with one line.
#include "gltf_test_util.hpp"

using namespace gltf_test;

// ---- colour hints (material baseColorFactor) ------------------------------

namespace {

// A material with a baseColorFactor.
json colorMaterial(float r, float g, float b) {
    return {{"pbrMetallicRoughness", {{"baseColorFactor", {r, g, b, 1.0f}}}}};
}

// The hint of every triangle, in output order (checking its three vertices agree).
std::vector<uint8_t> triangleHints(const LoadedModel& m) {
    std::vector<uint8_t> out;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) {
        uint8_t h = m.mesh.vertices[m.mesh.indices[t]].hint;
        EXPECT_EQ(m.mesh.vertices[m.mesh.indices[t + 1]].hint, h);
        EXPECT_EQ(m.mesh.vertices[m.mesh.indices[t + 2]].hint, h);
        out.push_back(h);
    }
    return out;
}

}  // namespace

TEST(GltfColorHints, BaseColorFactorsBecomeAHintTable) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    json prim = doc["meshes"][0]["primitives"][0];
    // Primitives (each the 12 box triangles): red, blue, no material, white,
    // another material of the same red, a textured material (factor only).
    doc["materials"] = json::array({colorMaterial(1, 0, 0), colorMaterial(0, 0, 1), colorMaterial(1, 1, 1),
                                    colorMaterial(1, 0, 0), colorMaterial(0.25f, 0.5f, 0.75f)});
    doc["materials"][4]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    doc["textures"] = json::array({{{"source", 0}}});
    doc["images"] = json::array({{{"uri", "not-there.png"}}});
    json prims = json::array();
    for (int material : {0, 1, -1, 2, 3, 4}) {
        json p = prim;
        if (material >= 0) p["material"] = material;
        prims.push_back(p);
    }
    doc["meshes"][0]["primitives"] = prims;
    LoadedModel m = loadGltf(tmp.file("colours.gltf", doc.dump()).string(), {});
    checkInvariants(m);
    ASSERT_EQ(m.mesh.hintColors.size(), 3u);
    EXPECT_EQ(m.mesh.hintColors[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.mesh.hintColors[1], glm::vec3(0, 0, 1));
    EXPECT_EQ(m.mesh.hintColors[2], glm::vec3(0.25f, 0.5f, 0.75f));
    std::vector<uint8_t> hints = triangleHints(m);
    ASSERT_EQ(hints.size(), 6u * 12u);
    const uint8_t want[6] = {1, 2, 0, 0, 1, 3};  // red, blue, none, white = none, same red, texture's factor
    for (size_t t = 0; t < hints.size(); ++t) EXPECT_EQ(hints[t], want[t / 12]) << "triangle " << t;

    // Without any material: no table, no hints.
    LoadedModel plain = loadGltf(tmp.file("plain.gltf", meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices).dump()).string(), {});
    EXPECT_TRUE(plain.mesh.hintColors.empty());
    for (uint8_t h : triangleHints(plain)) EXPECT_EQ(h, 0);
}

TEST(GltfColorHints, BeyondTheTableColoursMapToTheNearestEntry) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    json prim = doc["meshes"][0]["primitives"][0];
    // 255 distinct reds fill the table (material i: (i / 254, 0, 0), entry i + 1);
    // 45 more colours each lie nearest to entry 2j + 1 (colour 2j / 254).
    const int kFirst = 255, kMore = 45;
    doc["materials"] = json::array();
    json prims = json::array();
    for (int i = 0; i < kFirst + kMore; ++i) {
        float r = i < kFirst ? float(i) / 254.0f : float(2 * (i - kFirst)) / 254.0f + 0.001f;
        float b = i < kFirst ? 0.0f : 0.01f;
        doc["materials"].push_back(colorMaterial(r, 0.0f, b));
        json p = prim;
        p["material"] = i;
        prims.push_back(p);
    }
    doc["meshes"][0]["primitives"] = prims;
    LoadedModel m = loadGltf(tmp.file("many.gltf", doc.dump()).string(), {});
    checkInvariants(m);
    ASSERT_EQ(m.mesh.hintColors.size(), vedute::city::kMaxHintColors);
    for (int i = 0; i < kFirst; ++i) EXPECT_NEAR(m.mesh.hintColors[size_t(i)].r, float(i) / 254.0f, 1e-6f);
    std::vector<uint8_t> hints = triangleHints(m);
    ASSERT_EQ(hints.size(), size_t(kFirst + kMore) * 12u);
    for (int i = 0; i < kFirst + kMore; ++i) {
        int want = i < kFirst ? i + 1 : 2 * (i - kFirst) + 1;
        EXPECT_EQ(int(hints[size_t(i) * 12]), want) << "primitive " << i;
    }
}

TEST(GltfColorHints, KhronosSamplesCarryTheirFactors) {
    NEED_SAMPLES(dir);
    // Box: one material "Red", baseColorFactor (0.8, 0, 0).
    LoadedModel box = loadGltf((dir / "Box/glTF/Box.gltf").string(), {});
    ASSERT_EQ(box.mesh.hintColors.size(), 1u);
    EXPECT_NEAR(box.mesh.hintColors[0].r, 0.8f, 1e-6f);
    EXPECT_EQ(box.mesh.hintColors[0].g, 0.0f);
    EXPECT_EQ(box.mesh.hintColors[0].b, 0.0f);
    for (uint8_t h : triangleHints(box)) EXPECT_EQ(h, 1);
    // CesiumMilkTruck: wheels and body are textured with the default (white)
    // factor (no hint); glass and window trim have factors.
    LoadedModel truck = loadGltf((dir / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb").string(), {});
    ASSERT_EQ(truck.mesh.hintColors.size(), 2u);
    std::set<uint8_t> used;
    for (uint8_t h : triangleHints(truck)) used.insert(h);
    EXPECT_EQ(used, (std::set<uint8_t>{0, 1, 2}));
}

// ---- bad input -----------------------------------------------------------

namespace {

// The error message of loading `p`, or "" when it loaded. Anything other
// than vedute::Error escaping is a test failure.
std::string loadError(const fs::path& p, const LoadOptions& opts = {}) {
    try {
        LoadedModel m = loadGltf(p.string(), opts);
        checkInvariants(m);
        EXPECT_GT(m.mesh.indices.size(), 0u);
        return "";
    } catch (const vedute::Error& e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find(p.string()), std::string::npos) << "message lacks the file name: " << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "message is not one line: " << msg;
        EXPECT_EQ(msg.rfind(p.string() + ": ", 0), 0u) << msg;
        EXPECT_EQ(e.exitCode(), vedute::kExitUsage);
        return msg.empty() ? "(empty message)" : msg;
    } catch (const std::exception& e) {
        ADD_FAILURE() << p << ": non-vedute exception: " << e.what();
        return "(foreign exception)";
    }
}

}  // namespace

TEST(GltfBadInput, EdgeCaseFilesFailWithTheirCause) {
    auto data = vedute::test::testDataDir();
    if (!data || !fs::exists(fs::path(*data) / "gltf-edge-cases")) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const fs::path dir = fs::path(*data) / "gltf-edge-cases";
    // file -> a part of the expected error ("" = loads)
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"tinygltf/BoundsChecking/integer-out-of-bounds.gltf", "'byteLength' property is not a positive integer"},
        {"tinygltf/BoundsChecking/invalid-buffer-index.gltf", "only 1 primitives without POSITION"},
        {"tinygltf/BoundsChecking/invalid-buffer-view-index.gltf", "accessor[0] invalid bufferView"},
        {"tinygltf/BoundsChecking/invalid-primitive-indices.gltf", "primitive indices accessor out of bounds"},
        {"tinygltf/zero-sized-bin-chunk-issue-440.glb", ""},
        {"3d-tiles-tools/glTF2GlbWith5BytesBin.glb", "no meshes"},
        {"3d-tiles-tools/glTF2GlbWithoutBin.glb", "no meshes"},
        {"3d-tiles-tools/glTF1GlbWithoutBin.glb", "glTF 1.0"},
        {"3d-tiles-tools/BoxMeshopt.glb", "EXT_meshopt_compression"},
        {"glTF-Transform/ACMEBox.gltf", "unsupported extension ACME_gizmo"},
        {"assimp/IndexOutOfRange/IndexOutOfRange.gltf", "out of range"},
        {"assimp/IndexOutOfRange/AllIndicesOutOfRange.gltf", "out of range"},
        {"assimp/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "NaN or infinite"},
        {"assimp/RecursiveNodes/RecursiveNodes.gltf", "node cycle"},
        {"assimp/TestNoRootNode/NoScene.gltf", "no meshes"},
        {"assimp/TestNoRootNode/SceneWithoutNodes.gltf", "no meshes"},
        {"assimp/MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
    };
    for (const auto& [rel, expect] : cases) {
        SCOPED_TRACE(rel);
        std::string err = loadError(dir / rel);
        if (expect.empty()) {
            EXPECT_EQ(err, "");
        } else {
            EXPECT_NE(err.find(expect), std::string::npos) << err;
        }
    }
}

TEST(GltfBadInput, ValidatorSuiteLoadsOrFailsWithOneLine) {
    auto data = vedute::test::testDataDir();
    if (!data || !fs::exists(fs::path(*data) / "gltf-validator-testsuite/data"))
        GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    size_t files = 0, invalid = 0, invalidLoaded = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(*data) / "gltf-validator-testsuite/data")) {
        auto ext = e.path().extension();
        if (ext != ".gltf" && ext != ".glb") continue;
        fs::path report = e.path().string() + ".report.json";
        if (!fs::exists(report)) continue;
        SCOPED_TRACE(e.path().string());
        bool bad = json::parse(readAll(report))["issues"]["numErrors"].get<int>() > 0;
        std::string err = loadError(e.path());
        ++files;
        invalid += bad;
        invalidLoaded += bad && err.empty();
    }
    EXPECT_GE(files, 200u);
    EXPECT_GT(invalid, 100u);
    // Invalid files may load (with warnings) where the fault does not touch geometry.
    EXPECT_LT(invalidLoaded, invalid / 4);
}

TEST(GltfBadInput, HandMadeBrokenFiles) {
    TempDir tmp;
    const auto good = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    ASSERT_EQ(loadError(tmp.file("good.gltf", good.dump())), "");

    auto expectError = [&](const std::string& name, const std::string& content, const std::string& part) {
        SCOPED_TRACE(name);
        std::string err = loadError(tmp.file(name, content));
        EXPECT_NE(err.find(part), std::string::npos) << err;
    };
    auto mutate = [&](const std::function<void(json&)>& f) {
        json j = good;
        f(j);
        return j.dump();
    };

    // Truncated .glb: every cut of a valid GLB fails cleanly.
    {
        auto data = vedute::test::testDataDir();
        fs::path box = data ? fs::path(*data) / "khronos-gltf-samples/Box/glTF-Binary/Box.glb" : fs::path();
        if (data && fs::exists(box)) {
            std::string glb = readAll(box);
            for (size_t cut : {size_t(0), size_t(5), size_t(12), size_t(19), size_t(100), glb.size() / 2, glb.size() - 1}) {
                SCOPED_TRACE(cut);
                std::string err = loadError(tmp.file("cut.glb", glb.substr(0, cut)));
                EXPECT_NE(err, "");
                if (cut >= 12) {
                    EXPECT_NE(err.find("truncated"), std::string::npos) << err;
                }
            }
        }
    }
    expectError("garbage.glb", std::string("glTF\x02\0\0\0\xff\xff\xff\x7f", 12) + std::string(40, 'x'), "truncated");
    expectError("syntax.gltf", good.dump().substr(0, 100), "invalid JSON");
    expectError("notjson.gltf", "hello", "invalid JSON");
    expectError("empty.gltf", "", "empty file");
    expectError("nothing.gltf", R"({"asset": {"version": "2.0"}})", "no meshes");
    expectError("index.gltf",
                mutate([](json& j) {
                    // Rewrite the indices: last index 8 with 8 vertices.
                    std::vector<uint32_t> idx = kBoxIndices;
                    idx.back() = 8;
                    j = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), idx);
                }),
                "index 8 out of range: POSITION has 8 vertices");
    expectError("nan.gltf", meshDoc({0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0}, {0, 1, 2}).dump(), "NaN or infinite");
    expectError("inf.gltf", meshDoc({0, 0, 0, 1, 0, 0, 0, INFINITY, 0}, {0, 1, 2}).dump(), "NaN or infinite");
    expectError("cycle.gltf", mutate([](json& j) {
                    j["nodes"] = json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {2}}}, {{"children", {1}}}});
                }),
                "node cycle: node 1 -> node 2 -> node 1");
    expectError("selfcycle.gltf", mutate([](json& j) { j["nodes"][0]["children"] = {0}; }), "node cycle");
    expectError("twoparents.gltf", mutate([](json& j) {
                    j["nodes"] = json::array({{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}});
                    j["scenes"][0]["nodes"] = {0, 1};
                }),
                "two parents");
    expectError("child.gltf", mutate([](json& j) { j["nodes"][0]["children"] = {7}; }), "child 7 does not exist");
    expectError("mesh.gltf", mutate([](json& j) { j["nodes"][0]["mesh"] = 3; }), "mesh 3 does not exist");
    expectError("scene.gltf", mutate([](json& j) { j["scene"] = 4; }), "scene");
    {
        json j = good;
        j["buffers"][0]["uri"] = "missing.bin";
        expectError("missingbin.gltf", j.dump(), "buffer file 'missing.bin' not found");
    }
    expectError("required.gltf", mutate([](json& j) {
                    j["extensionsUsed"] = {"VEDUTE_teleport"};
                    j["extensionsRequired"] = {"VEDUTE_teleport"};
                }),
                "requires the unsupported extension VEDUTE_teleport (extensionsRequired)");
    expectError("draco.gltf", mutate([](json& j) {
                    j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
                    j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
                }),
                "KHR_draco_mesh_compression");
    expectError("pastview.gltf", mutate([](json& j) { j["accessors"][0]["count"] = 9; }),
                "accessor 0 reads past the end of buffer view 0");
    expectError("pastbuffer.gltf", mutate([](json& j) { j["bufferViews"][1]["byteLength"] = 4000; }),
                "buffer view 1 reads past the end of buffer 0");
    expectError("offset.gltf", mutate([](json& j) { j["accessors"][0]["byteOffset"] = 8; }), "reads past the end");
    expectError("absurd.gltf", mutate([](json& j) { j["accessors"][1]["count"] = 4000000000u; }), "reads past the end");
    expectError("unbacked.gltf", mutate([](json& j) {
                    j["accessors"][0].erase("bufferView");
                    j["accessors"][0]["count"] = 3000000000u;
                }),
                "absurd count");
    expectError("stride.gltf", mutate([](json& j) { j["bufferViews"][0]["byteStride"] = 8; }), "byteStride");
    expectError("indextype.gltf", mutate([](json& j) { j["accessors"][1]["componentType"] = 5126; }),
                "expected unsigned byte, short or int");
    expectError("postype.gltf", mutate([](json& j) { j["accessors"][0]["type"] = "VEC2"; }), "expected VEC3");
    expectError("matrix.gltf", mutate([](json& j) { j["nodes"][0]["matrix"] = {1, 0, 0}; }), "matrix");
    expectError("version.gltf", mutate([](json& j) { j["asset"]["version"] = "1.0"; }), "version 1.0");
    expectError("lines.gltf", mutate([](json& j) { j["meshes"][0]["primitives"][0]["mode"] = 1; }),
                "no triangles, nothing to draw (only 1 point/line primitives)");
    expectError("flat.gltf", meshDoc({0, 0, 0, 1, 1, 1, 2, 2, 2}, {0, 1, 2}).dump(), "degenerate");

    // Broken sections that are never used (animations here) do not stop the geometry.
    {
        json j = good;
        j["animations"] = json::array({{{"channels", json::array({json::object()})}, {"samplers", json::array({json::object()})}}});
        j["images"] = json::array({{{"uri", "nowhere.png"}}});
        LoadedModel m = loadGltf(tmp.file("anim.gltf", j.dump()).string(), {});
        EXPECT_EQ(m.mesh.indices.size(), 36u);
        ASSERT_FALSE(m.warnings.empty());
        EXPECT_EQ(m.warnings[0].rfind("ignored animations, images (not used here), which did not parse: ", 0), 0u)
            << m.warnings[0];
    }
}

TEST(GltfBadInput, MessagesArePrintableAndSayWhy) {
    TempDir tmp;
    // A PNG renamed .gltf: its first byte is 0x89.
    const std::string png = std::string("\x89PNG\r\n\x1a\n") + std::string(24, '\0');
    std::string e = loadError(tmp.file("picture.gltf", png));
    EXPECT_EQ(e.rfind(tmp.file("picture.gltf", png).string() + ": ", 0), 0u) << e;
    for (unsigned char ch : e) EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << "byte " << int(ch) << " in: " << e;
    // A number beyond double range: the parser's reason, not its exception's name.
    std::string text = meshDoc({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}).dump();
    text.insert(1, "\"extras\":1e309,");
    e = loadError(tmp.file("huge.gltf", text));
    EXPECT_NE(e.find("huge.gltf"), std::string::npos) << e;
    EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
    EXPECT_NE(e.find("1e309"), std::string::npos) << e;
}

TEST(GltfBadInput, EmptyMeshesAndWrongBufferTypesAreNamed) {
    TempDir tmp;
    json j = meshDoc({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    j["meshes"][0]["primitives"] = json::object();
    std::string e = loadError(tmp.file("object.gltf", j.dump()));
    EXPECT_NE(e.find("meshes without primitives"), std::string::npos) << e;

    e = loadError(tmp.file("two.gltf", meshDoc({0, 0, 0, 1, 0, 0}, {0, 1}).dump()));
    EXPECT_NE(e.find("1 triangle primitives with fewer than 3 vertices"), std::string::npos) << e;

    j = meshDoc({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    std::string uri = j["buffers"][0]["uri"].get<std::string>();
    j["buffers"][0]["uri"] = "data:application/foo" + uri.substr(uri.find(';'));
    e = loadError(tmp.file("mime.gltf", j.dump()));
    EXPECT_NE(e.find("data: URI of type 'application/foo'"), std::string::npos) << "got: " << e;
    EXPECT_EQ(e.find("File not found"), std::string::npos) << e;
}

