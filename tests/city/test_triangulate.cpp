#include "city/polygon_triangulate.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using vedute::city::triangulatePolygon;
using vedute::city::triangulatePolygon2D;
using vedute::city::Triangulation;
using vedute::city::TriangulateStatus;

namespace {

struct Poly {
    std::vector<glm::dvec3> pts;
    std::vector<uint32_t> sizes;
    void ring(std::initializer_list<glm::dvec2> r, double z = 0.0) {
        for (glm::dvec2 p : r) pts.push_back(glm::dvec3(p, z));
        sizes.push_back(static_cast<uint32_t>(r.size()));
    }
};

double triArea3(const std::vector<glm::dvec3>& p, const Triangulation& t, size_t k) {
    return 0.5 * glm::length(glm::cross(p[t.triangles[k + 1]] - p[t.triangles[k]], p[t.triangles[k + 2]] - p[t.triangles[k]]));
}

double totalArea(const std::vector<glm::dvec3>& p, const Triangulation& t) {
    double a = 0.0;
    for (size_t k = 0; k + 2 < t.triangles.size(); k += 3) a += triArea3(p, t, k);
    return a;
}

// Every triangle counter-clockwise about `n` (non-negative signed area along n).
void expectCcwAbout(const std::vector<glm::dvec3>& p, const Triangulation& t, glm::dvec3 n) {
    for (size_t k = 0; k + 2 < t.triangles.size(); k += 3) {
        const glm::dvec3 c =
            glm::cross(p[t.triangles[k + 1]] - p[t.triangles[k]], p[t.triangles[k + 2]] - p[t.triangles[k]]);
        EXPECT_GT(glm::dot(c, n), 0.0) << "triangle " << k / 3;
    }
}

// Every interior edge shared by two triangles in opposite directions,
// boundary edges once: the triangles tile the polygon without folds.
void expectManifold(const Triangulation& t) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t k = 0; k + 2 < t.triangles.size(); k += 3)
        for (int e = 0; e < 3; ++e) ++directed[{t.triangles[k + e], t.triangles[k + (e + 1) % 3]}];
    for (const auto& [edge, count] : directed) EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
}

}  // namespace

TEST(Triangulate, Square) {
    Poly p;
    p.ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_EQ(t.triangles.size(), 6u);
    EXPECT_NEAR(totalArea(p.pts, t), 4.0, 1e-12);
    EXPECT_NEAR(t.area, 4.0, 1e-12);
    EXPECT_NEAR(t.normal.z, 1.0, 1e-12);
    expectCcwAbout(p.pts, t, {0, 0, 1});
}

