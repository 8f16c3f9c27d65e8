// Edges the file already knows (gltf_outline): CESIUM_primitive_outline and
// EXT_mesh_primitive_edge_visibility become exactly the stroke edges, each
// classified from its adjacent faces; --guess-edges (LoadOptions::guessEdges)
// brings back the crease-angle edges; malformed extensions warn and fall back.
#include "gltf_test_util.hpp"

#include <glm/geometric.hpp>

#include <map>
#include <utility>

using namespace gltf_test;
using vedute::city::EdgeClass;
using vedute::city::MeshEdge;

namespace {

using Point = std::array<long, 3>;
using EdgeKey = std::pair<Point, Point>;

Point rounded(glm::vec3 p) { return {std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4)}; }
EdgeKey keyOf(glm::vec3 a, glm::vec3 b) {
    Point pa = rounded(a), pb = rounded(b);
    return pa < pb ? EdgeKey{pa, pb} : EdgeKey{pb, pa};
}

// Loaded edges by their end points (order-independent), with their class.
std::map<EdgeKey, EdgeClass> edgeMap(const LoadedModel& m) {
    std::map<EdgeKey, EdgeClass> out;
    for (const MeshEdge& e : m.mesh.edges) {
        auto [it, inserted] = out.emplace(keyOf(e.p0, e.p1), e.cls);
        EXPECT_TRUE(inserted) << "edge emitted twice";
    }
    return out;
}

// Little-endian bytes of `values` as glTF component type `ct`.
std::string encode(const std::vector<double>& values, int ct) {
    std::string bin;
    for (double v : values) {
        if (ct == 5125) { uint32_t x = uint32_t(v); bin.append(reinterpret_cast<const char*>(&x), 4); }
        else if (ct == 5123) { uint16_t x = uint16_t(v); bin.append(reinterpret_cast<const char*>(&x), 2); }
        else if (ct == 5122) { int16_t x = int16_t(v); bin.append(reinterpret_cast<const char*>(&x), 2); }
        else if (ct == 5121) { uint8_t x = uint8_t(v); bin.append(reinterpret_cast<const char*>(&x), 1); }
        else if (ct == 5126) { float x = float(v); bin.append(reinterpret_cast<const char*>(&x), 4); }
    }
    while (bin.size() % 4) bin += '\0';
    return bin;
}

// Adds a buffer, view and SCALAR accessor holding `values` as type `ct`;
// returns the accessor index. `count` overrides the accessor's count.
int addAccessor(json& doc, const std::vector<double>& values, int ct, std::optional<size_t> count = {}) {
    const std::string bin = encode(values, ct);
    doc["buffers"].push_back({{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}});
    doc["bufferViews"].push_back({{"buffer", doc["buffers"].size() - 1}, {"byteLength", bin.size()}});
    doc["accessors"].push_back(
        {{"bufferView", doc["bufferViews"].size() - 1}, {"componentType", ct}, {"count", count.value_or(values.size())}, {"type", "SCALAR"}});
    return int(doc["accessors"].size() - 1);
}

json& primitive(json& doc) { return doc["meshes"][0]["primitives"][0]; }

// A box (gltf_test_util's, 8 shared corners, 12 triangles) with an outline.
json boxWithOutline(const std::vector<double>& outline, int ct = 5125) {
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    const int ai = addAccessor(doc, outline, ct);
    primitive(doc)["extensions"]["CESIUM_primitive_outline"] = {{"indices", ai}};
    doc["extensionsUsed"] = {"CESIUM_primitive_outline"};
    return doc;
}

LoadedModel loadDoc(const TempDir& dir, const json& doc, bool guessEdges = false) {
    LoadOptions o;
    o.zUp = true;  // file coordinates less the origin (0.5, 0.5, 0)
    o.guessEdges = guessEdges;
    return loadGltf(dir.file("m.gltf", doc.dump()).string(), o);
}

// The box corner `i` (index = x + 2y + 4z) as loaded (zUp, origin at the bottom centre).
glm::vec3 corner(uint32_t i) { return glm::vec3(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)) - glm::vec3(0.5f, 0.5f, 0.0f); }

