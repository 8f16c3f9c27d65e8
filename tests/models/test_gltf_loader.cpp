// glTF loader: Khronos samples (counts computed independently from the
// JSON), variants, primitive modes, axes, large coordinates, city tiles.
#include "models/model.hpp"

#include "core/error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;
using vedute::models::LoadedModel;
using vedute::models::LoadOptions;
using vedute::models::loadGltf;

namespace {

std::optional<fs::path> samples() {
    auto d = vedute::test::testDataDir();
    if (!d) return std::nullopt;
    fs::path p = fs::path(*d) / "khronos-gltf-samples";
    if (!fs::exists(p)) return std::nullopt;
    return p;
}

#define NEED_SAMPLES(var)                                                         \
    auto var##_opt = samples();                                                   \
    if (!var##_opt) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)"; \
    const fs::path var = *var##_opt

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The JSON of a .gltf, or the JSON chunk of a .glb.
json gltfJson(const fs::path& p) {
    std::string s = readAll(p);
    if (s.size() >= 20 && s.compare(0, 4, "glTF") == 0) {
        uint32_t n;
        std::memcpy(&n, s.data() + 12, 4);
        s = s.substr(20, n);
    }
    return json::parse(s);
}

struct Expected {
    uint64_t triangles = 0;
    size_t objects = 0;
    uint64_t pointLinePrimitives = 0;
};

// Triangles and mesh instances of the default scene, from accessor counts.
Expected expectedFromJson(const json& j) {
    Expected e;
    std::set<int> countedMeshes;
    std::function<void(int)> visit = [&](int ni) {
        const json& n = j["nodes"][size_t(ni)];
        if (n.contains("mesh")) {
            int mi = n["mesh"].get<int>();
            uint64_t tris = 0;
            const bool firstVisit = countedMeshes.insert(mi).second;
            for (const json& p : j["meshes"][size_t(mi)]["primitives"]) {
                int mode = p.value("mode", 4);
                uint64_t count = p.contains("indices") ? j["accessors"][p["indices"].get<size_t>()]["count"].get<uint64_t>()
                                                       : j["accessors"][p["attributes"]["POSITION"].get<size_t>()]["count"].get<uint64_t>();
                if (mode == 4) tris += count / 3;
                else if (mode == 5 || mode == 6) tris += count >= 3 ? count - 2 : 0;
                else if (mode <= 3 && firstVisit) ++e.pointLinePrimitives;
            }
            uint64_t instances = 1;
            if (n.contains("extensions") && n["extensions"].contains("EXT_mesh_gpu_instancing")) {
                const json& a = n["extensions"]["EXT_mesh_gpu_instancing"]["attributes"];
                instances = j["accessors"][a.begin()->get<size_t>()]["count"].get<uint64_t>();
            }
            if (tris > 0) {
                e.triangles += tris * instances;
                e.objects += size_t(instances);
            }
        }
        if (n.contains("children"))
            for (const json& c : n["children"]) visit(c.get<int>());
    };
    int scene = j.value("scene", 0);
    for (const json& r : j["scenes"][size_t(scene)]["nodes"]) visit(r.get<int>());
    return e;
}

uint64_t warningCount(const LoadedModel& m, const std::string& suffix) {
    for (const auto& w : m.warnings)
        if (w.size() > suffix.size() && w.compare(w.size() - suffix.size(), suffix.size(), suffix) == 0)
            return std::stoull(w);
    return 0;
}

// Structural invariants every loaded model must satisfy.
void checkInvariants(const LoadedModel& m) {
    const auto& mesh = m.mesh;
    ASSERT_EQ(m.format, "glTF");
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    ASSERT_EQ(mesh.vertices.size(), mesh.indices.size());  // three own vertices per triangle
    ASSERT_EQ(m.objectNames.size(), mesh.buildings.size());
    uint32_t next = 0, nextEdge = 0;
    for (size_t b = 0; b < mesh.buildings.size(); ++b) {
        const auto& r = mesh.buildings[b];
        ASSERT_EQ(r.firstIndex, next);
        ASSERT_GT(r.indexCount, 0u);
        ASSERT_EQ(r.firstEdge, nextEdge);
        next += r.indexCount;
        nextEdge += r.edgeCount;
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k)
            ASSERT_EQ(mesh.vertices[mesh.indices[k]].building, b);
        for (uint32_t k = r.firstEdge; k < r.firstEdge + r.edgeCount; ++k) ASSERT_EQ(mesh.edges[k].building, b);
    }
    ASSERT_EQ(next, mesh.indices.size());
    ASSERT_EQ(nextEdge, mesh.edges.size());
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const auto& a = mesh.vertices[mesh.indices[t]];
        const auto& b = mesh.vertices[mesh.indices[t + 1]];
        const auto& c = mesh.vertices[mesh.indices[t + 2]];
        ASSERT_NEAR(glm::length(a.normal), 1.0f, 1e-4f);
        ASSERT_EQ(a.surface, vedute::models::guessSurface(a.normal));
        // The stored normal is the face normal of the CCW triangle.
        glm::dvec3 n = glm::cross(glm::dvec3(b.pos) - glm::dvec3(a.pos), glm::dvec3(c.pos) - glm::dvec3(a.pos));
        ASSERT_GT(glm::length(n), 0.0) << "degenerate triangle " << t / 3;
        ASSERT_GT(glm::dot(glm::normalize(n), glm::dvec3(a.normal)), 0.9999) << "triangle " << t / 3;
        ASSERT_EQ(a.normal, b.normal);
        ASSERT_EQ(a.normal, c.normal);
        for (const auto* v : {&a, &b, &c})
            for (int k = 0; k < 3; ++k) {
                ASSERT_GE(v->pos[k], mesh.boundsMin[k]);
                ASSERT_LE(v->pos[k], mesh.boundsMax[k]);
            }
    }
    // x and y centred, z starting at 0.
    ASSERT_NEAR(mesh.boundsMin.z, 0.0f, 1e-4f * (1.0f + mesh.boundsMax.z - mesh.boundsMin.z));
    float sx = mesh.boundsMax.x - mesh.boundsMin.x, sy = mesh.boundsMax.y - mesh.boundsMin.y;
    ASSERT_NEAR(mesh.boundsMin.x + mesh.boundsMax.x, 0.0f, 1e-4f * (1.0f + sx));
    ASSERT_NEAR(mesh.boundsMin.y + mesh.boundsMax.y, 0.0f, 1e-4f * (1.0f + sy));
}

