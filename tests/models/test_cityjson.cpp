#include "core/error.hpp"
#include "models/model.hpp"
#include "test_support.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;
using vedute::models::LoadedModel;
using vedute::models::LoadOptions;
using vedute::models::loadCityJson;
using vedute::city::EdgeClass;
using vedute::city::SurfaceClass;

namespace {

#define REQUIRE_DATA(rel) VEDUTE_REQUIRE_DATA(rel)

std::string writeTemp(const std::string& name, const std::string& text) {
    return vedute::test::writeTestFile("vedute_cj_", name, text);
}

size_t triangleCount(const LoadedModel& m) { return m.mesh.indices.size() / 3; }

std::map<EdgeClass, int> edgeClasses(const LoadedModel& m) {
    std::map<EdgeClass, int> c;
    for (const auto& e : m.mesh.edges) ++c[e.cls];
    return c;
}

std::set<SurfaceClass> surfaceClasses(const LoadedModel& m) {
    std::set<SurfaceClass> s;
    for (const auto& v : m.mesh.vertices) s.insert(v.surface);
    return s;
}

// Welded by exact position: every undirected edge used by exactly two triangles.
bool closedMesh(const vedute::city::CityMesh& mesh, uint32_t first, uint32_t count) {
    std::map<std::tuple<float, float, float>, uint32_t> ids;
    auto id = [&](uint32_t v) {
        const glm::vec3 p = mesh.vertices[v].pos;
        return ids.try_emplace({p.x, p.y, p.z}, static_cast<uint32_t>(ids.size())).first->second;
    };
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (uint32_t k = first; k + 2 < first + count; k += 3)
        for (int e = 0; e < 3; ++e) {
            uint32_t a = id(mesh.indices[k + e]), b = id(mesh.indices[k + (e + 1) % 3]);
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    for (const auto& [edge, n] : uses)
        if (n != 2) return false;
    return !uses.empty();
}

using vedute::test::errorOf;

// A CityJSON 2.0 document around CityObjects and vertices (JSON text).
std::string doc(const std::string& objects, const std::string& vertices, const std::string& extra = {}) {
    return R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},)" +
           (extra.empty() ? std::string() : extra + ",") + R"("CityObjects":)" + objects + R"(,"vertices":)" +
           vertices + "}";
}

const char* kTriangleObject =
    R"({"t":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"1","boundaries":[[[0,1,2]]]}]}})";

}  // namespace

TEST(CityJson, CjioCubeIsAClosedUnitCube) {
    REQUIRE_DATA("cityjson-cjio-testdata/cube.json");
    const LoadedModel m = loadCityJson(file, {});
    EXPECT_EQ(m.format, "CityJSON");
    ASSERT_EQ(m.mesh.buildings.size(), 1u);
    ASSERT_EQ(m.objectNames.size(), 1u);
    EXPECT_EQ(m.objectNames[0], "id-1");
    EXPECT_EQ(triangleCount(m), 12u);
    // The file's geographicalExtent is [0 0 0 1 1 1] (1000 x 0.001).
    const glm::vec3 size = m.mesh.boundsMax - m.mesh.boundsMin;
    EXPECT_NEAR(size.x, 1.0f, 1e-6f);
    EXPECT_NEAR(size.y, 1.0f, 1e-6f);
    EXPECT_NEAR(size.z, 1.0f, 1e-6f);
    EXPECT_NEAR(m.origin.x, 0.5, 1e-9);
    EXPECT_NEAR(m.origin.y, 0.5, 1e-9);
    EXPECT_NEAR(m.origin.z, 0.0, 1e-9);
    EXPECT_TRUE(closedMesh(m.mesh, 0, static_cast<uint32_t>(m.mesh.indices.size())));
    // Outward faces: the triangle winding and the stored normal agree and point away from the centre.
    const glm::vec3 centre = 0.5f * (m.mesh.boundsMin + m.mesh.boundsMax);
    for (size_t k = 0; k < m.mesh.indices.size(); k += 3) {
        const auto& a = m.mesh.vertices[m.mesh.indices[k]];
        const auto& b = m.mesh.vertices[m.mesh.indices[k + 1]];
        const auto& c = m.mesh.vertices[m.mesh.indices[k + 2]];
        const glm::vec3 n = glm::normalize(glm::cross(b.pos - a.pos, c.pos - a.pos));
        EXPECT_GT(glm::dot(n, a.normal), 0.99f);
        EXPECT_GT(glm::dot(n, (a.pos + b.pos + c.pos) / 3.0f - centre), 0.0f);
    }
    // 12 cube edges; no semantics, so classes from the guessed faces.
    EXPECT_EQ(m.mesh.edges.size() - static_cast<size_t>(edgeClasses(m)[EdgeClass::Smooth]), 12u);
    auto cls = edgeClasses(m);
    EXPECT_EQ(cls[EdgeClass::GroundOutline], 4);
    EXPECT_EQ(cls[EdgeClass::VerticalCorner], 4);
    EXPECT_EQ(cls[EdgeClass::RoofOutline], 4);
    EXPECT_EQ(cls[EdgeClass::Boundary], 0);
    EXPECT_EQ(surfaceClasses(m), (std::set<SurfaceClass>{SurfaceClass::Wall, SurfaceClass::Roof, SurfaceClass::Ground}));
    EXPECT_TRUE(m.warnings.empty());
}