// The 12 box edges as corner pairs: corners differing in one coordinate.
std::vector<std::pair<uint32_t, uint32_t>> boxEdges() {
    std::vector<std::pair<uint32_t, uint32_t>> out;
    for (uint32_t a = 0; a < 8; ++a)
        for (int d = 0; d < 3; ++d)
            if (!(a >> d & 1)) out.push_back({a, a | 1u << d});
    return out;
}

std::vector<double> pairs(const std::vector<std::pair<uint32_t, uint32_t>>& e) {
    std::vector<double> v;
    for (auto [a, b] : e) v.insert(v.end(), {double(a), double(b)});
    return v;
}

std::string allWarnings(const LoadedModel& m) {
    std::string s;
    for (const auto& w : m.warnings) s += w + "\n";
    return s;
}

bool hasWarning(const LoadedModel& m, const std::string& part) { return allWarnings(m).find(part) != std::string::npos; }

}  // namespace

// The Cesium sample box: 24 vertices (4 per face), an outline of its 12
// edges; each edge the crease between its two faces, normals those faces'.
TEST(GltfOutline, CesiumSampleBoxHasItsTwelveEdgesWithBothFaceNormals) {
    auto d = vedute::test::testDataDir();
    const fs::path file = fs::path(d ? *d : "") / "3dtiles-samples/glTF/CESIUM_primitive_outline/BoxPrimitiveOutline/BoxPrimitiveOutline.gltf";
    if (!d || !fs::exists(file)) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const LoadedModel m = loadGltf(file.string(), {});
    checkInvariants(m);
    EXPECT_TRUE(m.warnings.empty()) << allWarnings(m);
    const auto& mesh = m.mesh;
    ASSERT_EQ(mesh.edges.size(), 12u);
    EXPECT_EQ(edgeMap(m).size(), 12u);
    for (const MeshEdge& e : mesh.edges) {
        EXPECT_EQ(e.cls, EdgeClass::Crease);
        const glm::vec3 dir = e.p1 - e.p0;
        int axis = -1, moving = 0;
        for (int k = 0; k < 3; ++k)
            if (std::abs(dir[k]) > 1e-4f) { axis = k; ++moving; }
        ASSERT_EQ(moving, 1) << "a diagonal, not a box edge";
        EXPECT_NEAR(std::abs(dir[axis]), mesh.boundsMax[axis] - mesh.boundsMin[axis], 1e-4f);
        // The two faces at the edge: the box sides its fixed coordinates lie on.
        std::set<Point> expected;
        for (int k = 0; k < 3; ++k) {
            if (k == axis) continue;
            glm::vec3 n(0.0f);
            const bool atMax = std::abs(e.p0[k] - mesh.boundsMax[k]) < 1e-4f;
            ASSERT_TRUE(atMax || std::abs(e.p0[k] - mesh.boundsMin[k]) < 1e-4f) << "edge inside the box";
            n[k] = atMax ? 1.0f : -1.0f;
            expected.insert(rounded(n));
        }
        EXPECT_EQ((std::set<Point>{rounded(e.n0), rounded(e.n1)}), expected);
    }
    // Guessed instead: the same 12 creases plus the 6 face diagonals (smooth).
    LoadOptions guess;
    guess.guessEdges = true;
    const LoadedModel g = loadGltf(file.string(), guess);
    EXPECT_EQ(countClass(g, EdgeClass::Crease), 12u);
    EXPECT_EQ(countClass(g, EdgeClass::Smooth), 6u);
    EXPECT_EQ(g.mesh.edges.size(), 18u);
}