std::vector<fs::path> sampleFiles(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        auto ext = e.path().extension();
        if (ext == ".gltf" || ext == ".glb") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Triangles as sorted lists of rounded corner positions (order-independent).
std::multiset<std::array<long, 9>> triangleSet(const LoadedModel& m) {
    std::multiset<std::array<long, 9>> s;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) {
        std::array<std::array<long, 3>, 3> c;
        for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d) c[k][d] = std::lround(m.mesh.vertices[m.mesh.indices[t + k]].pos[d] * 1e4);
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());  // keeps the winding
        s.insert({c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]});
    }
    return s;
}

// A minimal glTF with one embedded buffer of float positions and uint32 indices.
std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
        for (int k = 3; k >= 0; --k) out += t[(v >> (6 * k)) & 63];
    }
    if (i + 1 == in.size()) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16;
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8;
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += t[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

json meshDoc(const std::vector<float>& pos, const std::vector<uint32_t>& idx) {
    std::string bin(reinterpret_cast<const char*>(pos.data()), pos.size() * 4);
    bin.append(reinterpret_cast<const char*>(idx.data()), idx.size() * 4);
    std::array<float, 3> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (size_t i = 0; i < pos.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], pos[i]);
        hi[i % 3] = std::max(hi[i % 3], pos[i]);
    }
    return json{
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"nodes", json::array({{{"mesh", 0}, {"name", "thing"}}})},
        {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}})}}})},
        {"accessors",
         json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", pos.size() / 3}, {"type", "VEC3"}, {"min", lo}, {"max", hi}},
                      {{"bufferView", 1}, {"componentType", 5125}, {"count", idx.size()}, {"type", "SCALAR"}}})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", pos.size() * 4}},
                                     {{"buffer", 0}, {"byteOffset", pos.size() * 4}, {"byteLength", idx.size() * 4}}})},
        {"buffers", json::array({{{"byteLength", bin.size()},
                                  {"uri", "data:application/octet-stream;base64," + base64(bin)}}})}};
}

