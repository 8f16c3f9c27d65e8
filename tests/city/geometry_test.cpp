#include "city/geometry.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <array>
#include <vector>

using namespace vedute::city;

namespace {

SmallPolygon square(double size, uint8_t tag = 1) {
    const std::array<glm::dvec2, 4> ring{{{0, 0}, {size, 0}, {size, size}, {0, size}}};
    return makeSmallPolygon(ring, tag);
}

// Smallest distance from any vertex of `poly` to the infinite line through a, b.
double minLineDistance(const SmallPolygon& poly, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = glm::normalize(b - a);
    double m = 1e30;
    for (int i = 0; i < poly.count; ++i) m = std::min(m, std::abs(cross(d, poly.pts[i] - a)));
    return m;
}

}  // namespace

TEST(CityGeometry, SignedAreaFollowsOrientation) {
    const std::vector<glm::vec2> ccw{{0, 0}, {2, 0}, {2, 3}, {0, 3}};
    const std::vector<glm::vec2> cw(ccw.rbegin(), ccw.rend());
    EXPECT_DOUBLE_EQ(signedArea(ccw), 6.0);
    EXPECT_DOUBLE_EQ(signedArea(cw), -6.0);
}

TEST(CityGeometry, PointInPolygonHandlesConcaveRings) {
    const std::vector<glm::vec2> l{{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}};
    EXPECT_TRUE(pointInPolygon(glm::vec2(2, 8), l));
    EXPECT_TRUE(pointInPolygon(glm::vec2(8, 2), l));
    EXPECT_FALSE(pointInPolygon(glm::vec2(8, 8), l));  // in the notch
    EXPECT_FALSE(pointInPolygon(glm::vec2(-1, 2), l));
}

TEST(CityGeometry, ConvexityTest) {
    const std::vector<glm::vec2> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const std::vector<glm::vec2> cw(sq.rbegin(), sq.rend());
    const std::vector<glm::vec2> l{{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}};
    const std::vector<glm::vec2> straight{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}};
    EXPECT_TRUE(isConvex(sq));
    EXPECT_FALSE(isConvex(cw));
    EXPECT_FALSE(isConvex(l));
    EXPECT_TRUE(isConvex(straight));
}

TEST(CityGeometry, InsetSquareByOneDistance) {
    const SmallPolygon in = insetConvex(square(10), 1.0);
    ASSERT_EQ(in.count, 4);
    EXPECT_NEAR(signedArea(in.ring()), 64.0, 1e-9);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(in.tags[i], 1);
}

TEST(CityGeometry, InsetByPerEdgeDistances) {
    const std::array<double, 4> d{1.0, 2.0, 3.0, 4.0};
    const SmallPolygon sq = square(20);
    const SmallPolygon in = insetConvex(sq, d);
    ASSERT_EQ(in.count, 4);
    EXPECT_NEAR(signedArea(in.ring()), (20.0 - 2.0 - 4.0) * (20.0 - 1.0 - 3.0), 1e-9);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(minLineDistance(in, sq.pts[i], sq.pts[(i + 1) % 4]), d[i], 1e-9);
}

TEST(CityGeometry, InsetWithNearCollinearEdgesStaysConvex) {
    // A merged block: two almost collinear edges meet at (50, 0.001).
    const std::array<glm::dvec2, 5> ring{{{0, 0}, {50, 0.001}, {100, 0}, {100, 60}, {0, 60}}};
    const SmallPolygon poly = makeSmallPolygon(ring, 1);
    const SmallPolygon in = insetConvex(poly, 6.0);
    ASSERT_FALSE(in.empty());
    EXPECT_TRUE(isConvex(in.ring()));
    for (int i = 0; i < poly.count; ++i)
        EXPECT_GE(minLineDistance(in, poly.pts[i], poly.pts[(i + 1) % poly.count]), 6.0 - 1e-9);
    EXPECT_NEAR(signedArea(in.ring()), 88.0 * 48.0, 1.0);
    // No vertex shoots off: everything stays inside the original.
    for (int i = 0; i < in.count; ++i) EXPECT_TRUE(pointInPolygon(in.pts[i], poly.ring()));
}

