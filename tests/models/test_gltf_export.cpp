// glTF export: a synthetic city written as .glb and .gltf loads back equal.
#include "models/gltf_export.hpp"
#include "models/model.hpp"

#include "city/generator.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path() / ("vedute_gltfx_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

json jsonOf(const fs::path& p) {
    std::string s = readAll(p);
    if (p.extension() == ".glb") {
        EXPECT_EQ(s.compare(0, 4, "glTF"), 0);
        uint32_t version, length, jsonLen, type;
        std::memcpy(&version, s.data() + 4, 4);
        std::memcpy(&length, s.data() + 8, 4);
        std::memcpy(&jsonLen, s.data() + 12, 4);
        std::memcpy(&type, s.data() + 16, 4);
        EXPECT_EQ(version, 2u);
        EXPECT_EQ(length, s.size());
        EXPECT_EQ(type, 0x4E4F534Au);
        EXPECT_EQ(jsonLen % 4, 0u);
        s = s.substr(20, jsonLen);
    }
    return json::parse(s);
}

const vedute::city::CityMesh& smallCity() {
    static const vedute::city::CityMesh mesh = [] {
        vedute::city::GeneratorConfig cfg;
        cfg.buildings = 50;
        return vedute::city::meshCity(vedute::city::generateCity(cfg));
    }();
    return mesh;
}

}  // namespace

