// CityJSON geometry instances: each template triangulated once and placed
// by transforms (cityjson_template), the faces of each instance classed by
// where it puts them, and a document's instances counted against the
// triangle budget before any is built.
#include "core/error.hpp"
#include "models/model.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace fs = std::filesystem;
using vedute::city::SurfaceClass;
using vedute::models::LoadedModel;
using vedute::models::loadCityJson;
using vedute::test::errorOf;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
    return vedute::test::writeTestFile("vedute_cj_instances_", name, text);
}

// A CityJSON 2.0 document around CityObjects, vertices and geometry-templates (JSON text).
std::string doc(const std::string& objects, const std::string& vertices, const std::string& templates) {
    return R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},)" + templates +
           R"(,"CityObjects":)" + objects + R"(,"vertices":)" + vertices + "}";
}

}  // namespace

// Each instance's faces get the normal and class of where it puts them: a
// cube template without semantics turned a quarter about x has its former
// walls as roof and ground; one flattened to z = 0 keeps its top and
// bottom and counts its four walls as degenerate.
TEST(CityJson, InstancedFacesFollowTheirTransform) {
    const std::string tpl = R"("geometry-templates":{"templates":[{"type":"MultiSurface","lod":"2",
        "boundaries":[[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]}],
        "vertices-templates":[[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0,0,1],[1,0,1],[1,1,1],[0,1,1]]})";
    const std::string objects = R"({
        "turned":{"type":"Building","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[0],
             "transformationMatrix":[1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1]}]},
        "flat":{"type":"Building","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[1],
             "transformationMatrix":[1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]}]}})";
    const LoadedModel m = loadCityJson(writeTemp("turned.json", doc(objects, "[[0,0,10],[5,0,0]]", tpl)), {});
    ASSERT_EQ(m.mesh.buildings.size(), 2u);
    auto classes = [&](uint32_t o) {
        std::map<SurfaceClass, int> n;
        const auto& r = m.mesh.buildings[o];
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; k += 3) {
            const auto& v = m.mesh.vertices[m.mesh.indices[k]];
            ++n[v.surface];
            if (v.surface == SurfaceClass::Roof) {
                EXPECT_GT(v.normal.z, 0.99f) << "object " << o;
            } else if (v.surface == SurfaceClass::Ground) {
                EXPECT_LT(v.normal.z, -0.99f) << "object " << o;
            }
        }
        return n;
    };
    // Turned: the faces y = 0 and y = 1 now face down and up.
    const auto turned = classes(0);
    EXPECT_EQ(turned.at(SurfaceClass::Roof), 2);
    EXPECT_EQ(turned.at(SurfaceClass::Ground), 2);
    EXPECT_EQ(turned.at(SurfaceClass::Wall), 8);
    EXPECT_EQ(m.mesh.buildings[1].indexCount, 4u * 3u);  // top and bottom only
    bool warned = false;
    for (const auto& w : m.warnings) warned = warned || w.find("4 degenerate polygons skipped") != std::string::npos;
    EXPECT_TRUE(warned);
}

// Instances spread over many objects are counted together before any is
// built: 1001 objects placing a 1000-triangle template ask for 1,001,000
// triangles from a file of about 110 KB (budget: 1,000,000).
TEST(CityJson, TemplateInstancesAreCountedBeforeTheyAreBuilt) {
    std::string boundaries;  // the same triangle 1000 times: 10 bytes a triangle
    for (int i = 0; i < 1000; ++i) boundaries += (i ? "," : "") + std::string("[[0,1,2]]");
    const std::string tpl = R"("geometry-templates":{"templates":[{"type":"MultiSurface","lod":"1","boundaries":[)" +
                            boundaries + R"(]}],"vertices-templates":[[0,0,0],[1,0,0],[0,1,0]]})";
    std::string objects = "{";
    for (int o = 0; o < 1001; ++o)
        objects += (o ? "," : "") + std::string("\"o") + std::to_string(o) +
                   R"(":{"type":"CityFurniture","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[0]}]})";
    objects += "}";
    const std::string path = writeTemp("instances.json", doc(objects, "[[0,0,0]]", tpl));
    const std::string err = errorOf([&] { loadCityJson(path, {}); });
    EXPECT_NE(err.find(path + ": geometry instances would make 1001000 triangles, more than 1000000"), std::string::npos)
        << err;
}