TEST(CityGeometry, InsetDropsAVanishingEdge) {
    // A short edge (the cut-off corner) disappears under a large inset.
    const std::array<glm::dvec2, 5> ring{{{0, 0}, {20, 0}, {20, 19}, {19, 20}, {0, 20}}};
    const SmallPolygon in = insetConvex(makeSmallPolygon(ring), 5.0);
    ASSERT_EQ(in.count, 4);
    EXPECT_NEAR(signedArea(in.ring()), 100.0, 1e-9);
}

TEST(CityGeometry, InsetCanVanish) { EXPECT_TRUE(insetConvex(square(10), 6.0).empty()); }

TEST(CityGeometry, SplitConvexKeepsAreaAndTagsTheCut) {
    const SmallPolygon sq = square(10, 1);
    SmallPolygon back, front;
    splitConvex(sq, {3, 0}, {1, 0}, back, front, 0);
    EXPECT_NEAR(signedArea(back.ring()), 30.0, 1e-9);
    EXPECT_NEAR(signedArea(front.ring()), 70.0, 1e-9);
    int cutEdges = 0;
    for (int i = 0; i < front.count; ++i) {
        const glm::dvec2 a = front.pts[i], b = front.pts[(i + 1) % front.count];
        if (a.x == 3.0 && b.x == 3.0) {
            ++cutEdges;
            EXPECT_EQ(front.tags[i], 0);
        } else {
            EXPECT_EQ(front.tags[i], 1);
        }
    }
    EXPECT_EQ(cutEdges, 1);
}

TEST(CityGeometry, DistancePointSegment) {
    EXPECT_DOUBLE_EQ(distancePointSegment({5, 3}, {0, 0}, {10, 0}), 3.0);
    EXPECT_DOUBLE_EQ(distancePointSegment({13, 4}, {0, 0}, {10, 0}), 5.0);
    EXPECT_DOUBLE_EQ(distancePointSegment({1, 1}, {2, 2}, {2, 2}), std::sqrt(2.0));
}

namespace {
double triangleArea(const std::vector<glm::vec2>& p, const std::vector<uint32_t>& t, size_t k) {
    const glm::dvec2 a = p[t[k]], b = p[t[k + 1]], c = p[t[k + 2]];
    return 0.5 * cross(b - a, c - a);
}
}  // namespace

TEST(CityGeometry, TriangulateLShape) {
    const std::vector<glm::vec2> l{{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}};
    std::vector<uint32_t> tris;
    ASSERT_TRUE(triangulate(l, tris, 100));
    ASSERT_EQ(tris.size(), 12u);
    for (uint32_t& i : tris) {
        ASSERT_GE(i, 100u);
        i -= 100;
    }
    double sum = 0.0;
    for (size_t k = 0; k < tris.size(); k += 3) {
        const double a = triangleArea(l, tris, k);
        EXPECT_GT(a, 0.0);
        sum += a;
    }
    EXPECT_NEAR(sum, 75.0, 1e-9);  // no triangle covers the notch
}

TEST(CityGeometry, TriangulateClockwiseGivesCounterClockwiseTriangles) {
    const std::vector<glm::vec2> cw{{0, 10}, {5, 10}, {5, 5}, {10, 5}, {10, 0}, {0, 0}};
    std::vector<uint32_t> tris;
    ASSERT_TRUE(triangulate(cw, tris));
    double sum = 0.0;
    for (size_t k = 0; k < tris.size(); k += 3) {
        EXPECT_GT(triangleArea(cw, tris, k), 0.0);
        sum += triangleArea(cw, tris, k);
    }
    EXPECT_NEAR(sum, 75.0, 1e-9);
}

TEST(CityGeometry, PolygonsIntersect) {
    const std::vector<glm::vec2> a{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    const std::vector<glm::vec2> overlapping{{3, 3}, {6, 3}, {6, 6}, {3, 6}};
    const std::vector<glm::vec2> apart{{5, 0}, {6, 0}, {6, 1}, {5, 1}};
    const std::vector<glm::vec2> inside{{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    const std::vector<glm::vec2> touching{{4, 0}, {5, 0}, {5, 1}, {4, 1}};
    EXPECT_TRUE(polygonsIntersect(a, overlapping));
    EXPECT_FALSE(polygonsIntersect(a, apart));
    EXPECT_TRUE(polygonsIntersect(a, inside));
    EXPECT_TRUE(polygonsIntersect(inside, a));
    EXPECT_TRUE(polygonsIntersect(a, touching));
}
