// 3D Tiles 1.0 b3dm: one object per batch id with its batch table row, the
// feature table's RTC_CENTER, the legacy headers, and one-line errors for
// truncated or inconsistent files.
#include "gltf_test_util.hpp"

#include "models/b3dm.hpp"

#include <map>

using namespace gltf_test;
using vedute::Error;
using vedute::models::loadB3dm;
using vedute::models::loadModel;

namespace {

std::optional<fs::path> tilesSamples() {
    auto d = vedute::test::testDataDir();
    if (!d) return std::nullopt;
    fs::path p = fs::path(*d) / "3dtiles-samples";
    if (!fs::exists(p)) return std::nullopt;
    return p;
}

#define NEED_TILES(var)                                                                      \
    auto var##_opt = tilesSamples();                                                         \
    if (!var##_opt) GTEST_SKIP() << "3dtiles-samples not found (set VEDUTE_TEST_DATA)"; \
    const fs::path var = *var##_opt

uint32_t u32(const std::string& s, size_t at) {
    uint32_t v;
    std::memcpy(&v, s.data() + at, 4);
    return v;
}

void putU32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

// A b3dm's tables read here, independently of the loader (current header only).
struct RawB3dm {
    json featureTable, batchTable;
};
RawB3dm rawTables(const std::string& b) {
    uint32_t ftj = u32(b, 12), ftb = u32(b, 16), btj = u32(b, 20);
    RawB3dm r;
    r.featureTable = json::parse(b.substr(28, ftj));
    r.batchTable = btj ? json::parse(b.substr(28 + ftj + ftb, btj)) : json::object();
    return r;
}

// Two unit boxes, side by side along x, as one primitive whose _BATCHID
// is 0 for the first and 1 for the second; a GLB with one JSON chunk.
std::string twoBoxGlb(const char* batchAttribute = "_BATCHID") {
    std::vector<float> pos = boxPositions({0, 0, 0}, {1, 1, 1});
    std::vector<float> second = boxPositions({3, 0, 0}, {4, 2, 1});
    pos.insert(pos.end(), second.begin(), second.end());
    std::vector<uint32_t> idx = kBoxIndices;
    for (uint32_t i : kBoxIndices) idx.push_back(i + 8);
    json doc = meshDoc(pos, idx);
    std::vector<float> batch(16, 0.0f);
    std::fill(batch.begin() + 8, batch.end(), 1.0f);
    std::string bin(reinterpret_cast<const char*>(pos.data()), pos.size() * 4);
    bin.append(reinterpret_cast<const char*>(idx.data()), idx.size() * 4);
    const size_t batchAt = bin.size();
    bin.append(reinterpret_cast<const char*>(batch.data()), batch.size() * 4);
    doc["buffers"][0] = {{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}};
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", batchAt}, {"byteLength", 64}});
    doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 16}, {"type", "SCALAR"}});
    doc["meshes"][0]["primitives"][0]["attributes"][batchAttribute] = 2;
    std::string text = doc.dump();
    while (text.size() % 4) text += ' ';
    std::string glb = "glTF";
    putU32(glb, 2);
    putU32(glb, uint32_t(20 + text.size()));
    putU32(glb, uint32_t(text.size()));
    glb += "JSON" + text;
    return glb;
}

std::string padded(std::string s, char pad) {
    while ((28 + s.size()) % 8) s += pad;
    return s;
}

// A b3dm (current header) around `glb`.
std::string b3dm(const std::string& glb, const json& featureTable, const json& batchTable = nullptr,
                 const std::string& ftBin = {}, const std::string& btBin = {}) {
    std::string ftj = padded(featureTable.dump(), ' ');
    std::string btj = batchTable.is_null() ? std::string() : padded(batchTable.dump(), ' ');
    std::string out = "b3dm";
    putU32(out, 1);
    putU32(out, uint32_t(28 + ftj.size() + ftBin.size() + btj.size() + btBin.size() + glb.size()));
    for (size_t n : {ftj.size(), ftBin.size(), btj.size(), btBin.size()}) putU32(out, uint32_t(n));
    return out + ftj + ftBin + btj + btBin + glb;
}

