// Trees of the synthetic city (depth cues of known size, paper section 2):
// deterministic, inside their parks and away from the park's edge, in rows
// on the pavements of arterials at the configured spacing, never on a
// carriageway, in a building or in a square; none when turned off.
#include "city/generator.hpp"
#include "city/geometry.hpp"
#include "city/trees.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

using namespace vedute::city;

namespace {

GeneratorConfig config(uint64_t buildings, uint64_t seed = 1) {
    GeneratorConfig cfg;
    cfg.buildings = buildings;
    cfg.seed = seed;
    return cfg;
}

const City& treeCity() {
    static const City c = generateCity(config(4000, 5));
    return c;
}

bool sameTree(const Tree& a, const Tree& b) {
    return a.pos == b.pos && a.height == b.height && a.crownRadius == b.crownRadius && a.patch == b.patch &&
           a.street == b.street;
}

std::vector<glm::dvec2> ringOf(const std::vector<glm::vec2>& v) { return {v.begin(), v.end()}; }

// Distance from p to the polygon's boundary.
double distanceToBoundary(glm::dvec2 p, const std::vector<glm::vec2>& poly) {
    double d = INFINITY;
    for (size_t k = 0; k < poly.size(); ++k)
        d = std::min(d, distancePointSegment(p, glm::dvec2(poly[k]), glm::dvec2(poly[(k + 1) % poly.size()])));
    return d;
}

size_t streetTreeCount(const City& c) {
    return size_t(std::count_if(c.trees.begin(), c.trees.end(), [](const Tree& t) { return t.street; }));
}

}  // namespace

TEST(CityTrees, SameConfigGivesTheSameTrees) {
    const City a = generateCity(config(3000, 7)), b = generateCity(config(3000, 7));
    ASSERT_EQ(a.trees.size(), b.trees.size());
    ASSERT_GT(a.trees.size(), 0u);
    for (size_t i = 0; i < a.trees.size(); ++i) ASSERT_TRUE(sameTree(a.trees[i], b.trees[i])) << "tree " << i;
    EXPECT_EQ(hashCity(a), hashCity(b));
}

TEST(CityTrees, DifferentSeedsGiveDifferentTrees) {
    const City a = generateCity(config(3000, 7)), b = generateCity(config(3000, 8));
    size_t same = 0;
    for (size_t i = 0; i < std::min(a.trees.size(), b.trees.size()); ++i) same += sameTree(a.trees[i], b.trees[i]);
    EXPECT_LT(same, a.trees.size() / 10);
}

TEST(CityTrees, TheHashSeesTheTrees) {
    const City& c = treeCity();
    City d = c;
    d.trees[d.trees.size() / 2].pos.x += 0.01f;
    EXPECT_NE(hashCity(d), hashCity(c));
    d = c;
    d.trees.pop_back();
    EXPECT_NE(hashCity(d), hashCity(c));
}

TEST(CityTrees, TreesLeaveTheRestOfTheCityAlone) {
    GeneratorConfig bare = config(4000, 5);
    bare.parkTreeDensity = 0.0f;
    bare.streetTreeSpacing = 0.0f;
    City without = generateCity(bare);
    EXPECT_TRUE(without.trees.empty());
    for (const Patch& p : without.patches) EXPECT_EQ(p.treeCount, 0u);
    // The same city once the trees (and their patch ranges) are taken away.
    City with = treeCity();
    with.trees.clear();
    for (Patch& p : with.patches) p.firstTree = p.treeCount = 0;
    EXPECT_EQ(hashCity(with), hashCity(without));
}

TEST(CityTrees, EachDensityTurnsItsKindOff) {
    GeneratorConfig noPark = config(4000, 5), noStreet = config(4000, 5);
    noPark.parkTreeDensity = 0.0f;
    noStreet.streetTreeSpacing = 0.0f;
    const City a = generateCity(noPark), b = generateCity(noStreet);
    EXPECT_EQ(streetTreeCount(a), a.trees.size());
    EXPECT_GT(a.trees.size(), 0u);
    EXPECT_EQ(streetTreeCount(b), 0u);
    EXPECT_GT(b.trees.size(), 0u);
    // Either kind off leaves the other exactly as it was.
    size_t ai = 0, bi = 0;
    for (const Tree& t : treeCity().trees) {
        const std::vector<Tree>& kind = t.street ? a.trees : b.trees;
        size_t& i = t.street ? ai : bi;
        ASSERT_LT(i, kind.size());
        ASSERT_TRUE(sameTree(kind[i++], t));
    }
    EXPECT_EQ(ai, a.trees.size());
    EXPECT_EQ(bi, b.trees.size());
}

TEST(CityTrees, PatchRangesHoldTheirTreesInOrder) {
    const City& c = treeCity();
    uint32_t next = 0;
    for (uint32_t p = 0; p < c.patches.size(); ++p) {
        const Patch& patch = c.patches[p];
        EXPECT_EQ(patch.firstTree, next);
        for (uint32_t i = patch.firstTree; i < patch.firstTree + patch.treeCount; ++i) {
            ASSERT_EQ(c.trees[i].patch, p);
            if (!c.trees[i].street) {
                ASSERT_EQ(patch.kind, PatchKind::Park);
            }
        }
        next += patch.treeCount;
    }
    EXPECT_EQ(next, c.trees.size());
}