TEST(GltfExport, RoundTripGlbAndGltf) {
    TempDir tmp;
    const auto& mesh = smallCity();
    // The mesher appends a group of trees per patch with trees, then the
    // generalized patch prisms, after the buildings; the prisms are not exported.
    size_t exported = 0, buildings = 0, treeGroups = 0;
    for (const auto& b : mesh.buildings) {
        exported += !b.generalized;
        buildings += !b.generalized && !b.trees;
        treeGroups += b.trees;
    }
    ASSERT_EQ(buildings, 50u);
    ASSERT_GT(treeGroups, 0u);
    ASSERT_EQ(exported, buildings + treeGroups);
    for (size_t i = 0; i < exported; ++i) ASSERT_FALSE(mesh.buildings[i].generalized);
    ASSERT_GT(mesh.groundIndexCount, 0u);
    uint64_t exportedIndices = mesh.groundIndexCount;
    for (size_t i = 0; i < exported; ++i) exportedIndices += mesh.buildings[i].indexCount;
    // Bounds of what is exported (the prisms lie inside them anyway).
    glm::vec3 lo(1e30f), hi(-1e30f);
    auto grow = [&](uint32_t first, uint32_t count) {
        for (uint32_t k = first; k < first + count; ++k) {
            lo = glm::min(lo, mesh.vertices[mesh.indices[k]].pos);
            hi = glm::max(hi, mesh.vertices[mesh.indices[k]].pos);
        }
    };
    grow(mesh.groundFirstIndex, mesh.groundIndexCount);
    for (size_t i = 0; i < exported; ++i) grow(mesh.buildings[i].firstIndex, mesh.buildings[i].indexCount);
    const glm::dvec3 origin(155000.25, 463000.5, 2.0);  // RD-like: too big for float
    std::vector<std::string> names;
    for (size_t i = 0; i < exported; ++i) names.push_back("house-" + std::to_string(i));

    for (const char* file : {"city.glb", "city.gltf"}) {
        SCOPED_TRACE(file);
        fs::path p = tmp.path() / file;
        vedute::models::writeGltf(p.string(), mesh, origin, names);
        ASSERT_TRUE(fs::exists(p));

        // Valid JSON; POSITION accessors carry min/max; the origin sits in the root node.
        json j = jsonOf(p);
        EXPECT_EQ(j["asset"]["version"], "2.0");
        ASSERT_EQ(j["nodes"].size(), exported + 2);  // root + buildings and trees + ground
        EXPECT_EQ(j["nodes"][0]["translation"], json({origin.x, origin.z, -origin.y}));
        size_t positions = 0;
        for (const auto& m : j["meshes"]) {
            const auto& a = j["accessors"][m["primitives"][0]["attributes"]["POSITION"].get<size_t>()];
            EXPECT_TRUE(a.contains("min") && a.contains("max"));
            EXPECT_EQ(a["min"].size(), 3u);
            ++positions;
        }
        EXPECT_EQ(positions, exported + 1);
        if (p.extension() == ".gltf") {
            EXPECT_EQ(j["buffers"][0]["uri"], "city.bin");
            EXPECT_EQ(fs::file_size(tmp.path() / "city.bin"), j["buffers"][0]["byteLength"].get<uint64_t>());
        }

        vedute::models::LoadedModel m = vedute::models::loadGltf(p.string(), {});
        EXPECT_EQ(m.mesh.indices.size(), exportedIndices);  // same triangles, none degenerate
        ASSERT_EQ(m.mesh.buildings.size(), exported + 1);
        for (size_t i = 0; i < exported; ++i) {
            EXPECT_EQ(m.mesh.buildings[i].indexCount, mesh.buildings[i].indexCount);
            EXPECT_EQ(m.objectNames[i], names[i]);
            EXPECT_EQ(m.mesh.buildings[i].trees, mesh.buildings[i].trees) << "a group of trees comes back as one";
        }
        EXPECT_EQ(m.mesh.buildings.back().indexCount, mesh.groundIndexCount);
        EXPECT_EQ(m.objectNames.back(), "ground");
        for (int d = 0; d < 3; ++d) {
            EXPECT_NEAR(m.origin[d] + m.mesh.boundsMin[d], origin[d] + lo[d], 1e-3) << "axis " << d;
            EXPECT_NEAR(m.origin[d] + m.mesh.boundsMax[d], origin[d] + hi[d], 1e-3) << "axis " << d;
        }
        // Faces keep their orientation: the first building's normals match.
        const auto& r = mesh.buildings[0];
        for (uint32_t k = 0; k < r.indexCount; k += 3) {
            glm::vec3 a = mesh.vertices[mesh.indices[r.firstIndex + k]].normal;
            glm::vec3 b = m.mesh.vertices[m.mesh.indices[m.mesh.buildings[0].firstIndex + k]].normal;
            EXPECT_GT(glm::dot(a, b), 0.999f);
        }
        // Surface classes and landmark flags come back as written (_VEDUTE_SURFACE), not guessed from normals.
        size_t wrong = 0, landmarks = 0;
        auto sameSurfaces = [&](uint32_t first, uint32_t count, uint32_t backFirst) {
            for (uint32_t k = 0; k < count; ++k) {
                const auto& a = mesh.vertices[mesh.indices[first + k]];
                const auto& b = m.mesh.vertices[m.mesh.indices[backFirst + k]];
                wrong += a.surface != b.surface || a.landmark != b.landmark;
                landmarks += b.landmark;
            }
        };
        for (size_t i = 0; i < exported; ++i)
            sameSurfaces(mesh.buildings[i].firstIndex, mesh.buildings[i].indexCount, m.mesh.buildings[i].firstIndex);
        sameSurfaces(mesh.groundFirstIndex, mesh.groundIndexCount, m.mesh.buildings.back().firstIndex);
        EXPECT_EQ(wrong, 0u);
        EXPECT_GT(landmarks, 0u) << "the city has a landmark";
    }
    // Nothing temporary left behind.
    for (const auto& e : fs::directory_iterator(tmp.path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(GltfExport, DefaultNamesAndZeroOrigin) {
    TempDir tmp;
    fs::path p = tmp.path() / "plain.glb";
    vedute::models::writeGltf(p.string(), smallCity(), glm::dvec3(0.0));
    json j = jsonOf(p);
    EXPECT_FALSE(j["nodes"][0].contains("translation"));
    EXPECT_EQ(j["nodes"][1]["name"], "building 0");
    vedute::models::LoadedModel m = vedute::models::loadGltf(p.string(), {});
    EXPECT_EQ(m.objectNames[3], "building 3");
    EXPECT_EQ(j["nodes"][1 + 50]["name"], "trees 50");  // the first patch's trees follow the 50 buildings
    EXPECT_EQ(m.objectNames[50], "trees 50");
}

TEST(GltfExport, UnwritablePathIsAnOutputError) {
    TempDir tmp;
    for (const std::string& p : {(tmp.path() / "no/such/dir/x.glb").string(), (tmp.path() / "no/such/dir/x.gltf").string(),
                                 tmp.path().string() + "/"}) {
        SCOPED_TRACE(p);
        try {
            vedute::models::writeGltf(p, smallCity(), glm::dvec3(0.0));
            ADD_FAILURE() << "no error";
        } catch (const vedute::Error& e) {
            EXPECT_EQ(e.exitCode(), vedute::kExitOutput);
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
        }
    }
    try {
        vedute::models::writeGltf((tmp.path() / "city.obj").string(), smallCity(), glm::dvec3(0.0));
        ADD_FAILURE() << "no error";
    } catch (const vedute::Error& e) {
        EXPECT_EQ(e.exitCode(), vedute::kExitOutput);
        EXPECT_NE(std::string(e.what()).find(".glb or .gltf"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(tmp.path()));
}
