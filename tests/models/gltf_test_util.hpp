// Helpers shared by the glTF loader tests: sample files, expected counts
// from the JSON, invariants, and hand-made glTF documents.
#pragma once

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

namespace gltf_test {

namespace fs = std::filesystem;
using nlohmann::json;
using vedute::models::LoadedModel;
using vedute::models::LoadOptions;
using vedute::models::loadGltf;

inline std::optional<fs::path> samples() {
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

inline std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The JSON of a .gltf, or the JSON chunk of a .glb.
inline json gltfJson(const fs::path& p) {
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
inline Expected expectedFromJson(const json& j) {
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

inline uint64_t warningCount(const LoadedModel& m, const std::string& suffix) {
    for (const auto& w : m.warnings)
        if (w.size() > suffix.size() && w.compare(w.size() - suffix.size(), suffix.size(), suffix) == 0)
            return std::stoull(w);
    return 0;
}

// Structural invariants every loaded model must satisfy.
inline void checkInvariants(const LoadedModel& m) {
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

inline std::vector<fs::path> sampleFiles(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        auto ext = e.path().extension();
        if (ext == ".gltf" || ext == ".glb") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Triangles as sorted lists of rounded corner positions (order-independent).
inline std::multiset<std::array<long, 9>> triangleSet(const LoadedModel& m) {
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
inline std::string base64(const std::string& in) {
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

inline json meshDoc(const std::vector<float>& pos, const std::vector<uint32_t>& idx) {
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
inline std::vector<float> boxPositions(std::array<float, 3> lo, std::array<float, 3> hi) {
    std::vector<float> p;
    for (int i = 0; i < 8; ++i)
        for (int d = 0; d < 3; ++d) p.push_back((i >> d) & 1 ? hi[size_t(d)] : lo[size_t(d)]);
    return p;
}
inline const std::vector<uint32_t> kBoxIndices = {0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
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

// Loading `bytes`, written to `dir` as `name`, fails with one line that
// starts with the file's path and contains `what`.
inline void expectLoadError(const TempDir& dir, const std::string& name, const std::string& bytes,
                            const std::string& what, const std::string& label) {
    SCOPED_TRACE(label);
    const fs::path f = dir.file(name, bytes);
    try {
        vedute::models::loadModel(f.string());
        ADD_FAILURE() << "loaded, expected an error containing: " << what;
    } catch (const vedute::Error& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(f.string() + ": ", 0), 0u) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
}

inline size_t countClass(const LoadedModel& m, vedute::city::EdgeClass c) {
    return size_t(std::count_if(m.mesh.edges.begin(), m.mesh.edges.end(), [&](const auto& e) { return e.cls == c; }));
}
inline size_t countSurface(const LoadedModel& m, vedute::city::SurfaceClass s) {
    size_t n = 0;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) n += m.mesh.vertices[m.mesh.indices[t]].surface == s;
    return n;
}

}  // namespace gltf_test