TEST(CityJson, MinimalFileHasNothingToDraw) {
    REQUIRE_DATA("cityjson-cjio-testdata/minimal.json");
    const std::string err = errorOf([&] { loadCityJson(file, {}); });
    EXPECT_NE(err.find("minimal.json"), std::string::npos) << err;
    EXPECT_NE(err.find("no surfaces"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos);
}

TEST(CityJson, DelftLoadsEveryObjectWithGeometry) {
    REQUIRE_DATA("cityjson-cjio-testdata/delft.json");
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    size_t withGeometry = 0, buildings = 0;
    for (const auto& [id, o] : j["CityObjects"].items()) {
        if (o.contains("geometry") && !o["geometry"].empty()) ++withGeometry;
        if (o["type"] == "Building") ++buildings;
    }
    const LoadedModel m = loadCityJson(file, {});
    EXPECT_EQ(m.mesh.buildings.size(), withGeometry);
    EXPECT_EQ(m.objectNames.size(), withGeometry);
    EXPECT_GT(buildings, 0u);
    // Building faces: walls, roofs and grounds (guessed: the file has no semantics).
    std::set<SurfaceClass> classes;
    for (const auto& v : m.mesh.vertices) classes.insert(v.surface);
    EXPECT_TRUE(classes.count(SurfaceClass::Wall));
    EXPECT_TRUE(classes.count(SurfaceClass::Roof));
    EXPECT_TRUE(classes.count(SurfaceClass::Ground));
    EXPECT_TRUE(classes.count(SurfaceClass::Street));  // roads
    EXPECT_TRUE(classes.count(SurfaceClass::Park));    // plant cover
    // National grid: the origin is the bounding box centre, positions are small.
    const auto& ext = j["metadata"]["geographicalExtent"];
    EXPECT_NEAR(m.origin.x, 0.5 * (ext[0].get<double>() + ext[3].get<double>()), 0.01);
    EXPECT_NEAR(m.origin.y, 0.5 * (ext[1].get<double>() + ext[4].get<double>()), 0.01);
    EXPECT_NEAR(m.origin.z, ext[2].get<double>(), 0.01);
    EXPECT_LT(glm::length(m.mesh.boundsMax), 1000.0f);
    EXPECT_LT(glm::length(m.mesh.boundsMin), 1000.0f);
    for (const auto& b : m.mesh.buildings) EXPECT_GT(b.indexCount, 0u);
    // Every vertex belongs to its range's object.
    for (size_t o = 0; o < m.mesh.buildings.size(); ++o) {
        const auto& r = m.mesh.buildings[o];
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k)
            ASSERT_EQ(m.mesh.vertices[m.mesh.indices[k]].building, o);
        for (uint32_t k = r.firstEdge; k < r.firstEdge + r.edgeCount; ++k) ASSERT_EQ(m.mesh.edges[k].building, o);
    }
}

TEST(CityJson, MultiLodPicksHighestByDefaultOrTheRequestedOne) {
    REQUIRE_DATA("cityjson-cjio-testdata/multi_lod.json");
    const LoadedModel best = loadCityJson(file, {});
    LoadOptions lod1;
    lod1.lod = 1;
    const LoadedModel one = loadCityJson(file, lod1);
    LoadOptions lod2;
    lod2.lod = 2;
    const LoadedModel two = loadCityJson(file, lod2);
    LoadOptions lod3;
    lod3.lod = 3;  // not present: the nearest lower one (2.2)
    const LoadedModel three = loadCityJson(file, lod3);
    EXPECT_EQ(best.mesh.buildings.size(), 10u);
    EXPECT_EQ(one.mesh.buildings.size(), 10u);
    EXPECT_NE(triangleCount(best), triangleCount(one));
    EXPECT_LT(triangleCount(one), triangleCount(best));  // LoD 1.3 blocks are simpler than LoD 2.2 roofs
    EXPECT_EQ(triangleCount(two), triangleCount(best));
    EXPECT_EQ(triangleCount(three), triangleCount(best));
    // Sloped LoD2 roofs: the roof/roof and wall/roof creases are classed.
    auto cls = edgeClasses(best);
    EXPECT_GT(cls[EdgeClass::Ridge] + cls[EdgeClass::Hip], 0);
    EXPECT_GT(cls[EdgeClass::Eave] + cls[EdgeClass::Rake], 0);
    EXPECT_GT(cls[EdgeClass::GroundOutline], 0);
    EXPECT_GT(cls[EdgeClass::VerticalCorner], 0);
}