// An outline that leaves out a crease the angle rule draws and names a
// coplanar diagonal it does not: the edges are exactly the outline's.
TEST(GltfOutline, EdgesAreExactlyTheOutlines) {
    TempDir dir;
    auto outline = boxEdges();
    const auto leftOut = outline.back();
    outline.pop_back();
    outline.push_back({0, 6});  // the diagonal of the x = 0 face (triangles 0 4 6, 0 6 2)
    const LoadedModel m = loadDoc(dir, boxWithOutline(pairs(outline)));
    checkInvariants(m);
    EXPECT_TRUE(m.warnings.empty()) << allWarnings(m);
    std::map<EdgeKey, EdgeClass> expected;
    for (auto [a, b] : outline) expected[keyOf(corner(a), corner(b))] = EdgeClass::Crease;
    EXPECT_EQ(edgeMap(m), expected);
    for (const MeshEdge& e : m.mesh.edges) {
        EXPECT_NEAR(glm::length(e.n0), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(e.n1), 1.0f, 1e-5f);  // two faces each, both normals
    }
    const MeshEdge* diag = nullptr;
    for (const MeshEdge& e : m.mesh.edges)
        if (keyOf(e.p0, e.p1) == keyOf(corner(0), corner(6))) diag = &e;
    ASSERT_NE(diag, nullptr);
    EXPECT_NEAR(glm::dot(diag->n0, diag->n1), 1.0f, 1e-5f);  // coplanar faces, drawn as the file says

    // --guess-edges: the crease-angle result, the left-out edge back, the diagonal smooth.
    const LoadedModel g = loadDoc(dir, boxWithOutline(pairs(outline)), true);
    const LoadedModel plain = loadDoc(dir, meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices));
    const auto ge = edgeMap(g);
    EXPECT_EQ(ge, edgeMap(plain));
    EXPECT_EQ(ge.at(keyOf(corner(leftOut.first), corner(leftOut.second))), EdgeClass::Crease);
    EXPECT_EQ(ge.at(keyOf(corner(0), corner(6))), EdgeClass::Smooth);
    EXPECT_EQ(countClass(g, EdgeClass::Crease), 12u);
}

// Index types: signed short (as in the Cesium sample) and unsigned short
// give the same edges; a segment named twice (either way round) is one edge.
TEST(GltfOutline, IndexTypesAndRepeatedSegments) {
    TempDir dir;
    auto outline = boxEdges();
    const LoadedModel u32 = loadDoc(dir, boxWithOutline(pairs(outline)));
    EXPECT_EQ(u32.mesh.edges.size(), 12u);
    EXPECT_EQ(edgeMap(loadDoc(dir, boxWithOutline(pairs(outline), 5122))), edgeMap(u32));
    EXPECT_EQ(edgeMap(loadDoc(dir, boxWithOutline(pairs(outline), 5123))), edgeMap(u32));
    outline.push_back({outline[0].second, outline[0].first});
    outline.push_back(outline[1]);
    const LoadedModel twice = loadDoc(dir, boxWithOutline(pairs(outline)));
    EXPECT_EQ(edgeMap(twice), edgeMap(u32));
    EXPECT_TRUE(twice.warnings.empty()) << allWarnings(twice);
}

// A segment that is no triangle edge (the box's space diagonal) is dropped and counted.
TEST(GltfOutline, SegmentsOffTheTrianglesAreDroppedWithAWarning) {
    TempDir dir;
    auto outline = boxEdges();
    outline.push_back({0, 7});
    const LoadedModel m = loadDoc(dir, boxWithOutline(pairs(outline)));
    checkInvariants(m);
    EXPECT_EQ(m.mesh.edges.size(), 12u);
    EXPECT_EQ(warningCount(m, " outline segments match no drawn triangle edge (dropped)"), 1u) << allWarnings(m);
}