TEST(CityTrees, SizesAreKnown) {
    for (const Tree& t : treeCity().trees) {
        ASSERT_GE(t.height, kTreeMinHeight);
        ASSERT_LE(t.height, kTreeMaxHeight);
        ASSERT_GE(t.crownRadius, kTreeMinCrown);
        ASSERT_LE(t.crownRadius, kTreeMaxCrown);
    }
}

TEST(CityTrees, ParkTreesAreScatteredInsideTheirParkAwayFromItsEdge) {
    const City& c = treeCity();
    const GeneratorConfig cfg = config(4000, 5);
    double expected = 0.0;
    size_t parkTrees = 0, parks = 0;
    for (const Patch& p : c.patches) {
        if (p.kind != PatchKind::Park) continue;
        ++parks;
        const std::vector<glm::dvec2> block = ringOf(p.block);
        const SmallPolygon area = insetConvex(makeSmallPolygon(block), kParkTreeEdgeMargin);
        if (!area.empty()) expected += cfg.parkTreeDensity * signedArea(area.ring()) / 1e4;
        std::vector<glm::dvec2> mine;
        for (uint32_t i = p.firstTree; i < p.firstTree + p.treeCount; ++i) {
            const Tree& t = c.trees[i];
            if (t.street) continue;
            ASSERT_TRUE(pointInPolygon(glm::dvec2(t.pos), block));
            ASSERT_GE(distanceToBoundary(t.pos, p.block), kParkTreeEdgeMargin - 1e-3);
            for (glm::dvec2 q : mine) ASSERT_GE(glm::length(q - glm::dvec2(t.pos)), kParkTreeSpacing - 1e-3);
            mine.push_back(t.pos);
        }
        parkTrees += mine.size();
    }
    ASSERT_GT(parks, 2u);
    // 40 per hectare is far below what the spacing allows: (almost) every park reaches it.
    EXPECT_GE(double(parkTrees), 0.95 * expected);
    EXPECT_LE(double(parkTrees), expected + double(parks));
}

TEST(CityTrees, NoTreeStandsInABuildingOnACarriagewayOrInASquare) {
    const City& c = treeCity();
    for (const Tree& t : c.trees) {
        const glm::dvec2 p(t.pos);
        for (const Building& b : c.buildings)
            ASSERT_GE(distanceToFootprint(p, b.footprint), t.crownRadius + kCrownClearance - 1e-3)
                << "tree at " << t.pos.x << ", " << t.pos.y;
        for (const StreetEdge& s : c.streets) {
            const double carriageway = 0.5 * s.width - pavementWidth(s.width);
            ASSERT_GE(distancePointSegment(p, c.nodes[s.a].pos, c.nodes[s.b].pos), carriageway + 0.999);
        }
        for (const Patch& q : c.patches)
            if (q.kind == PatchKind::Square) {
                ASSERT_FALSE(pointInPolygon(p, ringOf(q.block)));
            }
    }
}

TEST(CityTrees, StreetTreesLineTheArterialsAtTheSpacing) {
    const City& c = treeCity();
    const double spacing = config(1).streetTreeSpacing;
    // Each street tree's row: the arterial (and side) at its row's offset.
    std::map<std::pair<size_t, int>, std::vector<double>> rows;
    for (const Tree& t : c.trees) {
        if (!t.street) continue;
        const glm::dvec2 p(t.pos);
        size_t best = c.streets.size();
        double bestError = 0.05;
        for (size_t s = 0; s < c.streets.size(); ++s) {
            const StreetEdge& e = c.streets[s];
            const double error = std::abs(distancePointSegment(p, c.nodes[e.a].pos, c.nodes[e.b].pos) -
                                          streetTreeOffset(e.width));
            if (e.arterial && error < bestError) {
                best = s;
                bestError = error;
            }
        }
        ASSERT_LT(best, c.streets.size()) << "a street tree off every arterial's tree line";
        const glm::dvec2 a = c.nodes[c.streets[best].a].pos, b = c.nodes[c.streets[best].b].pos;
        const glm::dvec2 d = glm::normalize(b - a);
        const double along = glm::dot(p - a, d);
        ASSERT_GT(along, 0.0);
        ASSERT_LT(along, glm::length(b - a));
        rows[{best, cross(d, p - a) > 0.0 ? 1 : -1}].push_back(along);
    }
    ASSERT_GT(rows.size(), 10u);
    size_t gaps = 0, regular = 0;
    for (auto& [row, at] : rows) {
        std::sort(at.begin(), at.end());
        for (size_t k = 1; k < at.size(); ++k) {
            const double steps = (at[k] - at[k - 1]) / spacing;
            ASSERT_GE(steps, 1.0 - 1e-3) << "trees closer than the spacing";
            ASSERT_NEAR(steps, std::round(steps), 2e-3) << "a gap not a whole number of spacings";
            ++gaps;
            regular += std::round(steps) == 1.0;
        }
    }
    EXPECT_GT(regular, gaps * 9 / 10);  // a tree is left out only where a building stands close
}