// Corners of an axis-aligned box; index = x + 2y + 4z.
std::vector<float> boxPositions(std::array<float, 3> lo, std::array<float, 3> hi) {
    std::vector<float> p;
    for (int i = 0; i < 8; ++i)
        for (int d = 0; d < 3; ++d) p.push_back((i >> d) & 1 ? hi[size_t(d)] : lo[size_t(d)]);
    return p;
}
const std::vector<uint32_t> kBoxIndices = {0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
                                           2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6};

class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path() /
                ("vedute_gltf_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    fs::path file(const std::string& name, const std::string& content) const {
        fs::path p = path_ / name;
        std::ofstream(p, std::ios::binary) << content;
        return p;
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

size_t countClass(const LoadedModel& m, vedute::city::EdgeClass c) {
    return size_t(std::count_if(m.mesh.edges.begin(), m.mesh.edges.end(), [&](const auto& e) { return e.cls == c; }));
}
size_t countSurface(const LoadedModel& m, vedute::city::SurfaceClass s) {
    size_t n = 0;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) n += m.mesh.vertices[m.mesh.indices[t]].surface == s;
    return n;
}

}  // namespace

TEST(GltfLoader, EveryKhronosSampleLoadsWithTheCountsOfItsJson) {
    NEED_SAMPLES(dir);
    auto files = sampleFiles(dir);
    ASSERT_GE(files.size(), 13u);
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        Expected e = expectedFromJson(gltfJson(f));
        LoadedModel m = loadGltf(f.string(), {});
        checkInvariants(m);
        uint64_t tris = m.mesh.indices.size() / 3;
        EXPECT_EQ(tris + warningCount(m, " degenerate triangles skipped"), e.triangles);
        EXPECT_GT(tris, 0u);
        EXPECT_EQ(m.mesh.buildings.size(), e.objects);
        EXPECT_EQ(warningCount(m, " point/line primitives skipped"), e.pointLinePrimitives);
    }
}

TEST(GltfLoader, BoxHasTwelveTrianglesOneObjectAndTwelveCreases) {
    NEED_SAMPLES(dir);
    for (const char* rel : {"Box/glTF/Box.gltf", "Box/glTF-Embedded/Box.gltf", "Box/glTF-Binary/Box.glb"}) {
        SCOPED_TRACE(rel);
        LoadedModel m = loadGltf((dir / rel).string(), {});
        EXPECT_EQ(m.mesh.indices.size(), 36u);
        EXPECT_EQ(m.mesh.vertices.size(), 36u);
        ASSERT_EQ(m.mesh.buildings.size(), 1u);
        EXPECT_EQ(m.objectNames[0], "Mesh");  // the node has no name; its mesh is "Mesh"
        EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Crease), 12u);
        EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Boundary), 0u);
        EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Smooth), 6u);  // one face diagonal per side
        EXPECT_EQ(countSurface(m, vedute::city::SurfaceClass::Roof), 2u);
        EXPECT_EQ(countSurface(m, vedute::city::SurfaceClass::Ground), 2u);
        EXPECT_EQ(countSurface(m, vedute::city::SurfaceClass::Wall), 8u);
        EXPECT_TRUE(m.warnings.empty()) << m.warnings[0];
        // A unit cube centred at the origin: the local origin is its bottom centre.
        EXPECT_NEAR(m.origin.x, 0.0, 1e-6);
        EXPECT_NEAR(m.origin.y, 0.0, 1e-6);
        EXPECT_NEAR(m.origin.z, -0.5, 1e-6);
        EXPECT_NEAR(m.mesh.boundsMin.z, 0.0f, 1e-6f);
        EXPECT_NEAR(m.mesh.boundsMax.z, 1.0f, 1e-6f);
    }
}