TEST(Triangulate, LShape) {
    Poly p;
    p.ring({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_EQ(t.triangles.size(), 12u);  // n - 2 triangles
    EXPECT_NEAR(totalArea(p.pts, t), 5.0, 1e-12);
    expectCcwAbout(p.pts, t, {0, 0, 1});
    expectManifold(t);
}

TEST(Triangulate, OneHole) {
    Poly p;
    p.ring({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
    p.ring({{3, 3}, {3, 6}, {6, 6}, {6, 3}});  // clockwise, as CityJSON has it
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(totalArea(p.pts, t), 100.0 - 9.0, 1e-9);
    EXPECT_NEAR(t.area, 91.0, 1e-9);
    expectCcwAbout(p.pts, t, {0, 0, 1});
    // n + 2h - 2 triangles for a polygon with h holes.
    EXPECT_EQ(t.triangles.size(), 3u * (8 + 2 - 2));
}

TEST(Triangulate, TwoHolesEitherOrientation) {
    Poly p;
    p.ring({{0, 0}, {20, 0}, {20, 10}, {0, 10}});
    p.ring({{2, 2}, {2, 8}, {8, 8}, {8, 2}});      // clockwise
    p.ring({{12, 2}, {18, 2}, {18, 8}, {12, 8}});  // counter-clockwise: still a hole
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(totalArea(p.pts, t), 200.0 - 36.0 - 36.0, 1e-9);
    expectCcwAbout(p.pts, t, {0, 0, 1});
    EXPECT_EQ(t.triangles.size(), 3u * (12 + 4 - 2));
}

TEST(Triangulate, VerticalWallWithWindowIn3D) {
    // A wall in the plane y = 5 facing -y (outer ring counter-clockwise seen from -y).
    std::vector<glm::dvec3> pts = {{0, 5, 0}, {4, 5, 0}, {4, 5, 3}, {0, 5, 3},
                                   {1, 5, 1}, {1, 5, 2}, {2, 5, 2}, {2, 5, 1}};
    std::vector<uint32_t> sizes = {4, 4};
    const Triangulation t = triangulatePolygon(pts, sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(t.normal.y, -1.0, 1e-12);
    EXPECT_NEAR(totalArea(pts, t), 12.0 - 1.0, 1e-9);
    expectCcwAbout(pts, t, {0, -1, 0});
}

TEST(Triangulate, NonPlanarQuad) {
    Poly p;
    p.pts = {{0, 0, 0}, {1, 0, 0.1}, {1, 1, 0}, {0, 1, 0.1}};
    p.sizes = {4};
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_EQ(t.triangles.size(), 6u);
    EXPECT_GT(t.normal.z, 0.99);
    expectCcwAbout(p.pts, t, t.normal);
    EXPECT_NEAR(totalArea(p.pts, t), 1.0, 0.02);
}

TEST(Triangulate, DuplicateAndClosingPoints) {
    Poly p;
    // Repeated corners, a closing point equal to the first, a collinear point.
    p.ring({{0, 0}, {0, 0}, {2, 0}, {4, 0}, {4, 0}, {4, 3}, {0, 3}, {0, 0}});
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(totalArea(p.pts, t), 12.0, 1e-9);
    for (size_t k = 0; k + 2 < t.triangles.size(); k += 3) EXPECT_GT(triArea3(p.pts, t, k), 1e-9);
    for (uint32_t i : t.triangles) {
        EXPECT_NE(i, 1u);  // the duplicate is never used
        EXPECT_NE(i, 7u);  // nor the closing point
    }
}

TEST(Triangulate, DegenerateRings) {
    {
        Poly p;
        p.ring({{0, 0}, {1, 1}, {2, 2}, {3, 3}});  // collinear: zero area
        const Triangulation t = triangulatePolygon(p.pts, p.sizes);
        EXPECT_EQ(t.status, TriangulateStatus::Degenerate);
        EXPECT_TRUE(t.triangles.empty());
    }
    {
        Poly p;
        p.ring({{1, 1}, {1, 1}, {1, 1}});  // one point
        EXPECT_EQ(triangulatePolygon(p.pts, p.sizes).status, TriangulateStatus::Degenerate);
    }
    {
        Poly p;
        p.ring({{0, 0}, {1, 0}});
        EXPECT_EQ(triangulatePolygon(p.pts, p.sizes).status, TriangulateStatus::Degenerate);
    }
    {
        std::vector<glm::dvec3> pts = {{0, 0, 0}, {1, 0, 0}, {NAN, 1, 0}};
        std::vector<uint32_t> sizes = {3};
        EXPECT_EQ(triangulatePolygon(pts, sizes).status, TriangulateStatus::Degenerate);
    }
    EXPECT_EQ(triangulatePolygon({}, {}).status, TriangulateStatus::Degenerate);
}

TEST(Triangulate, ClockwiseInputKeepsItsWinding) {
    Poly p;
    p.ring({{0, 0}, {0, 2}, {3, 2}, {3, 0}});  // clockwise seen from +z: faces down
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(t.normal.z, -1.0, 1e-12);
    expectCcwAbout(p.pts, t, {0, 0, -1});  // counter-clockwise about its own normal
    EXPECT_NEAR(totalArea(p.pts, t), 6.0, 1e-12);
}

TEST(Triangulate, TwoDimensionalIsAlwaysCounterClockwise) {
    std::vector<glm::dvec2> cw = {{0, 0}, {0, 2}, {1, 2}, {1, 1}, {3, 1}, {3, 0}};  // clockwise L
    std::vector<uint32_t> sizes = {6};
    const Triangulation t = triangulatePolygon2D(cw, sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(t.normal.z, 1.0, 1e-12);
    std::vector<glm::dvec3> p3;
    for (auto p : cw) p3.push_back(glm::dvec3(p, 0.0));
    expectCcwAbout(p3, t, {0, 0, 1});
    EXPECT_NEAR(totalArea(p3, t), 4.0, 1e-12);
}

TEST(Triangulate, LargeOffsetCoordinates) {
    // National-grid coordinates: exact in double relative to the first point.
    const glm::dvec2 o(85000.123, 446000.456);
    Poly p;
    p.ring({o + glm::dvec2(0, 0), o + glm::dvec2(0.5, 0), o + glm::dvec2(0.5, 0.25), o + glm::dvec2(0, 0.25)}, 12.0);
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(totalArea(p.pts, t), 0.125, 1e-9);
}

TEST(Triangulate, ManyCornersWithHolesUsesHashedPath) {
    // A 200-gon with 5 square holes (over 80 points: z-order hashed ear tests).
    Poly p;
    const int n = 200;
    std::vector<glm::dvec2> outer;
    double circle = 0.0;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / n;
        outer.push_back({100.0 * std::cos(a), 100.0 * std::sin(a)});
    }
    for (int i = 0; i < n; ++i) circle += 0.5 * (outer[i].x * outer[(i + 1) % n].y - outer[(i + 1) % n].x * outer[i].y);
    for (auto q : outer) p.pts.push_back(glm::dvec3(q, 0));
    p.sizes.push_back(n);
    for (int h = 0; h < 5; ++h) {
        const double x = -60.0 + 25.0 * h;
        p.ring({{x, -5}, {x, 5}, {x + 10, 5}, {x + 10, -5}});
    }
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_NEAR(totalArea(p.pts, t), circle - 5 * 100.0, 1e-6);
    expectCcwAbout(p.pts, t, {0, 0, 1});
    expectManifold(t);
}

TEST(Triangulate, SelfIntersectingRingDoesNotHang) {
    Poly p;
    p.ring({{0, 0}, {2, 2}, {2, 0}, {0, 2}});  // a bow tie
    const Triangulation t = triangulatePolygon(p.pts, p.sizes);
    // Its Newell area is zero: reported, never an endless loop.
    EXPECT_NE(t.status, TriangulateStatus::Ok);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    for (int trial = 0; trial < 50; ++trial) {  // random (mostly self-intersecting) rings
        Poly r;
        std::vector<glm::dvec2> ring(12);
        for (auto& q : ring) q = {u(rng), u(rng)};
        for (auto q : ring) r.pts.push_back(glm::dvec3(q, 0));
        r.sizes = {12};
        const Triangulation rt = triangulatePolygon(r.pts, r.sizes);
        for (uint32_t i : rt.triangles) EXPECT_LT(i, 12u);
    }
}

TEST(Triangulate, NoSliversWhereAVertexLiesOnADiagonal) {
    // A real OSM footprint (Hamburg, way 561305392, in local metres): vertex 7
    // lies within 1e-10 m of the diagonal 2-6. Ear clipping alone makes a
    // zero-height triangle there; it must be flipped away, not dropped
    // (dropping it opens a crack in the extruded solid).
    std::vector<glm::dvec2> ring = {{-348.66428116241548, 322.61241608450501}, {-351.15369990305015, 323.7253908009663},
                                    {-354.31181889042762, 316.7247798362913},  {-356.11929579523667, 317.53725137905496},
                                    {-362.70698634542532, 302.95728259847374}, {-356.1325373842019, 300.00789960032586},
                                    {-349.54484683401324, 314.58786838169794}, {-351.82902094439316, 315.61180512062083}};
    std::vector<uint32_t> sizes = {8};
    const Triangulation t = triangulatePolygon2D(ring, sizes);
    EXPECT_EQ(t.status, TriangulateStatus::Ok);
    EXPECT_EQ(t.triangles.size(), 3u * 6);
    std::vector<glm::dvec3> p3;
    for (auto p : ring) p3.push_back(glm::dvec3(p, 0.0));
    expectCcwAbout(p3, t, {0, 0, 1});
    expectManifold(t);
    // Every triangle has a well-defined normal (height above 1e-6 of its longest side).
    for (size_t k = 0; k + 2 < t.triangles.size(); k += 3) {
        const glm::dvec3 a = p3[t.triangles[k]], b = p3[t.triangles[k + 1]], c = p3[t.triangles[k + 2]];
        const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
        EXPECT_GT(2.0 * triArea3(p3, t, k) / longest, 1e-6 * longest);
    }
    EXPECT_NEAR(t.triangleArea, t.area, 1e-9 * t.area);
}