TEST(CityJson, LodSelectionCountsExactly) {
    // One object with LoD 1 (a single triangle), LoD 1.3 (two) and LoD 2.2 (three).
    const std::string objects = R"({"o":{"type":"Building","geometry":[
        {"type":"MultiSurface","lod":"1","boundaries":[[[0,1,2]]]},
        {"type":"MultiSurface","lod":"2.2","boundaries":[[[0,1,2]],[[0,2,3]],[[0,1,3]]]},
        {"type":"MultiSurface","lod":1.3,"boundaries":[[[0,1,2]],[[0,2,3]]]}]}})";
    const std::string f = writeTemp("lods.city.json", doc(objects, "[[0,0,0],[1,0,0],[1,1,0],[0,1,0]]"));
    auto tris = [&](int lod) {
        LoadOptions o;
        o.lod = lod;
        return triangleCount(loadCityJson(f, o));
    };
    EXPECT_EQ(tris(-1), 3u);
    EXPECT_EQ(tris(2), 3u);
    EXPECT_EQ(tris(1), 2u);  // the highest within LoD 1: 1.3
    EXPECT_EQ(tris(0), 1u);  // nothing at or below 0: the lowest above
    EXPECT_EQ(tris(4), 3u);
    // Not silently: a LoD the file lacks is named, with the ones it has.
    auto warnings = [&](int lod) {
        LoadOptions o;
        o.lod = lod;
        std::string all;
        for (const auto& w : loadCityJson(f, o).warnings) all += w + "\n";
        return all;
    };
    EXPECT_NE(warnings(4).find("the file has no LoD 4 geometry (it has LoD 1, 1.3, 2.2)"), std::string::npos)
        << warnings(4);
    EXPECT_NE(warnings(0).find("no LoD 0 geometry"), std::string::npos) << warnings(0);
    EXPECT_EQ(warnings(2).find("LoD"), std::string::npos) << warnings(2);
    EXPECT_EQ(warnings(-1).find("LoD"), std::string::npos) << warnings(-1);
}

TEST(CityJson, CityJsonSeqMatchesTheSameDataAsOneDocument) {
    REQUIRE_DATA("cityjson-3dbag-samples/cjseq/3dbag_b2.city.jsonl");
    const LoadedModel seq = loadCityJson(file, {});
    const LoadedModel one = loadCityJson(vedute::test::testDataFile("cityjson-3dbag-samples/cjseq/3dbag_b2.city.json"), {});
    // Two BuildingParts with LoD2.2 solids (their parent Buildings have no geometry).
    EXPECT_EQ(seq.mesh.buildings.size(), 2u);
    EXPECT_EQ(one.mesh.buildings.size(), 2u);
    EXPECT_EQ(triangleCount(seq), triangleCount(one));
    EXPECT_GT(triangleCount(seq), 20u);
    EXPECT_NEAR(seq.origin.x, one.origin.x, 1e-6);
    EXPECT_NEAR(seq.origin.y, one.origin.y, 1e-6);
    EXPECT_NEAR(seq.origin.z, one.origin.z, 1e-6);
    EXPECT_NEAR(glm::length(seq.mesh.boundsMax - one.mesh.boundsMax), 0.0f, 1e-3f);
    EXPECT_GT(seq.origin.x, 80000.0);  // RD New coordinates
    EXPECT_GT(seq.origin.y, 400000.0);
    // Semantic surfaces: walls, roofs, grounds, and classed edges.
    EXPECT_EQ(surfaceClasses(seq), (std::set<SurfaceClass>{SurfaceClass::Wall, SurfaceClass::Roof, SurfaceClass::Ground}));
    auto cls = edgeClasses(seq);
    EXPECT_GT(cls[EdgeClass::GroundOutline], 0);
    EXPECT_GT(cls[EdgeClass::VerticalCorner], 0);
}