TEST(GltfLoader, VariantsLoadEqualToThePlainBox) {
    NEED_SAMPLES(dir);
    LoadedModel plain = loadGltf((dir / "Box/glTF/Box.gltf").string(), {});
    auto ref = triangleSet(plain);
    ASSERT_EQ(ref.size(), 12u);
    for (const char* rel : {"Box/glTF-Embedded/Box.gltf", "Box/glTF-Binary/Box.glb",
                            "BoxInterleaved/glTF-Binary/BoxInterleaved.glb", "BoxTextured/glTF/BoxTextured.gltf",
                            "BoxTextured/glTF-Binary/BoxTextured.glb"}) {
        SCOPED_TRACE(rel);
        LoadedModel m = loadGltf((dir / rel).string(), {});
        EXPECT_EQ(triangleSet(m), ref);
        EXPECT_EQ(m.origin, plain.origin);
    }
}

TEST(GltfLoader, PrimitiveModesTriangulatedPointsAndLinesSkipped) {
    NEED_SAMPLES(dir);
    LoadedModel m = loadGltf((dir / "MeshPrimitiveModes/glTF-Embedded/MeshPrimitiveModes.gltf").string(), {});
    // TRIANGLES (18 indices: 6), TRIANGLE_STRIP (6: 4), TRIANGLE_FAN (8: 6) are drawn.
    EXPECT_EQ(m.mesh.indices.size() / 3, 6u + 4u + 6u);
    EXPECT_EQ(m.mesh.buildings.size(), 3u);
    EXPECT_NE(std::find(m.warnings.begin(), m.warnings.end(), "4 point/line primitives skipped"), m.warnings.end());
    // The strip and fan triangles all face the same way as the plain triangles (+Z in glTF: -Y here).
    for (const auto& v : m.mesh.vertices) EXPECT_NEAR(v.normal.y, -1.0f, 1e-5f);
}

TEST(GltfLoader, SparseAccessorValuesAreSubstituted) {
    NEED_SAMPLES(dir);
    LoadedModel m = loadGltf((dir / "SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf").string(), {});
    // Dense data reaches y = 1; the sparse values lift three vertices to y = 4 (glTF Y is our Z).
    EXPECT_NEAR(m.mesh.boundsMax.z - m.mesh.boundsMin.z, 4.0f, 1e-5f);
    EXPECT_EQ(m.mesh.indices.size() / 3, 12u);
}

TEST(GltfLoader, GpuInstancingMakesOneObjectPerInstance) {
    NEED_SAMPLES(dir);
    LoadedModel m = loadGltf((dir / "SimpleInstancing/glTF-Binary/SimpleInstancing.glb").string(), {});
    EXPECT_EQ(m.mesh.buildings.size(), 125u);
    EXPECT_EQ(m.mesh.indices.size() / 3, 125u * 12u);
    EXPECT_EQ(m.objectNames[7], "node 0 #7");
    // Instances are spread over 0..10 (plus the unit boxes scaled up to 2).
    EXPECT_GT(m.mesh.boundsMax.x - m.mesh.boundsMin.x, 10.0f);
}

