#include "city/mesh.hpp"

#include "city/generator.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

using namespace vedute::city;

namespace {

constexpr float kPi = 3.14159265358979f;

Building rectangle(glm::vec2 origin, glm::vec2 along, float length, float width, RoofStyle roof, float pitch,
                   float height = 9.0f) {
    const glm::vec2 u = glm::normalize(along), v(-u.y, u.x);
    Building b;
    b.footprint.pts[0] = origin;
    b.footprint.pts[1] = origin + u * length;
    b.footprint.pts[2] = origin + u * length + v * width;
    b.footprint.pts[3] = origin + v * width;
    b.footprint.count = 4;
    b.axis = length >= width ? u : v;
    b.roof = roof;
    b.roofPitchDeg = pitch;
    b.height = height;
    b.floorHeight = 3.0f;
    return b;
}

Building box(RoofStyle roof, float pitch) { return rectangle({0, 0}, {1, 0}, 12.0f, 8.0f, roof, pitch); }

Building lShape(RoofStyle roof = RoofStyle::Flat) {
    Building b;
    const std::array<glm::vec2, 6> pts{{{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}}};
    for (int i = 0; i < 6; ++i) b.footprint.pts[i] = pts[i] + glm::vec2(-300.0f, 450.0f);
    b.footprint.count = 6;
    b.roof = roof;
    b.roofPitchDeg = roof == RoofStyle::Flat ? 0.0f : 35.0f;
    b.height = 12.0f;
    return b;
}

CityMesh meshOf(const Building& b) {
    CityMesh m;
    meshBuilding(b, 0, m);
    return m;
}

// Vertices welded by position on a 1 mm grid.
struct Welder {
    std::map<std::tuple<long long, long long, long long>, uint32_t> ids;
    uint32_t id(glm::vec3 p) {
        const auto key = std::make_tuple(std::llround(p.x * 1000.0), std::llround(p.y * 1000.0), std::llround(p.z * 1000.0));
        return ids.emplace(key, static_cast<uint32_t>(ids.size())).first->second;
    }
};

// Closed and consistently oriented: every welded directed edge appears once
// and its reverse once; no degenerate triangles; V - E + F = 2.
void expectWatertight(const CityMesh& m, uint32_t first, uint32_t count) {
    Welder w;
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (uint32_t t = first; t < first + count; t += 3) {
        const glm::vec3 a = m.vertices[m.indices[t]].pos, b = m.vertices[m.indices[t + 1]].pos,
                        c = m.vertices[m.indices[t + 2]].pos;
        ASSERT_GT(glm::length(glm::cross(b - a, c - a)), 1e-3f) << "degenerate triangle";
        const uint32_t ia = w.id(a), ib = w.id(b), ic = w.id(c);
        ++directed[{ia, ib}];
        ++directed[{ib, ic}];
        ++directed[{ic, ia}];
    }
    size_t undirected = 0;
    for (const auto& [e, n] : directed) {
        EXPECT_EQ(n, 1) << "edge used twice in one direction";
        const auto reverse = directed.find({e.second, e.first});
        ASSERT_NE(reverse, directed.end()) << "open edge";
        EXPECT_EQ(reverse->second, 1);
        undirected += e.first < e.second;
    }
    const long long euler = static_cast<long long>(w.ids.size()) - static_cast<long long>(undirected) + count / 3;
    EXPECT_EQ(euler, 2);
}

// Stored normals match each triangle's winding; triangles face away from `inside`.
void expectNormalsOutward(const CityMesh& m, uint32_t first, uint32_t count, glm::vec3 inside) {
    for (uint32_t t = first; t < first + count; t += 3) {
        const MeshVertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]], &c = m.vertices[m.indices[t + 2]];
        const glm::vec3 n = glm::normalize(glm::cross(b.pos - a.pos, c.pos - a.pos));
        for (const MeshVertex* v : {&a, &b, &c}) EXPECT_GT(glm::dot(n, v->normal), 0.99f);
        EXPECT_GT(glm::dot(n, (a.pos + b.pos + c.pos) / 3.0f - inside), 0.0f);
    }
}