TEST(CityJson, SeqFilesWithFootprintParentsDrawTheParts) {
    REQUIRE_DATA("cityjson-3dbag-samples/cjdb/tile_901_trimmed.jsonl");  // CityJSON 1.1 Seq, 52 features
    const LoadedModel m = loadCityJson(file, {});
    // Each Building's LoD0 footprint lies under its BuildingPart's solids: only the parts are drawn.
    EXPECT_EQ(m.mesh.buildings.size(), 52u);
    for (const auto& n : m.objectNames) EXPECT_NE(n.find('-'), std::string::npos) << n;  // "...-0" parts
    LoadOptions lod0;
    lod0.lod = 0;  // asked for: the footprints are drawn (and the parts' lowest LoD)
    const LoadedModel f = loadCityJson(file, lod0);
    EXPECT_EQ(f.mesh.buildings.size(), 104u);

    const std::string subset = vedute::test::testDataFile("cityjson-3dbag-samples/duckdb-cityjson/delft_subset.city.jsonl");
    const LoadedModel d = loadCityJson(subset, {});
    EXPECT_EQ(d.mesh.buildings.size(), 10u);
}

TEST(CityJson, TransformIsAppliedInDouble) {
    const std::string text =
        R"({"type":"CityJSON","version":"1.1","transform":{"scale":[0.01,0.02,0.1],"translate":[1000.5,2000.25,5]},
            "CityObjects":)" +
        std::string(kTriangleObject) + R"(,"vertices":[[100,0,0],[300,0,0],[100,50,30]]})";
    const LoadedModel m = loadCityJson(writeTemp("transform.json", text), {});
    ASSERT_EQ(triangleCount(m), 1u);
    // Vertex 2: (100 * 0.01 + 1000.5, 50 * 0.02 + 2000.25, 30 * 0.1 + 5) = (1001.5, 2001.25, 8).
    // Bounding box: x 1001.5..1003.5, y 2000.25..2001.25, z 5..8 -> origin (1002.5, 2000.75, 5).
    EXPECT_DOUBLE_EQ(m.origin.x, 1002.5);
    EXPECT_DOUBLE_EQ(m.origin.y, 2000.75);
    EXPECT_DOUBLE_EQ(m.origin.z, 5.0);
    bool found = false;
    for (const auto& v : m.mesh.vertices)
        if (std::abs(v.pos.x - (1001.5f - 1002.5f)) < 1e-5f && std::abs(v.pos.y - (2001.25f - 2000.75f)) < 1e-5f &&
            std::abs(v.pos.z - 3.0f) < 1e-5f)
            found = true;
    EXPECT_TRUE(found);
}

TEST(CityJson, LargeCoordinatesKeepMillimetres) {
    // A 0.5 m x 0.25 m x 3 m box at EPSG:7415-like coordinates, vertices in mm.
    const std::string objects = R"({"b":{"type":"Building","geometry":[{"type":"Solid","lod":"1","boundaries":[[
        [[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]]}]}})";
    const std::string verts =
        "[[0,0,0],[500,0,0],[500,250,0],[0,250,0],[0,0,3000],[500,0,3000],[500,250,3000],[0,250,3000]]";
    const std::string text = R"({"type":"CityJSON","version":"2.0","transform":{"scale":[0.001,0.001,0.001],
        "translate":[85012.345,446789.123,-1.5]},"CityObjects":)" + objects + R"(,"vertices":)" + verts + "}";
    const LoadedModel m = loadCityJson(writeTemp("large.json", text), {});
    EXPECT_NEAR(m.origin.x, 85012.345 + 0.25, 1e-9);
    EXPECT_NEAR(m.origin.y, 446789.123 + 0.125, 1e-9);
    EXPECT_NEAR(m.origin.z, -1.5, 1e-9);
    EXPECT_NEAR(m.mesh.boundsMin.x, -0.25f, 1e-6f);
    EXPECT_NEAR(m.mesh.boundsMax.x, 0.25f, 1e-6f);
    EXPECT_NEAR(m.mesh.boundsMin.y, -0.125f, 1e-6f);
    EXPECT_NEAR(m.mesh.boundsMax.y, 0.125f, 1e-6f);
    EXPECT_NEAR(m.mesh.boundsMin.z, 0.0f, 1e-6f);
    EXPECT_NEAR(m.mesh.boundsMax.z, 3.0f, 1e-6f);
    EXPECT_EQ(triangleCount(m), 12u);
    EXPECT_TRUE(closedMesh(m.mesh, 0, static_cast<uint32_t>(m.mesh.indices.size())));
}