// The world position of every vertex (origin + local position).
std::vector<glm::dvec3> worldPositions(const LoadedModel& m) {
    std::vector<glm::dvec3> out;
    for (const auto& v : m.mesh.vertices) out.push_back(m.origin + glm::dvec3(v.pos));
    return out;
}

void checkModel(const LoadedModel& m) {
    LoadedModel copy = m;
    copy.format = "glTF";  // checkInvariants is the glTF loader's
    checkInvariants(copy);
}

void expectError(const TempDir& dir, const std::string& bytes, const std::string& what, const std::string& label) {
    gltf_test::expectLoadError(dir, "bad.b3dm", bytes, what, label);
}

TEST(B3dm, CityTilesGiveOneObjectPerBatchId) {
    NEED_TILES(root);
    const fs::path city = root / "1.0/TilesetWithRequestVolume/city";
    int files = 0;
    for (const char* name : {"ll.b3dm", "lr.b3dm", "ul.b3dm", "ur.b3dm"}) {
        SCOPED_TRACE(name);
        const RawB3dm raw = rawTables(readAll(city / name));
        const size_t batchLength = raw.featureTable.at("BATCH_LENGTH").get<size_t>();
        ASSERT_GT(batchLength, 1u);
        LoadedModel m = loadModel((city / name).string());
        checkModel(m);
        EXPECT_EQ(m.format, "b3dm");
        ASSERT_EQ(m.objectNames.size(), batchLength);
        std::set<std::string> batches;
        for (size_t o = 0; o < batchLength; ++o) {
            const std::string batch(m.attributes.find(o, "batch id"));
            ASSERT_FALSE(batch.empty()) << "object " << o;
            batches.insert(batch);
            const size_t b = std::stoul(batch);
            ASSERT_LT(b, batchLength);
            for (auto it = raw.batchTable.begin(); it != raw.batchTable.end(); ++it)
                EXPECT_EQ(m.attributes.find(o, it.key()), it.value().at(b).dump()) << it.key();
            // The batch table's "id" (numbers) names the objects.
            EXPECT_EQ(m.objectNames[o], "id " + raw.batchTable.at("id").at(b).dump());
        }
        EXPECT_EQ(batches.size(), batchLength);  // each batch id once
        if (!m.geoFrame.geocentric) {
            // RTC_CENTER applied: the tile lies around it (a few hundred metres of city).
            const json& rtc = raw.featureTable.at("RTC_CENTER");
            glm::dvec3 centre(rtc[0].get<double>(), rtc[1].get<double>(), rtc[2].get<double>());
            EXPECT_LT(glm::length(m.origin - centre), 500.0);
        }
        ++files;
    }
    EXPECT_EQ(files, 4);
}

TEST(B3dm, WithoutBatchIdsIsOneObject) {
    NEED_TILES(root);
    const fs::path dragon = root / "1.0/TilesetWithDiscreteLOD/dragon_low.b3dm";
    ASSERT_EQ(rawTables(readAll(dragon)).featureTable.at("BATCH_LENGTH"), 0);
    LoadedModel m = loadB3dm(dragon.string(), {});
    checkModel(m);
    EXPECT_EQ(m.objectNames.size(), 1u);
    EXPECT_GT(m.mesh.indices.size(), 3000u);
}