double volume(const CityMesh& m) {
    const glm::dvec3 o = m.vertices[0].pos;
    double v = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a = glm::dvec3(m.vertices[m.indices[t]].pos) - o;
        const glm::dvec3 b = glm::dvec3(m.vertices[m.indices[t + 1]].pos) - o;
        const glm::dvec3 c = glm::dvec3(m.vertices[m.indices[t + 2]].pos) - o;
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

std::array<int, kEdgeClassCount> edgeCounts(const CityMesh& m) {
    std::array<int, kEdgeClassCount> n{};
    for (const MeshEdge& e : m.edges) ++n[static_cast<int>(e.cls)];
    return n;
}

using Counts = std::array<int, kEdgeClassCount>;  // GroundOutline, VerticalCorner, Eave, Ridge, Hip, Rake, RoofOutline, (general-mesh classes)

// Every feature edge is the shared side of two triangles of different faces,
// whose normals are the edge's n0 and n1; coplanar faces never get an edge.
void expectEdgesBetweenTheirFaces(const CityMesh& m) {
    Welder w;
    std::vector<std::array<uint32_t, 3>> tris;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        tris.push_back({w.id(m.vertices[m.indices[t]].pos), w.id(m.vertices[m.indices[t + 1]].pos),
                        w.id(m.vertices[m.indices[t + 2]].pos)});
    for (const MeshEdge& e : m.edges) {
        EXPECT_LT(glm::dot(e.n0, e.n1), std::cos(5.0f * kPi / 180.0f)) << edgeClassName(e.cls);
        EXPECT_FLOAT_EQ(e.importance, edgeImportance(e.cls));
        const uint32_t a = w.id(e.p0), b = w.id(e.p1);
        std::vector<glm::vec3> normals;
        for (size_t t = 0; t < tris.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const uint32_t u = tris[t][k], v = tris[t][(k + 1) % 3];
                if ((u == a && v == b) || (u == b && v == a)) normals.push_back(m.vertices[m.indices[3 * t]].normal);
            }
        ASSERT_EQ(normals.size(), 2u) << edgeClassName(e.cls);
        const bool direct = glm::dot(normals[0], e.n0) > 0.999f && glm::dot(normals[1], e.n1) > 0.999f;
        const bool swapped = glm::dot(normals[1], e.n0) > 0.999f && glm::dot(normals[0], e.n1) > 0.999f;
        EXPECT_TRUE(direct || swapped) << edgeClassName(e.cls);
    }
}

// `inside` is a point every face looks away from (the footprint centre by default).
void expectSolid(const Building& b, const Counts& expected, double expectedVolume,
                 std::optional<glm::vec2> inside = std::nullopt) {
    const CityMesh m = meshOf(b);
    ASSERT_EQ(m.buildings.size(), 1u);
    EXPECT_EQ(m.buildings[0].indexCount, m.indices.size());
    EXPECT_EQ(m.buildings[0].edgeCount, m.edges.size());
    EXPECT_EQ(edgeCounts(m), expected);
    int total = 0;
    for (int n : expected) total += n;
    EXPECT_EQ(m.edges.size(), static_cast<size_t>(total));
    expectWatertight(m, 0, static_cast<uint32_t>(m.indices.size()));
    glm::vec2 centre(0.0f);
    for (glm::vec2 p : b.footprint) centre += p;
    centre = inside.value_or(centre / float(b.footprint.count));
    expectNormalsOutward(m, 0, static_cast<uint32_t>(m.indices.size()), glm::vec3(centre, 0.5f * b.height));
    EXPECT_NEAR(volume(m), expectedVolume, 1e-3 * expectedVolume);
    expectEdgesBetweenTheirFaces(m);
    for (const MeshEdge& e : m.edges) {
        EXPECT_EQ(e.building, 0u);
        if (e.cls == EdgeClass::GroundOutline) {
            EXPECT_EQ(e.n1, glm::vec3(0, 0, -1));
        }
    }
}

float rise(float span, float pitch) { return 0.5f * span * std::tan(pitch * kPi / 180.0f); }

}  // namespace

TEST(CityMesher, FlatBox) {
    expectSolid(box(RoofStyle::Flat, 0), Counts{4, 4, 0, 0, 0, 0, 4}, 12.0 * 8.0 * 9.0);
}

TEST(CityMesher, GableBox) {
    const float r = rise(8.0f, 35.0f);
    expectSolid(box(RoofStyle::Gable, 35), Counts{4, 4, 2, 1, 0, 4, 0}, 12.0 * 8.0 * (9.0 + r / 2.0));
}