TEST(CityJson, GeometryTemplatesAreInstanced) {
    // A unit cube template (MultiSurface with semantics, outward faces),
    // placed twice: translated by its reference point, and scaled x2 with a
    // matrix offset; a third instance mirrors it (faces must still face out).
    const std::string tpl = R"("geometry-templates":{"templates":[{"type":"MultiSurface","lod":"2",
        "boundaries":[[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]],
        "semantics":{"surfaces":[{"type":"GroundSurface"},{"type":"RoofSurface"},{"type":"WallSurface"}],
                     "values":[0,1,2,2,2,2]}}],
        "vertices-templates":[[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0,0,1],[1,0,1],[1,1,1],[0,1,1]]})";
    const std::string objects = R"({
        "a":{"type":"SolitaryVegetationObject","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[0],
             "transformationMatrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]},
        "b":{"type":"CityFurniture","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[1],
             "transformationMatrix":[2,0,0,1, 0,2,0,0, 0,0,2,0, 0,0,0,1]}]},
        "c":{"type":"CityFurniture","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[2],
             "transformationMatrix":[-1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]}})";
    const LoadedModel m = loadCityJson(writeTemp("templates.json", doc(objects, "[[10,0,0],[20,0,0],[40,0,0]]", tpl)), {});
    ASSERT_EQ(m.mesh.buildings.size(), 3u);
    auto objectBounds = [&](uint32_t o) {
        glm::dvec3 lo(1e30), hi(-1e30);
        const auto& r = m.mesh.buildings[o];
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
            const glm::dvec3 p = glm::dvec3(m.mesh.vertices[m.mesh.indices[k]].pos) + m.origin;
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        return std::pair{lo, hi};
    };
    auto [aLo, aHi] = objectBounds(0);
    EXPECT_NEAR(aLo.x, 10.0, 1e-5);
    EXPECT_NEAR(aHi.x, 11.0, 1e-5);
    EXPECT_NEAR(aHi.z, 1.0, 1e-5);
    auto [bLo, bHi] = objectBounds(1);
    EXPECT_NEAR(bLo.x, 21.0, 1e-5);  // 2 * 0 + 1 + 20
    EXPECT_NEAR(bHi.x, 23.0, 1e-5);
    EXPECT_NEAR(bHi.y, 2.0, 1e-5);
    EXPECT_NEAR(bHi.z, 2.0, 1e-5);
    auto [cLo, cHi] = objectBounds(2);
    EXPECT_NEAR(cLo.x, 39.0, 1e-5);
    EXPECT_NEAR(cHi.x, 40.0, 1e-5);
    // Semantics come through the template; every instance's faces face out.
    for (uint32_t o = 0; o < 3; ++o) {
        const auto& r = m.mesh.buildings[o];
        auto [lo, hi] = objectBounds(o);
        const glm::vec3 centre = glm::vec3(0.5 * (lo + hi) - m.origin);
        int roofs = 0;
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; k += 3) {
            const auto& a = m.mesh.vertices[m.mesh.indices[k]];
            const auto& b = m.mesh.vertices[m.mesh.indices[k + 1]];
            const auto& c = m.mesh.vertices[m.mesh.indices[k + 2]];
            const glm::vec3 n = glm::cross(b.pos - a.pos, c.pos - a.pos);
            EXPECT_GT(glm::dot(n, (a.pos + b.pos + c.pos) / 3.0f - centre), 0.0f) << "object " << o;
            if (a.surface == SurfaceClass::Roof) {
                ++roofs;
                EXPECT_GT(a.normal.z, 0.99f);
            }
        }
        EXPECT_EQ(roofs, 2);
        EXPECT_TRUE(closedMesh(m.mesh, r.firstIndex, r.indexCount));
    }
}

TEST(CityJson, TemplateFixturesFromTheData) {
    REQUIRE_DATA("cityjson-edge-cases/duckdb-cityjson/geometry_templates.city.json");
    const LoadedModel m = loadCityJson(file, {});
    ASSERT_EQ(m.mesh.buildings.size(), 2u);
    // tree-2: template 1 (a 2 x 2 square) scaled x2 at reference point (5, 6, 0) (vertex mm x 0.001).
    glm::dvec3 lo(1e30), hi(-1e30);
    const auto& r = m.mesh.buildings[1];
    for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
        const glm::dvec3 p = glm::dvec3(m.mesh.vertices[m.mesh.indices[k]].pos) + m.origin;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    EXPECT_NEAR(lo.x, 3.0, 1e-5);
    EXPECT_NEAR(hi.x, 7.0, 1e-5);
    EXPECT_NEAR(lo.y, 4.0, 1e-5);
    EXPECT_NEAR(hi.y, 8.0, 1e-5);
}