TEST(B3dm, BatchTableNamesAndAttributes) {
    TempDir dir;
    const std::string glb = twoBoxGlb();
    json bt = {{"name", {"north", "south"}}, {"height", {10.5, 20}}, {"tags", {json::array({1, 2}), "x"}}};
    LoadedModel m = loadModel(dir.file("t.b3dm", b3dm(glb, {{"BATCH_LENGTH", 2}}, bt)).string());
    checkModel(m);
    ASSERT_EQ(m.objectNames.size(), 2u);
    std::map<std::string, size_t> byName;
    for (size_t o = 0; o < 2; ++o) byName[m.objectNames[o]] = o;
    ASSERT_EQ(byName.count("north"), 1u);
    ASSERT_EQ(byName.count("south"), 1u);
    const size_t n = byName["north"], s = byName["south"];
    EXPECT_EQ(m.attributes.find(n, "batch id"), "0");
    EXPECT_EQ(m.attributes.find(s, "batch id"), "1");
    EXPECT_EQ(m.attributes.find(n, "height"), "10.5");
    EXPECT_EQ(m.attributes.find(s, "height"), "20");
    EXPECT_EQ(m.attributes.find(n, "tags"), "[1,2]");
    EXPECT_EQ(m.attributes.find(s, "tags"), "x");
    // The first box (batch 0) is the unit cube, the second 1 x 2 x 1: their triangles went to the right objects.
    EXPECT_EQ(m.mesh.buildings[n].indexCount, 36u);
    EXPECT_EQ(m.mesh.buildings[s].indexCount, 36u);
    // Without a name-like property: "batch N".
    LoadedModel plain = loadModel(dir.file("u.b3dm", b3dm(glb, {{"BATCH_LENGTH", 2}})).string());
    std::set<std::string> names(plain.objectNames.begin(), plain.objectNames.end());
    EXPECT_EQ(names, (std::set<std::string>{"batch 0", "batch 1"}));
    // BATCHID (no underscore) is read too.
    LoadedModel old = loadModel(dir.file("v.b3dm", b3dm(twoBoxGlb("BATCHID"), {{"BATCH_LENGTH", 2}})).string());
    EXPECT_EQ(old.objectNames.size(), 2u);
}

TEST(B3dm, PlainGltfWithBatchIdsIsUnchanged) {
    TempDir dir;
    const std::string glb = twoBoxGlb();
    LoadedModel asFile = loadGltf(dir.file("t.glb", glb).string(), {});
    EXPECT_EQ(asFile.objectNames.size(), 1u);
    std::vector<uint8_t> bytes(glb.begin(), glb.end());
    LoadedModel fromBytes = vedute::models::loadGltfBytes(bytes, "t.glb", {});
    EXPECT_EQ(fromBytes.objectNames.size(), 1u);
    EXPECT_EQ(fromBytes.mesh.indices.size(), asFile.mesh.indices.size());
    LoadOptions split;
    split.batchIdObjects = true;
    EXPECT_EQ(vedute::models::loadGltfBytes(bytes, "t.glb", split).objectNames.size(), 2u);
}

TEST(B3dm, BinaryBatchTableProperties) {
    TempDir dir;
    std::string bin;
    for (float h : {10.5f, 20.25f}) bin.append(reinterpret_cast<const char*>(&h), 4);
    for (uint16_t v : {1, 2, 3, 4, 5, 6}) bin.append(reinterpret_cast<const char*>(&v), 2);
    json bt = {{"height", {{"byteOffset", 0}, {"componentType", "FLOAT"}, {"type", "SCALAR"}}},
               {"rgb", {{"byteOffset", 8}, {"componentType", "UNSIGNED_SHORT"}, {"type", "VEC3"}}}};
    auto parts = vedute::models::parseB3dm(
        [&] {
            std::string s = b3dm(twoBoxGlb(), {{"BATCH_LENGTH", 2}}, bt, {}, bin);
            return std::vector<uint8_t>(s.begin(), s.end());
        }(),
        "t.b3dm");
    ASSERT_EQ(parts.batchTable.size(), 2u);
    EXPECT_EQ(parts.batchTable[0].name, "height");
    EXPECT_EQ(parts.batchTable[0].values, (std::vector<std::string>{"10.5", "20.25"}));
    EXPECT_EQ(parts.batchTable[1].values, (std::vector<std::string>{"[1,2,3]", "[4,5,6]"}));
    // Out of the binary body: an error.
    bt["rgb"]["byteOffset"] = 12;
    expectError(dir, b3dm(twoBoxGlb(), {{"BATCH_LENGTH", 2}}, bt, {}, bin), "run past the end of the binary body",
                "binary property out of range");
}