TEST(CityMesher, HipBox) {
    const double r = rise(8.0f, 30.0f);
    expectSolid(box(RoofStyle::Hip, 30), Counts{4, 4, 4, 1, 4, 0, 0},
                12.0 * 8.0 * 9.0 + (12.0 - 8.0) * 8.0 * r / 2.0 + 8.0 * 8.0 * r / 3.0);
}

TEST(CityMesher, PyramidBox) {
    const float r = rise(8.0f, 35.0f);
    expectSolid(box(RoofStyle::Pyramid, 35), Counts{4, 4, 4, 0, 4, 0, 0}, 12.0 * 8.0 * (9.0 + r / 3.0));
}

TEST(CityMesher, FlatLShape) {
    // Every face, the notch walls included, looks away from the middle of the
    // L's long-arm square.
    expectSolid(lShape(), Counts{6, 6, 0, 0, 0, 0, 6}, 75.0 * 12.0, lShape().footprint[0] + glm::vec2(2.5f));
    // Its roof is one hexagon: 6 vertices, 4 triangles.
    const CityMesh m = meshOf(lShape());
    int roofVertices = 0;
    for (const MeshVertex& v : m.vertices) roofVertices += v.surface == SurfaceClass::Roof;
    EXPECT_EQ(roofVertices, 6);
}

TEST(CityMesher, SlopedRoofOnAnLShapeIsBuiltFlat) {
    expectSolid(lShape(RoofStyle::Gable), Counts{6, 6, 0, 0, 0, 0, 6}, 75.0 * 12.0,
                lShape().footprint[0] + glm::vec2(2.5f));
}

TEST(CityMesher, SquareHipRoofBecomesAPyramid) {
    const Building b = rectangle({5, 5}, {1, 1}, 10.0f, 10.0f, RoofStyle::Hip, 30);
    const float r = rise(10.0f, 30.0f);
    expectSolid(b, Counts{4, 4, 4, 0, 4, 0, 0}, 100.0 * (9.0 + r / 3.0));
}

TEST(CityMesher, RotatedGableFarFromTheOriginFollowsItsAxis) {
    // Footprint starts on a short side, 8 km out, turned by 30 degrees.
    const glm::vec2 u(std::cos(0.5236f), std::sin(0.5236f));
    Building b = rectangle({8000, -6000}, u, 7.0f, 15.0f, RoofStyle::Gable, 40);
    ASSERT_NEAR(std::abs(glm::dot(b.axis, glm::vec2(-u.y, u.x))), 1.0f, 1e-6f);
    const float r = rise(7.0f, 40.0f);
    expectSolid(b, Counts{4, 4, 2, 1, 0, 4, 0}, 7.0 * 15.0 * (9.0 + r / 2.0));
    const CityMesh m = meshOf(b);
    for (const MeshEdge& e : m.edges) {
        if (e.cls != EdgeClass::Ridge) continue;
        const glm::vec3 d = e.p1 - e.p0;
        EXPECT_NEAR(glm::length(d), 15.0f, 1e-2f);
        EXPECT_NEAR(std::abs(glm::dot(glm::normalize(glm::vec2(d)), b.axis)), 1.0f, 1e-4f);
        EXPECT_NEAR(e.p0.z, 9.0f + r, 1e-3f);
    }
}

TEST(CityMesher, GableEndWallIsOnePentagon) {
    const Building b = box(RoofStyle::Gable, 35);
    const CityMesh m = meshOf(b);
    const float top = 9.0f + rise(8.0f, 35.0f);
    for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0)}) {
        int vertices = 0;
        float highest = 0.0f;
        for (const MeshVertex& v : m.vertices)
            if (v.surface == SurfaceClass::Wall && glm::dot(v.normal, n) > 0.999f) {
                ++vertices;
                highest = std::max(highest, v.pos.z);
            }
        EXPECT_EQ(vertices, 5);  // one pentagon, not a quad plus a triangle
        EXPECT_NEAR(highest, top, 1e-4f);
    }
}

TEST(CityMesher, HipRidgeIsShorterByTheShortSide) {
    const CityMesh m = meshOf(box(RoofStyle::Hip, 30));
    int ridges = 0;
    for (const MeshEdge& e : m.edges)
        if (e.cls == EdgeClass::Ridge) {
            ++ridges;
            EXPECT_NEAR(glm::length(e.p1 - e.p0), 4.0f, 1e-4f);
        }
    EXPECT_EQ(ridges, 1);
}