TEST(CityJson, HollowSolidAndMultiSolid) {
    REQUIRE_DATA("cityjson-edge-cases/duckdb-cityjson/hollow_solid.city.json");
    const LoadedModel h = loadCityJson(file, {});
    EXPECT_EQ(triangleCount(h), 24u);  // outer and inner shell
    // The inner shell faces into the void (its orientation is kept).
    const glm::vec3 centre = glm::vec3(glm::dvec3(2, 2, 2) - h.origin);
    int inner = 0;
    for (size_t k = 0; k < h.mesh.indices.size(); k += 3) {
        const auto& a = h.mesh.vertices[h.mesh.indices[k]];
        const auto& b = h.mesh.vertices[h.mesh.indices[k + 1]];
        const auto& c = h.mesh.vertices[h.mesh.indices[k + 2]];
        const glm::vec3 mid = (a.pos + b.pos + c.pos) / 3.0f;
        if (glm::length(mid - centre) > 1.8f) continue;  // the outer shell is farther out
        ++inner;
        EXPECT_GT(glm::dot(glm::cross(b.pos - a.pos, c.pos - a.pos), centre - mid), 0.0f);
    }
    EXPECT_EQ(inner, 12);

    const LoadedModel ms = loadCityJson(vedute::test::testDataFile("cityjson-edge-cases/duckdb-cityjson/multisolid.city.json"), {});
    EXPECT_EQ(triangleCount(ms), 4u);  // two solids of one square each
    EXPECT_EQ(ms.mesh.buildings.size(), 1u);
}

TEST(CityJson, SemanticSurfacesFromTheCorpus) {
    REQUIRE_DATA("cityjson-edge-cases/cityjson-corpus/conformance/v2_0/geometry_semantics_solid/geometry_semantics_solid.city.json");
    const LoadedModel m = loadCityJson(file, {});
    EXPECT_GT(triangleCount(m), 0u);
    EXPECT_TRUE(surfaceClasses(m).count(SurfaceClass::Wall));
    // All 19 polygons of this fixture are one collinear triangle: nothing to draw, said so.
    const std::string err = errorOf([] {
        loadCityJson(vedute::test::testDataFile("cityjson-edge-cases/cityjson-corpus/conformance/v2_0/semantic_all_types/"
                              "semantic_all_types.city.json"),
                     {});
    });
    EXPECT_NE(err.find("19 degenerate polygons"), std::string::npos) << err;
}

TEST(CityJson, CityJsonOneZeroWithNumericLodAndNoTransform) {
    const std::string text = R"({"type":"CityJSON","version":"1.0","CityObjects":{"x":{"type":"Building",
        "geometry":[{"type":"MultiSurface","lod":2,"boundaries":[[[0,1,2,3]]],
        "semantics":{"surfaces":[{"type":"RoofSurface"}],"values":[0]}}]}},
        "vertices":[[0.5,0.5,10.0],[4.5,0.5,10.0],[4.5,2.5,11.0],[0.5,2.5,11.0]]})";
    const LoadedModel m = loadCityJson(writeTemp("v10.json", text), {});
    EXPECT_EQ(triangleCount(m), 2u);
    EXPECT_EQ(surfaceClasses(m), std::set<SurfaceClass>{SurfaceClass::Roof});
    EXPECT_NEAR(m.origin.z, 10.0, 1e-12);
    EXPECT_NEAR(m.mesh.boundsMax.z, 1.0f, 1e-6f);
}

TEST(CityJson, PolygonWithHoleAndDegenerates) {
    // A wall with a window hole, a zero-area polygon and a duplicate-point ring.
    const std::string objects = R"({"w":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"2",
        "boundaries":[[[0,1,2,3],[4,5,6,7]], [[0,1,1,0]], [[0,0,1,1,2,3,3]]]}]}})";
    const std::string verts = "[[0,0,0],[4,0,0],[4,0,3],[0,0,3],[1,0,1],[1,0,2],[2,0,2],[2,0,1]]";
    const LoadedModel m = loadCityJson(writeTemp("holes.json", doc(objects, verts)), {});
    double area = 0.0;
    for (size_t k = 0; k < m.mesh.indices.size(); k += 3) {
        const glm::vec3 a = m.mesh.vertices[m.mesh.indices[k]].pos, b = m.mesh.vertices[m.mesh.indices[k + 1]].pos,
                        c = m.mesh.vertices[m.mesh.indices[k + 2]].pos;
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    EXPECT_NEAR(area, (12.0 - 1.0) + 12.0, 1e-4);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("1 degenerate"), std::string::npos) << m.warnings[0];
}