TEST(B3dm, RtcCenterMovesTheModelByExactlyIt) {
    TempDir dir;
    const std::string glb = twoBoxGlb();
    // Exact in float32 too (the binary form); not geocentric, so no frame is chosen.
    const glm::dvec3 rtc(1000.5, -2000.25, 300.125);
    LoadedModel base = loadModel(dir.file("a.b3dm", b3dm(glb, {{"BATCH_LENGTH", 2}})).string());
    LoadedModel asJson = loadModel(
        dir.file("b.b3dm", b3dm(glb, {{"BATCH_LENGTH", 2}, {"RTC_CENTER", {rtc.x, rtc.y, rtc.z}}})).string());
    std::string ftBin;
    for (float f : {float(rtc.x), float(rtc.y), float(rtc.z)}) ftBin.append(reinterpret_cast<const char*>(&f), 4);
    LoadedModel asBinary = loadModel(
        dir.file("c.b3dm", b3dm(glb, {{"BATCH_LENGTH", 2}, {"RTC_CENTER", {{"byteOffset", 0}}}}, nullptr, ftBin))
            .string());
    const auto p0 = worldPositions(base);
    for (const LoadedModel* m : {&asJson, &asBinary}) {
        // Added in the Z-up frame, after the Y-up conversion: the offset is rtc itself, not permuted.
        EXPECT_NEAR(m->origin.x - base.origin.x, rtc.x, 1e-9);
        EXPECT_NEAR(m->origin.y - base.origin.y, rtc.y, 1e-9);
        EXPECT_NEAR(m->origin.z - base.origin.z, rtc.z, 1e-9);
        const auto p = worldPositions(*m);
        ASSERT_EQ(p.size(), p0.size());
        for (size_t i = 0; i < p.size(); ++i)
            ASSERT_LT(glm::length(p[i] - p0[i] - rtc), 1e-5) << "vertex " << i;
    }
}

TEST(B3dm, LegacyHeaders) {
    TempDir dir;
    const std::string glb = twoBoxGlb();
    std::string bt = padded(json{{"name", {"a", "b"}}}.dump(), ' ');
    while ((20 + bt.size()) % 4) bt += ' ';
    // [batchLength] [batchTableByteLength], 20 bytes.
    std::string legacy20 = "b3dm";
    putU32(legacy20, 1);
    putU32(legacy20, uint32_t(20 + bt.size() + glb.size()));
    putU32(legacy20, 2);
    putU32(legacy20, uint32_t(bt.size()));
    legacy20 += bt + glb;
    // [batchTableJsonByteLength] [batchTableBinaryByteLength] [batchLength], 24 bytes.
    std::string legacy24 = "b3dm";
    putU32(legacy24, 1);
    putU32(legacy24, uint32_t(24 + bt.size() + glb.size()));
    putU32(legacy24, uint32_t(bt.size()));
    putU32(legacy24, 0);
    putU32(legacy24, 2);
    legacy24 += bt + glb;
    for (const std::string* file : {&legacy20, &legacy24}) {
        LoadedModel m = loadModel(dir.file("legacy.b3dm", *file).string());
        std::set<std::string> names(m.objectNames.begin(), m.objectNames.end());
        EXPECT_EQ(names, (std::set<std::string>{"a", "b"}));
        EXPECT_FALSE(m.warnings.empty());
        EXPECT_NE(m.warnings[0].find("legacy"), std::string::npos) << m.warnings[0];
    }
}

TEST(B3dm, TruncatedAtEveryHeaderField) {
    TempDir dir;
    const std::string good = b3dm(twoBoxGlb(), {{"BATCH_LENGTH", 2}}, json{{"name", {"a", "b"}}});
    const char* fields[] = {"magic", "version", "byteLength", "featureTableJSONByteLength",
                            "featureTableBinaryByteLength", "batchTableJSONByteLength", "batchTableBinaryByteLength"};
    expectError(dir, std::string(), "empty", "0 bytes");
    for (size_t n = 1; n < 28; ++n)
        expectError(dir, good.substr(0, n), std::string("truncated b3dm: ") + std::to_string(n) + " bytes", "cut at " + std::to_string(n));
    for (size_t n = 1; n < 28; ++n) {
        fs::path f = dir.file("cut.b3dm", good.substr(0, n));
        try {
            loadModel(f.string());
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(std::string("(header, ") + fields[n / 4] + ")"), std::string::npos)
                << e.what();
        }
    }
}