// Malformed outlines: one warning naming the cause, the edges guessed, no crash.
TEST(GltfOutline, MalformedOutlinesWarnAndFallBackToGuessing) {
    TempDir dir;
    const auto guessed = edgeMap(loadDoc(dir, meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices)));
    ASSERT_EQ(guessed.size(), 18u);
    struct Case {
        const char* name;
        json doc;
        const char* says;
    };
    std::vector<Case> cases;
    cases.push_back({"out of range", boxWithOutline({0, 1, 1, 99}), "index 99 out of range: POSITION has 8 vertices"});
    cases.push_back({"odd count", boxWithOutline({0, 1, 1}), "odd count 3"});
    cases.push_back({"float", boxWithOutline({0, 1, 1, 3}, 5126), "component type float"});
    cases.push_back({"negative", boxWithOutline({0, -1}, 5122), "index -1 out of range"});
    json noAccessor = boxWithOutline({0, 1});
    primitive(noAccessor)["extensions"]["CESIUM_primitive_outline"]["indices"] = 42;
    cases.push_back({"no accessor", noAccessor, "refers to accessor 42, which does not exist"});
    json noIndices = boxWithOutline({0, 1});
    primitive(noIndices)["extensions"]["CESIUM_primitive_outline"] = {{"index", 1}};
    cases.push_back({"no indices", noIndices, "has no accessor index \"indices\""});
    json fraction = boxWithOutline({0, 1});
    primitive(fraction)["extensions"]["CESIUM_primitive_outline"]["indices"] = 1.5;
    cases.push_back({"fraction", fraction, "refers to accessor 1.5, which does not exist"});
    json vec2 = boxWithOutline({0, 1});
    vec2["accessors"].back()["type"] = "VEC2";
    vec2["accessors"].back()["count"] = 1;
    cases.push_back({"VEC2", vec2, "is VEC2, expected SCALAR"});
    json pastEnd = boxWithOutline({0, 1});
    pastEnd["accessors"].back()["count"] = 1000;
    cases.push_back({"past the end", pastEnd, "reads past the end of buffer view"});
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const LoadedModel m = loadDoc(dir, c.doc);
        checkInvariants(m);
        EXPECT_EQ(edgeMap(m), guessed);
        ASSERT_EQ(m.warnings.size(), 1u) << allWarnings(m);
        EXPECT_TRUE(hasWarning(m, "1 primitives' edge extensions unusable")) << allWarnings(m);
        EXPECT_TRUE(hasWarning(m, "mesh 0 primitive 0: CESIUM_primitive_outline")) << allWarnings(m);
        EXPECT_TRUE(hasWarning(m, c.says)) << allWarnings(m);
        EXPECT_EQ(m.warnings[0].find('\n'), std::string::npos);
        // --guess-edges never looks at them.
        EXPECT_TRUE(loadDoc(dir, c.doc, true).warnings.empty());
    }
    // An extension that is not an object (tinygltf drops it): no outline, the edges guessed.
    json array = boxWithOutline({0, 1});
    primitive(array)["extensions"]["CESIUM_primitive_outline"] = json::array({1, 2});
    EXPECT_EQ(edgeMap(loadDoc(dir, array)), guessed);
}

namespace {

// A unit quad folded along its diagonal 0-2 by 54.7 degrees (a crease the
// angle rule draws): triangles 0 1 2 and 0 2 3.
json foldedQuad() {
    return meshDoc({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1}, {0, 1, 2, 0, 2, 3});
}

json withVisibility(json doc, const std::vector<double>& bytes) {
    const int ai = addAccessor(doc, bytes, 5121);
    primitive(doc)["extensions"]["EXT_mesh_primitive_edge_visibility"] = {{"visibility", ai}};
    doc["extensionsUsed"] = {"EXT_mesh_primitive_edge_visibility"};
    doc["extensionsRequired"] = {"EXT_mesh_primitive_edge_visibility"};
    return doc;
}

// 2 bits per triangle edge (v0:v1, v1:v2, v2:v0), triangle after triangle.
std::vector<double> packVisibility(const std::vector<unsigned>& perEdge) {
    std::vector<double> bytes((perEdge.size() * 2 + 7) / 8, 0.0);
    for (size_t i = 0; i < perEdge.size(); ++i) bytes[i / 4] += double(perEdge[i] << (2 * (i % 4)));
    return bytes;
}

glm::vec3 quadCorner(int i) {
    const glm::vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}};
    return p[i] - glm::vec3(0.5f, 0.5f, 0.0f);
}

}  // namespace