TEST(GltfLoader, YUpBecomesZUpUnlessZUpIsSet) {
    TempDir tmp;
    // A box 1 wide (x), 10 tall (glTF y), 2 deep (glTF z).
    auto p = tmp.file("tall.gltf", meshDoc(boxPositions({0, 0, 0}, {1, 10, 2}), kBoxIndices).dump());
    LoadedModel up = loadGltf(p.string(), {});
    checkInvariants(up);
    EXPECT_NEAR(up.mesh.boundsMax.z - up.mesh.boundsMin.z, 10.0f, 1e-5f);
    EXPECT_NEAR(up.mesh.boundsMax.y - up.mesh.boundsMin.y, 2.0f, 1e-5f);
    EXPECT_NEAR(up.origin.y, -1.0, 1e-9);  // glTF z in [0, 2] is our y in [-2, 0]
    EXPECT_EQ(countSurface(up, vedute::city::SurfaceClass::Roof), 2u);
    // Rotation keeps the faces facing outwards.
    glm::vec3 centre = (up.mesh.boundsMin + up.mesh.boundsMax) * 0.5f;
    for (size_t t = 0; t < up.mesh.indices.size(); t += 3) {
        const auto& v = up.mesh.vertices[up.mesh.indices[t]];
        EXPECT_GT(glm::dot(v.normal, v.pos - centre), 0.0f);
    }

    LoadOptions keep;
    keep.zUp = true;
    LoadedModel z = loadGltf(p.string(), keep);
    EXPECT_NEAR(z.mesh.boundsMax.z - z.mesh.boundsMin.z, 2.0f, 1e-5f);
    EXPECT_NEAR(z.mesh.boundsMax.y - z.mesh.boundsMin.y, 10.0f, 1e-5f);
    EXPECT_EQ(z.origin, glm::dvec3(0.5, 5.0, 0.0));

    // The asset can say it is Z-up.
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 10, 2}), kBoxIndices);
    doc["asset"]["extras"] = {{"upAxis", "Z"}};
    LoadedModel said = loadGltf(tmp.file("said.gltf", doc.dump()).string(), {});
    EXPECT_NEAR(said.mesh.boundsMax.z - said.mesh.boundsMin.z, 2.0f, 1e-5f);
    EXPECT_FALSE(said.warnings.empty());
    LoadOptions yUp;
    yUp.zUp = false;
    LoadedModel forced = loadGltf(tmp.file("said.gltf", doc.dump()).string(), yUp);
    EXPECT_NEAR(forced.mesh.boundsMax.z - forced.mesh.boundsMin.z, 10.0f, 1e-5f);
}