TEST(B3dm, EveryCutOfTheFileFailsInOneLine) {
    TempDir dir;
    const std::string good = b3dm(twoBoxGlb(), {{"BATCH_LENGTH", 2}}, json{{"name", {"a", "b"}}});
    ASSERT_NO_THROW(loadModel(dir.file("good.b3dm", good).string()));
    const size_t glbAt = good.size() - twoBoxGlb().size();
    // Every byte of the tables, then every 16th of the GLB (its own container checks are the glTF loader's).
    for (size_t n = 28; n < good.size(); n += n < glbAt + 32 ? 1 : 16) {
        // byteLength left as it is: a mismatch; made to agree: the tables or the GLB run past the end.
        expectError(dir, good.substr(0, n), "byteLength", "cut at " + std::to_string(n));
        std::string cut = good.substr(0, n);
        uint32_t len = uint32_t(n);
        std::memcpy(cut.data() + 8, &len, 4);
        expectError(dir, cut, "", "cut at " + std::to_string(n) + ", byteLength agreeing");
    }
}

TEST(B3dm, InconsistentFilesFailInOneLine) {
    TempDir dir;
    const std::string glb = twoBoxGlb();
    const std::string good = b3dm(glb, {{"BATCH_LENGTH", 2}}, json{{"name", {"a", "b"}}});
    auto patched = [&](size_t at, uint32_t v) {
        std::string s = good;
        std::memcpy(s.data() + at, &v, 4);
        return s;
    };
    expectError(dir, good + "xxxx", "the header says", "byteLength smaller than the file");
    expectError(dir, patched(8, uint32_t(good.size() + 8)), "(header, byteLength)", "byteLength larger than the file");
    expectError(dir, "b3dx" + good.substr(4), "not a b3dm file", "magic");
    expectError(dir, patched(4, 2), "unsupported b3dm version 2", "version");
    expectError(dir, patched(12, 100000), "(header, featureTableJSONByteLength)", "feature table past the end");
    expectError(dir, patched(24, 100000), "(header, batchTableBinaryByteLength)", "batch table past the end");
    std::string bt = padded("{\"name\": [\"a\", \"b\"", ' ');
    std::string badBatch;
    {
        std::string ftj = padded(json{{"BATCH_LENGTH", 2}}.dump(), ' ');
        badBatch = "b3dm";
        putU32(badBatch, 1);
        putU32(badBatch, uint32_t(28 + ftj.size() + bt.size() + glb.size()));
        for (size_t n : {ftj.size(), size_t(0), bt.size(), size_t(0)}) putU32(badBatch, uint32_t(n));
        badBatch += ftj + bt + glb;
    }
    expectError(dir, badBatch, "malformed JSON", "batch table JSON malformed");
    expectError(dir, badBatch, "(batch table JSON)", "batch table JSON malformed, where");
    expectError(dir, b3dm(glb, {{"RTC_CENTER", {1, 2, 3}}}), "no BATCH_LENGTH", "BATCH_LENGTH missing");
    expectError(dir, b3dm(glb, {{"BATCH_LENGTH", -1}}), "BATCH_LENGTH", "BATCH_LENGTH negative");
    expectError(dir, b3dm(glb, {{"BATCH_LENGTH", 2}, {"RTC_CENTER", {1, 2}}}), "RTC_CENTER", "RTC_CENTER of 2");
    expectError(dir, b3dm(glb, {{"BATCH_LENGTH", 2}, {"RTC_CENTER", {{"byteOffset", 4}}}}, nullptr, std::string(12, '\0')),
                "RTC_CENTER", "RTC_CENTER past the binary body");
    expectError(dir, b3dm(std::string(), {{"BATCH_LENGTH", 2}}), "no embedded GLB", "GLB missing");
    expectError(dir, b3dm(std::string(16, 'x'), {{"BATCH_LENGTH", 2}}), "is not a GLB", "not a GLB");
    std::string brokenGlb = glb;
    brokenGlb[20] = '[';  // the JSON chunk no longer parses
    expectError(dir, b3dm(brokenGlb, {{"BATCH_LENGTH", 2}}), "embedded GLB: ", "GLB broken");
    expectError(dir, b3dm(glb.substr(0, glb.size() - 8), {{"BATCH_LENGTH", 2}}), "embedded GLB: truncated GLB",
                "GLB cut");
}

}  // namespace
