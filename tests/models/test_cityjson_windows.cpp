// CityJSON "Window" and "Door" semantic surfaces keep their classes (drawn
// in the palette's window and door rows), and an object with windows of its
// own gets no procedural windows (OBJECT_FLAG_OWN_WINDOWS).
#include "models/cityjson_semantics.hpp"
#include "models/model.hpp"
#include "render/object_buffer.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;
using vedute::city::SurfaceClass;
using vedute::models::LoadedModel;
using vedute::models::loadCityJson;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
    return vedute::test::writeTestFile("vedute_cj_windows_", name, text);
}

// A wall (0..10 x, y = 0, 0..6 z) with a window and a door set in front of
// it, a flat roof, and a second building without windows.
std::string facadeDocument() {
    return R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},
      "CityObjects":{
        "facade":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"3",
          "boundaries":[[[0,1,2,3]], [[4,5,6,7]], [[8,9,10,11]], [[3,2,12,13]]],
          "semantics":{"surfaces":[{"type":"WallSurface"},{"type":"Window"},{"type":"Door"},{"type":"RoofSurface"}],
                       "values":[0,1,2,3]}}]},
        "plain":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"2",
          "boundaries":[[[14,15,16,17]]],
          "semantics":{"surfaces":[{"type":"WallSurface"}],"values":[0]}}]}},
      "vertices":[[0,0,0],[10,0,0],[10,0,6],[0,0,6],
                  [2,-0.1,3],[4,-0.1,3],[4,-0.1,5],[2,-0.1,5],
                  [6,-0.1,0],[8,-0.1,0],[8,-0.1,2.5],[6,-0.1,2.5],
                  [10,5,6],[0,5,6],
                  [20,0,0],[30,0,0],[30,0,6],[20,0,6]]})";
}

std::map<std::string, std::set<SurfaceClass>> classesByObject(const LoadedModel& m) {
    std::map<std::string, std::set<SurfaceClass>> out;
    for (size_t o = 0; o < m.mesh.buildings.size(); ++o) {
        const auto& r = m.mesh.buildings[o];
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k)
            out[m.objectNames[o]].insert(m.mesh.vertices[m.mesh.indices[k]].surface);
    }
    return out;
}

}  // namespace

TEST(CityJsonWindows, WindowAndDoorSurfacesGetTheirClasses) {
    const LoadedModel m = loadCityJson(writeTemp("facade.city.json", facadeDocument()), {});
    auto classes = classesByObject(m);
    EXPECT_EQ(classes["facade"],
              (std::set<SurfaceClass>{SurfaceClass::Wall, SurfaceClass::Window, SurfaceClass::Door, SurfaceClass::Roof}));
    EXPECT_EQ(classes["plain"], std::set<SurfaceClass>{SurfaceClass::Wall});
    // The object with windows of its own is flagged; the other is not.
    const auto records = vedute::render::objectRecords(m.mesh);
    ASSERT_EQ(records.size(), 2u);
    for (size_t o = 0; o < records.size(); ++o) {
        const bool own = (records[o].flags & OBJECT_FLAG_OWN_WINDOWS) != 0u;
        EXPECT_EQ(own, m.objectNames[o] == "facade") << m.objectNames[o];
    }
}

TEST(CityJsonWindows, CorpusSemanticTypesMapWindowAndDoor) {
    auto dir = vedute::test::testDataDir();
    if (!dir) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const fs::path file = fs::path(*dir) / "cityjson-edge-cases/cityjson-corpus/conformance/v2_0/semantic_all_types/"
                                           "semantic_all_types.city.json";
    ASSERT_TRUE(fs::exists(file)) << file;
    std::ifstream in(file);
    const auto doc = vedute::models::cityjson::Json::parse(in);
    const auto& sem = doc["CityObjects"]["fixture"]["geometry"][0]["semantics"];
    const auto& surfaces = sem["surfaces"];
    std::map<std::string, std::optional<SurfaceClass>> got;
    for (size_t i = 0; i < sem["values"].size(); ++i) {
        const auto* v = vedute::models::cityjson::element(&sem["values"], i);
        if (v) got[surfaces[v->get<size_t>()]["type"].get<std::string>()] = vedute::models::cityjson::semantic(v, &surfaces);
    }
    ASSERT_EQ(got.size(), 18u);  // every type of the fixture once; the last polygon has none
    EXPECT_EQ(got["Window"], SurfaceClass::Window);
    EXPECT_EQ(got["Door"], SurfaceClass::Door);
    EXPECT_EQ(got["WallSurface"], SurfaceClass::Wall);
    EXPECT_EQ(got["RoofSurface"], SurfaceClass::Roof);
    EXPECT_EQ(got["GroundSurface"], SurfaceClass::Ground);
    EXPECT_EQ(got["ClosureSurface"], std::nullopt);
}