TEST(GltfLoader, UpAxisOfSamplesEndsAsZ) {
    NEED_SAMPLES(dir);
    // Y-up data: the truck's height runs along glTF y, which must become z.
    LoadedModel m = loadGltf((dir / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb").string(), {});
    LoadOptions keep;
    keep.zUp = true;
    LoadedModel k = loadGltf((dir / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb").string(), keep);
    glm::vec3 sm = m.mesh.boundsMax - m.mesh.boundsMin, sk = k.mesh.boundsMax - k.mesh.boundsMin;
    EXPECT_NEAR(sm.x, sk.x, 1e-4f);
    EXPECT_NEAR(sm.z, sk.y, 1e-4f);  // glTF y (height) -> our z
    EXPECT_NEAR(sm.y, sk.z, 1e-4f);
    EXPECT_GT(sm.x, sm.z);  // a truck: longer than tall
    // Box: the unit cube stays a unit cube standing on z = 0 either way.
    LoadedModel box = loadGltf((dir / "Box/glTF/Box.gltf").string(), keep);
    EXPECT_NEAR(box.mesh.boundsMin.z, 0.0f, 1e-6f);
    EXPECT_NEAR(box.mesh.boundsMax.z, 1.0f, 1e-6f);
}

TEST(GltfLoader, LargeCoordinatesKeepMillimetres) {
    TempDir tmp;
    const glm::dvec3 t(4.5e6, 5.1e6, 3.2e5);
    json doc = meshDoc(boxPositions({0, 0, 0}, {10.25f, 20.5f, 30.125f}), kBoxIndices);
    doc["nodes"][0]["translation"] = {t.x, t.y, t.z};
    auto p = tmp.file("far.gltf", doc.dump());

    LoadOptions keep;
    keep.zUp = true;
    LoadedModel m = loadGltf(p.string(), keep);
    checkInvariants(m);
    EXPECT_NEAR(m.origin.x, t.x + 10.25 / 2, 1e-6);
    EXPECT_NEAR(m.origin.y, t.y + 20.5 / 2, 1e-6);
    EXPECT_NEAR(m.origin.z, t.z, 1e-6);
    for (const auto& v : m.mesh.vertices) {
        EXPECT_LT(glm::length(v.pos), 100.0f);
        glm::dvec3 w = m.origin + glm::dvec3(v.pos);
        for (int d = 0; d < 3; ++d) {
            double lo = t[d], hi = t[d] + (d == 0 ? 10.25 : d == 1 ? 20.5 : 30.125);
            EXPECT_LT(std::min(std::abs(w[d] - lo), std::abs(w[d] - hi)), 1e-3) << "axis " << d;
        }
    }
    // Y-up (default): glTF (x, y, z) is our (x, -z, y).
    LoadedModel y = loadGltf(p.string(), {});
    EXPECT_NEAR(y.origin.x, t.x + 10.25 / 2, 1e-6);
    EXPECT_NEAR(y.origin.y, -(t.z + 30.125 / 2), 1e-6);
    EXPECT_NEAR(y.origin.z, t.y, 1e-6);
    for (const auto& v : y.mesh.vertices) EXPECT_LT(glm::length(v.pos), 100.0f);
}

TEST(GltfLoader, CesiumRtcCentreIsAddedInTheZUpFrame) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {2, 4, 6}), kBoxIndices);
    doc["extensions"] = {{"CESIUM_RTC", {{"center", {3.9e6, 3.0e5, 5.0e6}}}}};
    doc["extensionsUsed"] = {"CESIUM_RTC"};
    doc["extensionsRequired"] = {"CESIUM_RTC"};
    LoadedModel m = loadGltf(tmp.file("rtc.gltf", doc.dump()).string(), {});
    EXPECT_NEAR(m.origin.x, 3.9e6 + 1.0, 1e-6);
    EXPECT_NEAR(m.origin.y, 3.0e5 - 3.0, 1e-6);  // glTF z in [0, 6] -> y in [-6, 0]
    EXPECT_NEAR(m.origin.z, 5.0e6, 1e-6);
}

TEST(GltfLoader, QuantizedPositionsAndSmallIndexTypes) {
    TempDir tmp;
    // The box corners as normalized unsigned shorts (stride 8, KHR_mesh_quantization
    // style) scaled by the node, and as plain signed bytes; indices as u8 and u16.
    std::string bin;
    auto put16 = [&](uint16_t v) { bin.append(reinterpret_cast<const char*>(&v), 2); };
    for (int i = 0; i < 8; ++i) {
        for (int d = 0; d < 3; ++d) put16((i >> d) & 1 ? 65535 : 0);
        put16(0);  // padding to the 4-byte aligned stride
    }
    const size_t bytePos = bin.size();
    for (int i = 0; i < 8; ++i) {
        for (int d = 0; d < 3; ++d) bin += char((i >> d) & 1 ? 3 : -2);
        bin += char(0);
    }
    const size_t u8Idx = bin.size();
    for (uint32_t k : kBoxIndices) bin += char(k);
    while (bin.size() % 4) bin += char(0);
    const size_t u16Idx = bin.size();
    for (uint32_t k : kBoxIndices) put16(uint16_t(k));
    json doc = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_mesh_quantization"}},
        {"extensionsRequired", {"KHR_mesh_quantization"}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0, 1}}}})},
        {"nodes", json::array({{{"mesh", 0}, {"scale", {4.0, 2.0, 1.0}}, {"name", "shorts"}},
                               {{"mesh", 1}, {"translation", {10.0, 0.0, 0.0}}, {"name", "bytes"}}})},
        {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"indices", 2}}})}},
                                {{"primitives", json::array({{{"attributes", {{"POSITION", 1}}}, {"indices", 3}}})}}})},
        {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5123}, {"normalized", true}, {"count", 8}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}},
                                   {{"bufferView", 1}, {"componentType", 5120}, {"count", 8}, {"type", "VEC3"}, {"min", {-2, -2, -2}}, {"max", {3, 3, 3}}},
                                   {{"bufferView", 2}, {"componentType", 5121}, {"count", 36}, {"type", "SCALAR"}},
                                   {{"bufferView", 3}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", bytePos}, {"byteStride", 8}},
                                     {{"buffer", 0}, {"byteOffset", bytePos}, {"byteLength", u8Idx - bytePos}, {"byteStride", 4}},
                                     {{"buffer", 0}, {"byteOffset", u8Idx}, {"byteLength", 36}},
                                     {{"buffer", 0}, {"byteOffset", u16Idx}, {"byteLength", 72}}})},
        {"buffers", json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}})}};
    LoadOptions keep;
    keep.zUp = true;
    LoadedModel m = loadGltf(tmp.file("quantized.gltf", doc.dump()).string(), keep);
    checkInvariants(m);
    ASSERT_EQ(m.objectNames, (std::vector<std::string>{"shorts", "bytes"}));
    auto objectBounds = [&](size_t b) {
        glm::dvec3 lo(1e30), hi(-1e30);
        const auto& r = m.mesh.buildings[b];
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
            glm::dvec3 p = m.origin + glm::dvec3(m.mesh.vertices[m.mesh.indices[k]].pos);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        return std::make_pair(lo, hi);
    };
    auto [lo0, hi0] = objectBounds(0);
    EXPECT_NEAR(glm::length(lo0 - glm::dvec3(0, 0, 0)), 0.0, 1e-5);
    EXPECT_NEAR(glm::length(hi0 - glm::dvec3(4, 2, 1)), 0.0, 1e-5);
    auto [lo1, hi1] = objectBounds(1);
    EXPECT_NEAR(glm::length(lo1 - glm::dvec3(8, -2, -2)), 0.0, 1e-5);
    EXPECT_NEAR(glm::length(hi1 - glm::dvec3(13, 3, 3)), 0.0, 1e-5);
    EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Crease), 24u);

    // Sparse values over the box, then over an accessor without a buffer view
    // (zeros): corners 6 and 7 lifted to z = 5.
    json sparse = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    std::string sbin;
    const uint32_t which[2] = {6, 7};
    const float lifted[6] = {0.0f, 1.0f, 5.0f, 1.0f, 1.0f, 5.0f};
    sbin.append(reinterpret_cast<const char*>(which), 8);
    sbin.append(reinterpret_cast<const char*>(lifted), 24);
    sparse["buffers"].push_back({{"byteLength", sbin.size()}, {"uri", "data:application/octet-stream;base64," + base64(sbin)}});
    sparse["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 8}});
    sparse["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 8}, {"byteLength", 24}});
    sparse["accessors"][0]["sparse"] = {{"count", 2}, {"indices", {{"bufferView", 2}, {"componentType", 5125}}}, {"values", {{"bufferView", 3}}}};
    LoadedModel sp = loadGltf(tmp.file("sparse.gltf", sparse.dump()).string(), keep);
    EXPECT_NEAR(sp.mesh.boundsMax.z - sp.mesh.boundsMin.z, 5.0f, 1e-5f);
    EXPECT_EQ(sp.mesh.indices.size(), 36u);
    sparse["accessors"][0].erase("bufferView");
    LoadedModel sz = loadGltf(tmp.file("sparse0.gltf", sparse.dump()).string(), keep);
    // Corners 0..5 all at the origin: only triangles (4, 7, 6) and (2, 6, 7) keep an area.
    EXPECT_EQ(sz.mesh.indices.size(), 6u);
    EXPECT_EQ(warningCount(sz, " degenerate triangles skipped"), 10u);
    EXPECT_NEAR(sz.mesh.boundsMax.z - sz.mesh.boundsMin.z, 5.0f, 1e-5f);
}

TEST(GltfLoader, NegativeScaleKeepsFacesOutward) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 2, 3}), kBoxIndices);
    doc["nodes"][0]["scale"] = {-1.0, 1.0, 1.0};
    LoadedModel m = loadGltf(tmp.file("mirror.gltf", doc.dump()).string(), {});
    checkInvariants(m);
    glm::vec3 centre = (m.mesh.boundsMin + m.mesh.boundsMax) * 0.5f;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) {
        const auto& v = m.mesh.vertices[m.mesh.indices[t]];
        EXPECT_GT(glm::dot(v.normal, v.pos - centre), 0.0f) << "triangle " << t / 3;
    }
}