TEST(CityJson, UnknownAndPointGeometriesAreSkippedWithAWarning) {
    const std::string objects = R"({"a":{"type":"Building","geometry":[
        {"type":"MultiSurface","lod":"1","boundaries":[[[0,1,2]]]}]},
        "b":{"type":"GenericCityObject","geometry":[{"type":"MultiPoint","lod":"1","boundaries":[0,1]}]},
        "c":{"type":"GenericCityObject","geometry":[{"type":"Blob","lod":"1","boundaries":[]}]}})";
    const LoadedModel m = loadCityJson(writeTemp("unknown.json", doc(objects, "[[0,0,0],[1,0,0],[0,1,0]]")), {});
    EXPECT_EQ(m.mesh.buildings.size(), 1u);
    ASSERT_FALSE(m.warnings.empty());
    EXPECT_NE(m.warnings[0].find("2 geometries"), std::string::npos) << m.warnings[0];
    EXPECT_NE(m.warnings[0].find("Blob"), std::string::npos) << m.warnings[0];
    EXPECT_NE(m.warnings[0].find("MultiPoint"), std::string::npos) << m.warnings[0];
}

TEST(CityJson, CorpusInvalidCasesAreRejected) {
    REQUIRE_DATA("cityjson-edge-cases/cityjson-corpus/invalid/invalid_missing_type/invalid_missing_type.json");
    const std::string e1 = errorOf([&] { loadCityJson(file, {}); });
    EXPECT_NE(e1.find("invalid_missing_type.json"), std::string::npos) << e1;
    EXPECT_NE(e1.find("type"), std::string::npos) << e1;
    const std::string f2 = vedute::test::testDataFile(
        "cityjson-edge-cases/cityjson-corpus/invalid/invalid_out_of_range_vertex_index/invalid_out_of_range_vertex_index.json");
    const std::string e2 = errorOf([&] { loadCityJson(f2, {}); });
    EXPECT_NE(e2.find("invalid_out_of_range_vertex_index.json"), std::string::npos) << e2;
    EXPECT_NE(e2.find("out of range"), std::string::npos) << e2;
}

TEST(CityJson, EveryCorpusFileLoadsOrFailsCleanly) {
    REQUIRE_DATA("cityjson-edge-cases");
    // The fixtures with real surfaces; the others (no objects, or only
    // collinear dummy polygons, points, or invalid) must fail with a clean error.
    const std::set<std::string> drawable = {"multisolid.city.json", "geometry_templates.city.json",
                                            "hollow_solid.city.json", "geometry_semantics_solid.city.json",
                                            "geometry_material_solid.city.json", "appearance_complete.city.json"};
    int loaded = 0, rejected = 0;
    for (const auto& entry : fs::recursive_directory_iterator(file)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file() || name == "case.json" || name == "invariants.json" ||
            entry.path().extension() != ".json")
            continue;
        try {
            const LoadedModel m = loadCityJson(entry.path().string(), {});
            EXPECT_TRUE(drawable.count(name)) << name;
            EXPECT_FALSE(m.mesh.indices.empty()) << name;
            ++loaded;
        } catch (const vedute::Error& e) {
            const std::string what = e.what();
            EXPECT_FALSE(drawable.count(name)) << what;
            EXPECT_NE(what.find(name), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            ++rejected;
        }
    }
    EXPECT_EQ(loaded, 6);
    EXPECT_EQ(rejected, 11);
}