TEST(CityMesher, VerticesCarryBuildingAndLandmark) {
    Building b = box(RoofStyle::Pyramid, 30);
    b.landmark = true;
    CityMesh m;
    meshBuilding(box(RoofStyle::Flat, 0), 0, m);
    meshBuilding(b, 7, m);
    ASSERT_EQ(m.buildings.size(), 2u);
    const BuildingRange& r = m.buildings[1];
    EXPECT_EQ(r.firstIndex, m.buildings[0].indexCount);
    for (uint32_t i = r.firstIndex; i < r.firstIndex + r.indexCount; ++i) {
        EXPECT_EQ(m.vertices[m.indices[i]].building, 7u);
        EXPECT_TRUE(m.vertices[m.indices[i]].landmark);
    }
    for (uint32_t i = r.firstEdge; i < r.firstEdge + r.edgeCount; ++i) EXPECT_EQ(m.edges[i].building, 7u);
    EXPECT_EQ(m.boundsMin, glm::vec3(0, 0, 0));
    EXPECT_NEAR(m.boundsMax.z, 9.0f + rise(8.0f, 30.0f), 1e-4f);
}

TEST(CityMesher, TreeIsAClosedCrownOnATrunkOfItsSize) {
    Tree t;
    t.pos = {30.0f, -20.0f};
    t.height = 12.0f;
    t.crownRadius = 3.5f;
    CityMesh m;
    meshTrees(std::span<const Tree>(&t, 1), 7, 4, m);
    ASSERT_EQ(m.buildings.size(), 1u);
    const BuildingRange& r = m.buildings[0];
    EXPECT_TRUE(r.trees);
    EXPECT_FALSE(r.generalized);
    EXPECT_EQ(r.patch, 4u);
    EXPECT_EQ(m.vertices.size(), kTreeVertices);
    ASSERT_EQ(r.indexCount, kTreeIndices);
    EXPECT_EQ(r.edgeCount, kTreeEdges);
    float crownLow = 1e30f, reach = 0.0f;
    for (const MeshVertex& v : m.vertices) {
        EXPECT_EQ(v.surface, SurfaceClass::Tree);
        EXPECT_EQ(v.building, 7u);
        EXPECT_FALSE(v.landmark);
        reach = std::max(reach, glm::length(glm::vec2(v.pos) - t.pos));
    }
    for (uint32_t i = 0; i < 60; ++i) crownLow = std::min(crownLow, m.vertices[m.indices[i]].pos.z);
    // Known size: the top at the tree's height, the crown as wide as its radius, the trunk on the ground.
    EXPECT_FLOAT_EQ(m.boundsMax.z, t.height);
    EXPECT_FLOAT_EQ(m.boundsMin.z, 0.0f);
    EXPECT_NEAR(reach, t.crownRadius, 1e-4f);
    EXPECT_GT(crownLow, 0.25f * t.height);  // a visible trunk under the crown
    // The crown: 20 triangles, closed, facing away from its centre; the
    // trunk's three walls face away from its axis.
    expectWatertight(m, 0, 60);
    expectNormalsOutward(m, 0, 60, glm::vec3(t.pos, 0.5f * (crownLow + t.height)));
    expectNormalsOutward(m, 60, 18, glm::vec3(t.pos, 1.0f));
    // Every crown edge lies between two crown faces; silhouettes only.
    for (const MeshEdge& e : m.edges) EXPECT_EQ(e.cls, EdgeClass::Smooth);
    expectEdgesBetweenTheirFaces(m);
}

TEST(CityMesher, ClassNamesAndImportance) {
    EXPECT_STREQ(surfaceClassName(SurfaceClass::Roof), "roof");
    EXPECT_STREQ(edgeClassName(EdgeClass::Ridge), "ridge");
    for (int c = 0; c < kEdgeClassCount; ++c) {
        const float i = edgeImportance(static_cast<EdgeClass>(c));
        EXPECT_GT(i, 0.0f);
        EXPECT_LE(i, 1.0f);
    }
    EXPECT_GT(edgeImportance(EdgeClass::RoofOutline), edgeImportance(EdgeClass::GroundOutline));
    EXPECT_GT(edgeImportance(EdgeClass::Ridge), edgeImportance(EdgeClass::Hip));
}