TEST(GltfLoader, NodeHierarchyTransformsAccumulate) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    // root (translate x 100) -> child (rotate 90 degrees about glTF y, matrix) -> mesh node (scale 2)
    doc["nodes"] = json::array({{{"translation", {100.0, 0.0, 0.0}}, {"children", {1}}, {"name", "root"}},
                                {{"matrix", {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1}}, {"children", {2}}},
                                {{"scale", {2.0, 2.0, 2.0}}, {"mesh", 0}, {"name", "leaf"}}});
    LoadOptions keep;
    keep.zUp = true;
    LoadedModel m = loadGltf(tmp.file("tree.gltf", doc.dump()).string(), keep);
    ASSERT_EQ(m.objectNames, std::vector<std::string>{"leaf"});
    // Box [0,2]^3 rotated about y (x -> -z, z -> x): x in [0, 2], z in [-2, 0]; then x + 100.
    glm::dvec3 lo = m.origin + glm::dvec3(m.mesh.boundsMin), hi = m.origin + glm::dvec3(m.mesh.boundsMax);
    EXPECT_NEAR(lo.x, 100.0, 1e-5);
    EXPECT_NEAR(hi.x, 102.0, 1e-5);
    EXPECT_NEAR(lo.y, 0.0, 1e-5);
    EXPECT_NEAR(hi.y, 2.0, 1e-5);
    EXPECT_NEAR(lo.z, -2.0, 1e-5);
    EXPECT_NEAR(hi.z, 0.0, 1e-5);
}