TEST(CityJson, HandMadeBrokenInputs) {
    struct Case {
        const char* name;
        std::string text;
        const char* expect;
    };
    const std::string tri = kTriangleObject;
    const std::vector<Case> cases = {
        {"version.json",
         R"({"type":"CityJSON","version":"3.0","CityObjects":)" + tri + R"(,"vertices":[[0,0,0],[1,0,0],[0,1,0]]})",
         "unsupported CityJSON version 3.0"},
        {"noversion.json", R"({"type":"CityJSON","CityObjects":{},"vertices":[]})", "no CityJSON version"},
        {"wrongtype.json", R"({"type":"FeatureCollection","features":[]})", "not a CityJSON file"},
        {"array.json", "[1,2,3]", "not a CityJSON file"},
        {"range.json", doc(tri, "[[0,0,0],[1,0,0]]"), "vertex index 2 out of range"},
        {"negative.json", doc(R"({"t":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"1","boundaries":[[[0,1,-1]]]}]}})",
                              "[[0,0,0],[1,0,0],[0,1,0]]"),
         "out of range"},
        {"nan.json", doc(tri, "[[0,0,0],[1,0,NaN],[0,1,0]]"), "malformed JSON"},
        {"overflow.json", doc(tri, "[[0,0,0],[1,0,1e999],[0,1,0]]"), "malformed JSON"},
        {"inf.json",
         R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1e300,1,1],"translate":[0,0,0]},"CityObjects":)" + tri +
             R"(,"vertices":[[0,0,0],[1e10,0,0],[0,1,0]]})",
         "vertex 1 is not finite"},
        {"badvertex.json", doc(tri, "[[0,0,0],[1,0],[0,1,0]]"), "vertex 1 is not 3 numbers"},
        {"empty.json", doc("{}", "[]"), "no surfaces to draw"},
        {"nogeometry.json", doc(R"({"a":{"type":"Building"}})", "[]"), "no surfaces to draw"},
        {"truncated.json", R"({"type":"CityJSON","version":"2.0","CityObjects":{"a":)", "malformed JSON"},
        {"garbage.json", "\x01\x02 not json at all", "malformed JSON"},
        {"zero.json", "", "empty file"},
        {"boundaries.json", doc(R"({"t":{"type":"Building","geometry":[{"type":"Solid","lod":"1","boundaries":7}]}})", "[]"),
         "boundaries is not an array"},
        {"nesting.json", doc(R"({"t":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"1","boundaries":[[[)" +
                                 std::string(500, '[') + std::string(500, ']') + "]]]}]}}",
                             "[]"),
         "is not an integer"},
        {"feature.jsonl", R"({"type":"CityJSONFeature","CityObjects":{},"vertices":[]})", "without the CityJSON header"},
        {"badline.jsonl",
         R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},"CityObjects":{},"vertices":[]})"
         "\n{\"type\":\"CityJSONFeature\",\"CityObjects\":{},\"vertices\":[]}\n{\"type\":\"Oops\"}\n",
         "line 3"},
        {"template.json", doc(R"({"t":{"type":"Building","geometry":[{"type":"GeometryInstance","template":3,"boundaries":[0]}]}})",
                              "[[0,0,0]]"),
         "template index 3 out of range"},
    };
    for (const Case& c : cases) {
        const std::string path = writeTemp(c.name, c.text);
        const std::string err = errorOf([&] { loadCityJson(path, {}); });
        EXPECT_NE(err.find(c.name), std::string::npos) << c.name << ": " << err;
        EXPECT_NE(err.find(c.expect), std::string::npos) << c.name << ": " << err;
        EXPECT_EQ(err.find('\n'), std::string::npos) << c.name << ": " << err;
    }
    EXPECT_NE(errorOf([] { loadCityJson("/nonexistent/file.city.json", {}); }).find("cannot open"), std::string::npos);
}

TEST(CityJson, SeqFeaturesHaveTheirOwnVertices) {
    const std::string header =
        R"({"type":"CityJSON","version":"2.0","transform":{"scale":[0.5,0.5,0.5],"translate":[100,200,0]},"CityObjects":{},"vertices":[]})";
    const std::string f1 =
        R"({"type":"CityJSONFeature","id":"a","CityObjects":{"a":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"1","boundaries":[[[0,1,2]]]}]}},"vertices":[[0,0,0],[2,0,0],[0,2,0]]})";
    // Pretty-printed over several lines: read as one value too.
    const std::string f2 =
        "{\"type\":\"CityJSONFeature\",\n \"id\":\"b\",\n \"CityObjects\":{\"b\":{\"type\":\"Building\",\"geometry\":[{\"type\":"
        "\"MultiSurface\",\"lod\":\"1\",\"boundaries\":[[[2,1,0]]]}]}},\n \"vertices\":[[9,9,0],[10,9,0],[9,10,0]]}";
    const LoadedModel m = loadCityJson(writeTemp("seq.city.jsonl", header + "\n" + f1 + "\n" + f2 + "\n"), {});
    ASSERT_EQ(m.mesh.buildings.size(), 2u);
    EXPECT_EQ(m.objectNames[0], "a");
    EXPECT_EQ(m.objectNames[1], "b");
    // x: 100 .. 105 (vertex 10 * 0.5 + 100) -> origin 102.5.
    EXPECT_DOUBLE_EQ(m.origin.x, 102.5);
    EXPECT_DOUBLE_EQ(m.origin.y, 202.5);
}