// Visibility bits hide the diagonal (a crease by angle) and keep the border.
TEST(GltfEdgeVisibility, HiddenDiagonalAndHardBorder) {
    TempDir dir;
    // Triangle 0 1 2: 0:1 hard, 1:2 hard, 2:0 hidden; triangle 0 2 3: 0:2 hidden, 2:3 hard, 3:0 hard.
    const std::vector<double> bytes = packVisibility({2, 2, 0, 0, 2, 2});
    ASSERT_EQ(bytes, (std::vector<double>{10, 10}));
    const LoadedModel m = loadDoc(dir, withVisibility(foldedQuad(), bytes));
    checkInvariants(m);
    EXPECT_TRUE(m.warnings.empty()) << allWarnings(m);
    std::map<EdgeKey, EdgeClass> expected;
    for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}}) expected[keyOf(quadCorner(a), quadCorner(b))] = EdgeClass::Boundary;
    EXPECT_EQ(edgeMap(m), expected);
    for (const MeshEdge& e : m.mesh.edges) EXPECT_EQ(e.n1, glm::vec3(0.0f));  // one face: boundary

    // Guessed: the fold is a crease.
    const auto guessed = edgeMap(loadDoc(dir, withVisibility(foldedQuad(), bytes), true));
    EXPECT_EQ(guessed.size(), 5u);
    EXPECT_EQ(guessed.at(keyOf(quadCorner(0), quadCorner(2))), EdgeClass::Crease);

    // A silhouette diagonal (1 once, 0 for the other occurrence) is smooth,
    // with both faces' normals; a hard one (2, then 3) a crease.
    const LoadedModel s = loadDoc(dir, withVisibility(foldedQuad(), packVisibility({2, 2, 1, 0, 2, 2})));
    const auto se = edgeMap(s);
    EXPECT_EQ(se.size(), 5u);
    EXPECT_EQ(se.at(keyOf(quadCorner(0), quadCorner(2))), EdgeClass::Smooth);
    for (const MeshEdge& e : s.mesh.edges) {
        if (e.cls == EdgeClass::Smooth) {
            EXPECT_LT(glm::dot(e.n0, e.n1), 0.9f);
        }
    }
    const auto he = edgeMap(loadDoc(dir, withVisibility(foldedQuad(), packVisibility({2, 2, 2, 3, 2, 2}))));
    EXPECT_EQ(he.size(), 5u);
    EXPECT_EQ(he.at(keyOf(quadCorner(0), quadCorner(2))), EdgeClass::Crease);
}

// A mirroring node (negative determinant: the loader swaps two corners of
// each triangle) keeps the bits on the edges they belong to.
TEST(GltfEdgeVisibility, MirroredInstanceKeepsItsEdges) {
    TempDir dir;
    json doc = withVisibility(foldedQuad(), packVisibility({2, 0, 0, 0, 2, 0}));  // only 0:1 and 2:3
    doc["nodes"][0]["scale"] = {-1, 1, 1};
    const LoadedModel m = loadDoc(dir, doc);
    checkInvariants(m);
    auto mirrored = [](int i) { glm::vec3 p = quadCorner(i); p.x = -p.x; return p; };
    std::map<EdgeKey, EdgeClass> expected{{keyOf(mirrored(0), mirrored(1)), EdgeClass::Boundary},
                                          {keyOf(mirrored(2), mirrored(3)), EdgeClass::Boundary}};
    EXPECT_EQ(edgeMap(m), expected);
}

// lineStrings: hard edges as strings of vertex indices, split by the restart value.
TEST(GltfEdgeVisibility, LineStrings) {
    TempDir dir;
    json doc = foldedQuad();
    const int ai = addAccessor(doc, {0, 1, 2, 65535, 3, 0}, 5123);
    primitive(doc)["extensions"]["EXT_mesh_primitive_edge_visibility"] = {{"lineStrings", json::array({{{"indices", ai}}})}};
    const LoadedModel m = loadDoc(dir, doc);
    EXPECT_TRUE(m.warnings.empty()) << allWarnings(m);
    std::map<EdgeKey, EdgeClass> expected;
    for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {3, 0}}) expected[keyOf(quadCorner(a), quadCorner(b))] = EdgeClass::Boundary;
    EXPECT_EQ(edgeMap(m), expected);
}

TEST(GltfEdgeVisibility, MalformedBitfieldsWarn) {
    TempDir dir;
    const auto guessed = edgeMap(loadDoc(dir, foldedQuad()));
    json shortField = withVisibility(foldedQuad(), {10});  // 12 bits need 2 bytes
    json wrongType = foldedQuad();
    const int ai = addAccessor(wrongType, {10, 10}, 5123);
    primitive(wrongType)["extensions"]["EXT_mesh_primitive_edge_visibility"] = {{"visibility", ai}};
    json empty = foldedQuad();
    primitive(empty)["extensions"]["EXT_mesh_primitive_edge_visibility"] = json::object();
    for (const auto& [doc, says] : {std::pair{shortField, "has 1 bytes, 2 needed for 2 triangles"},
                                   std::pair{wrongType, "must be SCALAR unsigned byte"},
                                   std::pair{empty, "has neither visibility nor lineStrings"}}) {
        SCOPED_TRACE(says);
        const LoadedModel m = loadDoc(dir, doc);
        EXPECT_EQ(edgeMap(m), guessed);
        ASSERT_EQ(m.warnings.size(), 1u) << allWarnings(m);
        EXPECT_TRUE(hasWarning(m, says)) << allWarnings(m);
    }
}