TEST(GltfLoader, SharedPositionAccessorAndFeatureSplitCityTiles) {
    auto data = vedute::test::testDataDir();
    if (!data) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    fs::path delft = fs::path(*data) / "city-gltf-cityjson2gltf/delft/delft.gltf";
    fs::path sibbe = fs::path(*data) / "city-gltf-3dbag-sibbe/content/1_1_0.glb";
    if (!fs::exists(delft) || !fs::exists(sibbe)) GTEST_SKIP() << "city glTF data not found";

    // Delft: 570 nodes sharing one POSITION accessor, Z-up (known generator), RD coordinates.
    Expected e = expectedFromJson(gltfJson(delft));
    LoadedModel d = loadGltf(delft.string(), {});
    checkInvariants(d);
    EXPECT_EQ(d.mesh.indices.size() / 3 + warningCount(d, " degenerate triangles skipped"), e.triangles);
    EXPECT_LE(d.mesh.buildings.size(), 570u);
    EXPECT_GT(d.mesh.buildings.size(), 560u);
    EXPECT_NEAR(d.origin.x, (84616.468 + 85140.839) / 2, 0.05);
    EXPECT_NEAR(d.origin.y, (447422.999 + 447750.636) / 2, 0.05);
    EXPECT_NEAR(d.origin.z, -0.47, 0.01);
    EXPECT_NEAR(d.mesh.boundsMax.z, 13.8 + 0.47, 0.01);

    // 3D BAG tile: one mesh, 23 buildings told apart by EXT_mesh_features, named by identificatie.
    LoadedModel s = loadGltf(sibbe.string(), {});
    checkInvariants(s);
    EXPECT_EQ(s.mesh.buildings.size(), 23u);
    EXPECT_EQ(s.mesh.indices.size() / 3 + warningCount(s, " degenerate triangles skipped"), 1903u);
    for (const auto& n : s.objectNames) EXPECT_EQ(n.rfind("NL.IMBAG.Pand.", 0), 0u) << n;
    // The node's Z-up -> Y-up matrix and our Y-up -> Z-up conversion cancel: the
    // positions are the tile's own, which are not levelled (the tileset's
    // transform does that): the accessor's z runs from -945 to 43.
    EXPECT_NEAR(s.mesh.boundsMax.z - s.mesh.boundsMin.z, 43.126 + 945.120, 0.01);
}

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