class CityMeshOfGeneratedCity : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        GeneratorConfig cfg;
        cfg.buildings = 400;
        city_ = new City(generateCity(cfg));
        mesh_ = new CityMesh(meshCity(*city_));
    }
    static void TearDownTestSuite() {
        delete mesh_;
        delete city_;
    }
    static City* city_;
    static CityMesh* mesh_;
};
City* CityMeshOfGeneratedCity::city_ = nullptr;
CityMesh* CityMeshOfGeneratedCity::mesh_ = nullptr;

TEST_F(CityMeshOfGeneratedCity, RangesCoverEveryIndexAndEdgeOnce) {
    const CityMesh& m = *mesh_;
    size_t builtPatches = 0, patchesWithTrees = 0;
    for (const Patch& p : city_->patches) {
        builtPatches += p.buildingCount > 0;
        patchesWithTrees += p.treeCount > 0;
    }
    // Buildings, then a group of trees per patch with trees, then generalized prisms.
    ASSERT_EQ(m.buildings.size(), city_->buildings.size() + patchesWithTrees + builtPatches);
    EXPECT_EQ(m.groundFirstIndex, 0u);
    std::vector<int> indexUse(m.indices.size(), 0), edgeUse(m.edges.size(), 0);
    for (uint32_t i = m.groundFirstIndex; i < m.groundFirstIndex + m.groundIndexCount; ++i) ++indexUse[i];
    for (const BuildingRange& r : m.buildings) {
        EXPECT_EQ(r.indexCount % 3, 0u);
        for (uint32_t i = r.firstIndex; i < r.firstIndex + r.indexCount; ++i) ++indexUse[i];
        for (uint32_t i = r.firstEdge; i < r.firstEdge + r.edgeCount; ++i) ++edgeUse[i];
    }
    for (int n : indexUse) ASSERT_EQ(n, 1);
    for (int n : edgeUse) ASSERT_EQ(n, 1);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
}

TEST_F(CityMeshOfGeneratedCity, EveryBuildingIsWatertight) {
    const CityMesh& m = *mesh_;
    for (size_t b = 0; b < m.buildings.size(); ++b) {
        const BuildingRange& r = m.buildings[b];
        if (r.trees) continue;  // not buildings: TreeGroupsFollowTheBuildings
        expectWatertight(m, r.firstIndex, r.indexCount);
        const bool isBuilding = b < city_->buildings.size();
        EXPECT_EQ(r.generalized, !isBuilding);
        for (uint32_t i = r.firstIndex; i < r.firstIndex + r.indexCount; ++i) {
            ASSERT_EQ(m.vertices[m.indices[i]].building, b);
            ASSERT_EQ(m.vertices[m.indices[i]].landmark, isBuilding && city_->buildings[b].landmark);
        }
        if (HasFailure()) return;
    }
}

TEST_F(CityMeshOfGeneratedCity, GroundIsStreetPlaneThenPatchSurfaces) {
    const CityMesh& m = *mesh_;
    const City& c = *city_;
    glm::vec2 lo(1e30f), hi(-1e30f);
    int patchVertices = 0;
    for (uint32_t i = m.groundFirstIndex; i < m.groundFirstIndex + m.groundIndexCount; ++i) {
        const MeshVertex& v = m.vertices[m.indices[i]];
        EXPECT_EQ(v.building, kNoBuilding);
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
        if (v.surface == SurfaceClass::Street) {
            EXPECT_FLOAT_EQ(v.pos.z, -0.15f);
            lo = glm::min(lo, glm::vec2(v.pos));
            hi = glm::max(hi, glm::vec2(v.pos));
        } else {
            EXPECT_TRUE(v.surface == SurfaceClass::Block || v.surface == SurfaceClass::Park ||
                        v.surface == SurfaceClass::Square);
            EXPECT_EQ(v.pos.z, 0.0f);
            ++patchVertices;
        }
    }
    EXPECT_EQ(lo, c.bounds.min - glm::vec2(40.0f));
    EXPECT_EQ(hi, c.bounds.max + glm::vec2(40.0f));
    size_t expectedTriangles = 2;
    for (const Patch& p : c.patches) expectedTriangles += p.block.size() >= 3 ? p.block.size() - 2 : 0;
    EXPECT_EQ(m.groundIndexCount, 3 * expectedTriangles);
    EXPECT_GT(patchVertices, 0);
}