// The distinct outline segments of a GLB's first primitive, by their end
// points' file positions rounded to 1 mm.
size_t distinctSegments(const fs::path& file, const json& j) {
    const std::string s = readAll(file);
    uint32_t jsonLen;
    std::memcpy(&jsonLen, s.data() + 12, 4);
    const char* bin = s.data() + 20 + jsonLen + 8;
    auto data = [&](size_t ai) {
        const json& a = j["accessors"][ai];
        const json& v = j["bufferViews"][a["bufferView"].get<size_t>()];
        return bin + v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
    };
    const json& prim = j["meshes"][0]["primitives"][0];
    const size_t oi = prim["extensions"]["CESIUM_primitive_outline"]["indices"].get<size_t>();
    const size_t posAccessor = prim["attributes"]["POSITION"].get<size_t>();
    const char* pos = data(posAccessor);
    const size_t stride = j["bufferViews"][j["accessors"][posAccessor]["bufferView"].get<size_t>()].value("byteStride", size_t(12));
    const char* idx = data(oi);
    auto point = [&](uint32_t v) {
        float p[3];
        std::memcpy(p, pos + size_t(v) * stride, 12);
        return Point{std::lround(p[0] * 1e3), std::lround(p[1] * 1e3), std::lround(p[2] * 1e3)};
    };
    std::set<EdgeKey> out;
    const size_t n = j["accessors"][oi]["count"].get<size_t>();
    EXPECT_EQ(j["accessors"][oi]["componentType"].get<int>(), 5125);
    for (size_t i = 0; i + 1 < n; i += 2) {
        uint32_t a, b;
        std::memcpy(&a, idx + i * 4, 4);
        std::memcpy(&b, idx + i * 4 + 4, 4);
        const Point pa = point(a), pb = point(b);
        if (pa != pb) out.insert(pa < pb ? EdgeKey{pa, pb} : EdgeKey{pb, pa});
    }
    return out.size();
}

// The 3D BAG tiles (one primitive, one feature per building, an outline of
// every polygon edge): each segment becomes one edge of its building, or is
// counted as dropped; the file's edges are fewer than the guessed ones
// (no smooth triangulation diagonals).
TEST(GltfOutline, BagTilesTakeTheirOutlines) {
    auto d = vedute::test::testDataDir();
    if (!d) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    int loaded = 0;
    for (const char* name : {"1_1_0.glb", "2_3_2.glb"}) {
        const fs::path file = fs::path(*d) / "city-gltf-3dbag-sibbe/content" / name;
        if (!fs::exists(file)) continue;
        SCOPED_TRACE(name);
        const json j = gltfJson(file);
        const json& prim = j["meshes"][0]["primitives"][0];
        const size_t segments = j["accessors"][prim["extensions"]["CESIUM_primitive_outline"]["indices"].get<size_t>()]["count"].get<size_t>() / 2;
        const LoadedModel m = loadGltf(file.string(), {});
        checkInvariants(m);
        LoadOptions guess;
        guess.guessEdges = true;
        const LoadedModel g = loadGltf(file.string(), guess);
        const uint64_t dropped = warningCount(m, " outline segments match no drawn triangle edge (dropped)");
        EXPECT_EQ(countClass(m, EdgeClass::Smooth), 0u);  // an outline names hard edges only
        // Polygons list their shared edges each: one edge per distinct segment (by position, to 1 mm).
        const size_t distinct = distinctSegments(file, j);
        EXPECT_LT(distinct, segments);
        EXPECT_NEAR(double(m.mesh.edges.size() + dropped), double(distinct), 0.01 * double(distinct));
        EXPECT_EQ(m.mesh.buildings.size(), g.mesh.buildings.size());
        ++loaded;
    }
    if (loaded == 0) GTEST_SKIP() << "3D BAG tiles not found";
}