TEST_F(CityMeshOfGeneratedCity, EdgeCountsFollowRoofStyles) {
    const CityMesh& m = *mesh_;
    for (size_t i = 0; i < city_->buildings.size(); ++i) {
        const Building& b = city_->buildings[i];
        const uint32_t n = b.footprint.count;
        uint32_t expected = 3 * n;
        if (b.roof == RoofStyle::Gable) expected = 15;
        if (b.roof == RoofStyle::Hip) expected = 17;
        if (b.roof == RoofStyle::Pyramid) expected = 16;
        EXPECT_EQ(m.buildings[i].edgeCount, expected) << roofStyleName(b.roof);
    }
}

TEST_F(CityMeshOfGeneratedCity, EachBuiltPatchHasOneGeneralizedPrismAtItsMeanHeight) {
    const CityMesh& m = *mesh_;
    const City& c = *city_;
    std::vector<int> prisms(c.patches.size(), 0);
    for (size_t i = 0; i < m.buildings.size(); ++i) {
        const BuildingRange& r = m.buildings[i];
        ASSERT_LT(r.patch, c.patches.size());
        if (r.trees) continue;  // a patch's trees: TreeGroupsFollowTheBuildings
        if (!r.generalized) {
            EXPECT_EQ(r.patch, c.buildings[i].patch);
            continue;
        }
        ++prisms[r.patch];
        const Patch& p = c.patches[r.patch];
        EXPECT_EQ(r.edgeCount, 3 * p.block.size());
        double mean = 0;
        for (uint32_t b = p.firstBuilding; b < p.firstBuilding + p.buildingCount; ++b)
            mean += c.buildings[b].height + 0.5 * roofRise(c.buildings[b]);
        mean /= p.buildingCount;
        float top = -1e30f;
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k)
            top = std::max(top, m.vertices[m.indices[k]].pos.z);
        EXPECT_NEAR(top, mean, 1e-3);
    }
    for (size_t p = 0; p < c.patches.size(); ++p) EXPECT_EQ(prisms[p], c.patches[p].buildingCount > 0 ? 1 : 0);
    ASSERT_EQ(m.patchCentres.size(), c.patches.size());
}

TEST_F(CityMeshOfGeneratedCity, TreeGroupsFollowTheBuildings) {
    const CityMesh& m = *mesh_;
    const City& c = *city_;
    size_t k = c.buildings.size();
    for (size_t p = 0; p < c.patches.size(); ++p) {
        const uint32_t trees = c.patches[p].treeCount;
        if (trees == 0) continue;
        ASSERT_LT(k, m.buildings.size());
        const BuildingRange& r = m.buildings[k];
        EXPECT_TRUE(r.trees);
        EXPECT_FALSE(r.generalized);
        EXPECT_EQ(r.patch, p);
        EXPECT_EQ(r.indexCount, kTreeIndices * trees);
        EXPECT_EQ(r.edgeCount, kTreeEdges * trees);
        for (uint32_t i = r.firstIndex; i < r.firstIndex + r.indexCount; ++i) {
            ASSERT_EQ(m.vertices[m.indices[i]].surface, SurfaceClass::Tree);
            ASSERT_EQ(m.vertices[m.indices[i]].building, k);
        }
        ++k;
    }
    EXPECT_GT(k, c.buildings.size()) << "the city has trees";
    for (; k < m.buildings.size(); ++k) EXPECT_TRUE(m.buildings[k].generalized && !m.buildings[k].trees);
    for (size_t b = 0; b < c.buildings.size(); ++b) EXPECT_FALSE(m.buildings[b].trees);
}

TEST_F(CityMeshOfGeneratedCity, BoundsEncloseEverything) {
    const CityMesh& m = *mesh_;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const MeshVertex& v : m.vertices) {
        lo = glm::min(lo, v.pos);
        hi = glm::max(hi, v.pos);
    }
    EXPECT_EQ(m.boundsMin, lo);
    EXPECT_EQ(m.boundsMax, hi);
    EXPECT_NEAR(m.boundsMax.z, city_->maxHeight, 1e-3f);
    EXPECT_FLOAT_EQ(m.boundsMin.z, -0.15f);
}
