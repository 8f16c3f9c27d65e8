#include "city/generator.hpp"

#include "city/geometry.hpp"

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

// Cities are generated once per (size, seed) and shared by the tests.
const City& cityOf(uint64_t buildings, uint64_t seed = 1) {
    static std::map<std::pair<uint64_t, uint64_t>, City> cache;
    auto it = cache.find({buildings, seed});
    if (it == cache.end()) it = cache.emplace(std::make_pair(buildings, seed), generateCity(config(buildings, seed))).first;
    return it->second;
}

std::span<const glm::vec2> ring(const Footprint& f) { return {f.begin(), f.count}; }

uint64_t nodePair(uint32_t a, uint32_t b) { return (uint64_t{std::min(a, b)} << 32) | std::max(a, b); }

std::map<uint64_t, const StreetEdge*> streetsByNodes(const City& c) {
    std::map<uint64_t, const StreetEdge*> m;
    for (const StreetEdge& e : c.streets) m[nodePair(e.a, e.b)] = &e;
    return m;
}

// Share of each roof style among the ordinary (non-landmark) buildings.
std::array<double, kRoofStyleCount> roofShares(const City& c) {
    std::array<double, kRoofStyleCount> share{};
    double counted = 0.0;
    for (const Building& b : c.buildings) {
        if (b.landmark) continue;  // landmarks get tower roofs of their own
        share[static_cast<int>(b.roof)] += 1.0;
        counted += 1.0;
    }
    for (double& s : share) s /= counted;
    return share;
}

double distanceFromCentre(const City& c, const Patch& p) {
    return glm::length(centroid(std::span<const glm::vec2>(p.outline)) - glm::dvec2(c.centre));
}

}  // namespace

TEST(CityGenerator, SameSeedGivesTheSameCity) {
    EXPECT_EQ(hashCity(generateCity(config(3000, 7))), hashCity(generateCity(config(3000, 7))));
}

TEST(CityGenerator, DifferentSeedsGiveDifferentCities) {
    EXPECT_NE(hashCity(cityOf(5000, 1)), hashCity(cityOf(5000, 2)));
}

TEST(CityGenerator, ExactBuildingCount) {
    for (uint64_t n : {1u, 2u, 10u, 5000u, 20000u}) {
        const City& c = cityOf(n);
        EXPECT_EQ(c.buildings.size(), n);
        uint64_t inPatches = 0;
        for (const Patch& p : c.patches) inPatches += p.buildingCount;
        EXPECT_EQ(inPatches, n);
    }
}

TEST(CityGenerator, ExactBuildingCountForUnusualBlockAndLotSizes) {
    struct Case {
        float blockSize, streetWidth, arterialWidth, lotWidth, lotDepth;
    };
    // Tiny blocks with deep lots (the first grid guess is too small and must
    // grow), one building per block, strips of wide shallow lots, huge blocks.
    for (const Case& k : {Case{20, 4, 8, 8, 200}, Case{40, 8, 16, 8, 8}, Case{110, 12, 24, 500, 500},
                          Case{110, 12, 24, 100, 8}, Case{2000, 12, 24, 16, 28}}) {
        GeneratorConfig cfg = config(1500);
        cfg.blockSize = k.blockSize;
        cfg.streetWidth = k.streetWidth;
        cfg.arterialWidth = k.arterialWidth;
        cfg.lotWidth = k.lotWidth;
        cfg.lotDepth = k.lotDepth;
        EXPECT_EQ(generateCity(cfg).buildings.size(), 1500u) << "blockSize " << k.blockSize << " lots " << k.lotWidth
                                                             << "x" << k.lotDepth;
    }
}

TEST(CityGenerator, PatchBuildingRangesAreContiguous) {
    const City& c = cityOf(5000);
    uint32_t next = 0;
    for (size_t p = 0; p < c.patches.size(); ++p) {
        const Patch& patch = c.patches[p];
        EXPECT_EQ(patch.firstBuilding, next);
        for (uint32_t i = patch.firstBuilding; i < patch.firstBuilding + patch.buildingCount; ++i)
            ASSERT_EQ(c.buildings[i].patch, p);
        next += patch.buildingCount;
    }
    EXPECT_EQ(next, c.buildings.size());
}

TEST(CityGenerator, FootprintsAreCounterClockwiseRectanglesOrLShapes) {
    const City& c = cityOf(5000);
    int lShapes = 0;
    for (const Building& b : c.buildings) {
        ASSERT_TRUE(b.footprint.count == 4 || b.footprint.count == 6);
        lShapes += b.footprint.count == 6;
        EXPECT_GT(signedArea(ring(b.footprint)), 16.0);
        for (int i = 0; i < b.footprint.count; ++i) {  // every corner a right angle
            const glm::vec2 d0 = glm::normalize(b.footprint[i] - b.footprint[(i + b.footprint.count - 1) % b.footprint.count]);
            const glm::vec2 d1 = glm::normalize(b.footprint[(i + 1) % b.footprint.count] - b.footprint[i]);
            EXPECT_NEAR(glm::dot(d0, d1), 0.0f, 1e-3f);
        }
    }
    EXPECT_GT(lShapes, 0);
}

TEST(CityGenerator, FootprintsDoNotOverlapWithinAPatch) {
    const City& c = cityOf(5000);
    for (const Patch& p : c.patches)
        for (uint32_t i = p.firstBuilding; i < p.firstBuilding + p.buildingCount; ++i)
            for (uint32_t j = i + 1; j < p.firstBuilding + p.buildingCount; ++j)
                ASSERT_FALSE(polygonsIntersect(ring(c.buildings[i].footprint), ring(c.buildings[j].footprint)))
                    << "buildings " << i << " and " << j;
}

TEST(CityGenerator, FootprintsLieInsideTheirBlock) {
    const City& c = cityOf(5000);
    for (const Building& b : c.buildings) {
        const std::vector<glm::vec2>& block = c.patches[b.patch].block;
        for (glm::vec2 p : b.footprint) ASSERT_TRUE(pointInPolygon(p, block));
        // No footprint edge crosses the block boundary either.
        for (int i = 0; i < b.footprint.count; ++i)
            for (size_t k = 0; k < block.size(); ++k)
                ASSERT_FALSE(segmentsIntersect(b.footprint[i], b.footprint[(i + 1) % b.footprint.count], block[k],
                                               block[(k + 1) % block.size()]));
    }
}

TEST(CityGenerator, FootprintsKeepHalfTheStreetWidthFromStreetCentreLines) {
    const City& c = cityOf(5000);
    const auto streets = streetsByNodes(c);
    for (const Patch& p : c.patches) {
        for (size_t k = 0; k < p.nodes.size(); ++k) {
            const auto it = streets.find(nodePair(p.nodes[k], p.nodes[(k + 1) % p.nodes.size()]));
            ASSERT_NE(it, streets.end());
            const glm::dvec2 a = c.nodes[p.nodes[k]].pos, bEnd = c.nodes[p.nodes[(k + 1) % p.nodes.size()]].pos;
            const double half = 0.5 * it->second->width;
            for (uint32_t i = p.firstBuilding; i < p.firstBuilding + p.buildingCount; ++i) {
                const Footprint& f = c.buildings[i].footprint;
                for (int v = 0; v < f.count; ++v) {
                    ASSERT_GE(distancePointSegment(f[v], a, bEnd), half - 1e-3);
                    // The street's end points keep clear of the footprint's edges too.
                    ASSERT_GE(distancePointSegment(a, f[v], f[(v + 1) % f.count]), half - 1e-3);
                }
            }
        }
    }
}

TEST(CityGenerator, HeightsArePositiveWholeFloors) {
    const City& c = cityOf(5000);
    for (const Building& b : c.buildings) {
        ASSERT_GT(b.height, 0.0f);
        const float floors = b.height / b.floorHeight;
        EXPECT_GE(floors, 1.0f - 1e-4f);
        EXPECT_NEAR(floors, std::round(floors), 1e-4f);
        EXPECT_FLOAT_EQ(b.floorHeight, GeneratorConfig{}.floorHeight);
    }
}

TEST(CityGenerator, BuildingsAreTallerAtTheCentre) {
    const City& c = cityOf(20000);
    float radius = 0.0f;
    for (const Building& b : c.buildings) radius = std::max(radius, glm::length(b.footprint[0] - c.centre));
    double inner = 0.0, outer = 0.0;
    int innerCount = 0, outerCount = 0;
    for (const Building& b : c.buildings) {
        const float r = glm::length(b.footprint[0] - c.centre) / radius;
        if (r < 0.2f) inner += b.height, ++innerCount;
        if (r > 0.8f) outer += b.height, ++outerCount;
    }
    ASSERT_GT(innerCount, 0);
    ASSERT_GT(outerCount, 0);
    EXPECT_GT(inner / innerCount, 2.5 * outer / outerCount);
    EXPECT_GT(inner / innerCount, 0.5 * GeneratorConfig{}.centreHeight);
    EXPECT_LT(outer / outerCount, 2.0 * GeneratorConfig{}.edgeHeight);
}

TEST(CityGenerator, RoofStylesFollowTheMixWithinThreePoints) {
    const City& c = cityOf(20000);
    const auto mix = GeneratorConfig{}.roofMix;
    const double sum = mix[0] + mix[1] + mix[2] + mix[3];
    const auto share = roofShares(c);
    for (int s = 0; s < kRoofStyleCount; ++s)
        EXPECT_NEAR(share[s], mix[s] / sum, 0.03) << roofStyleName(static_cast<RoofStyle>(s));
}

TEST(CityGenerator, SkewedRoofMixIsHonoured) {
    GeneratorConfig cfg = config(3000);
    cfg.roofMix = {0.0f, 0.0f, 1.0f, 0.0f};  // gable only
    const City c = generateCity(cfg);
    for (const Building& b : c.buildings) {
        EXPECT_EQ(b.roof, RoofStyle::Gable);
        EXPECT_EQ(b.footprint.count, 4);  // L-shapes are flat-roofed only
    }
    cfg.roofMix = {3.0f, 0.0f, 0.0f, 1.0f};  // flat and pyramid, 3:1
    const auto share = roofShares(generateCity(cfg));
    EXPECT_NEAR(share[0], 0.75, 0.03);
    EXPECT_NEAR(share[3], 0.25, 0.03);
    EXPECT_EQ(share[1] + share[2], 0.0);
}

TEST(CityGenerator, LShapesAreFlatRoofedAtAboutTheirFraction) {
    const City& c = cityOf(20000);
    int flat = 0, lShapes = 0;
    for (const Building& b : c.buildings) {
        if (b.footprint.count == 6) {
            EXPECT_EQ(b.roof, RoofStyle::Flat);
            ++lShapes;
        }
        flat += !b.landmark && b.roof == RoofStyle::Flat;
    }
    // Some lots are too small for a notch, so a little below lShapeFraction.
    const double share = double(lShapes) / flat;
    EXPECT_LE(share, GeneratorConfig{}.lShapeFraction + 0.03);
    EXPECT_GE(share, GeneratorConfig{}.lShapeFraction - 0.15);
}

TEST(CityGenerator, PitchesMatchTheirRoofStyle) {
    const City& c = cityOf(5000);
    for (const Building& b : c.buildings) {
        if (b.landmark) continue;
        switch (b.roof) {
            case RoofStyle::Flat: EXPECT_EQ(b.roofPitchDeg, 0.0f); break;
            case RoofStyle::Gable:
            case RoofStyle::Pyramid:
                EXPECT_GE(b.roofPitchDeg, 30.0f);
                EXPECT_LE(b.roofPitchDeg, 45.0f);
                break;
            case RoofStyle::Hip:
                EXPECT_GE(b.roofPitchDeg, 25.0f);
                EXPECT_LE(b.roofPitchDeg, 35.0f);
                break;
        }
    }
}

TEST(CityGenerator, AxisRunsAlongTheLongerSide) {
    const City& c = cityOf(5000);
    for (const Building& b : c.buildings) {
        EXPECT_NEAR(glm::length(b.axis), 1.0f, 1e-5f);
        if (b.footprint.count != 4) continue;
        const glm::vec2 e0 = b.footprint[1] - b.footprint[0], e1 = b.footprint[2] - b.footprint[1];
        const glm::vec2 longer = glm::length(e0) >= glm::length(e1) ? e0 : e1;
        EXPECT_NEAR(std::abs(glm::dot(glm::normalize(longer), b.axis)), 1.0f, 1e-4f);
    }
}

TEST(CityGenerator, LandmarksAreFewTallAndTowerRoofed) {
    for (uint64_t n : {1u, 20000u}) {
        const City& c = cityOf(n);
        const GeneratorConfig cfg;
        const size_t expected = std::max<size_t>(1, static_cast<size_t>(std::llround(double(n) * cfg.landmarkRate)));
        size_t landmarks = 0;
        for (const Building& b : c.buildings) {
            if (!b.landmark) continue;
            ++landmarks;
            EXPECT_TRUE(b.roof == RoofStyle::Pyramid || b.roof == RoofStyle::Hip);
            EXPECT_EQ(b.footprint.count, 4);
            EXPECT_GE(b.roofPitchDeg, 50.0f);
            // Taller than the ordinary buildings of its patch.
            const Patch& p = c.patches[b.patch];
            for (uint32_t i = p.firstBuilding; i < p.firstBuilding + p.buildingCount; ++i)
                if (!c.buildings[i].landmark) {
                    EXPECT_GT(b.height, c.buildings[i].height);
                }
        }
        EXPECT_EQ(landmarks, expected) << n << " buildings";
    }
}

TEST(CityGenerator, ParksAndSquaresHaveNoBuildings) {
    const City& c = cityOf(20000);
    int parks = 0, squares = 0;
    double parkDistance = 0.0, squareDistance = 0.0;
    for (const Patch& p : c.patches) {
        if (p.kind == PatchKind::Block) continue;
        EXPECT_EQ(p.buildingCount, 0u);
        (p.kind == PatchKind::Park ? parkDistance : squareDistance) += distanceFromCentre(c, p);
        ++(p.kind == PatchKind::Park ? parks : squares);
    }
    ASSERT_GT(parks, 0);
    ASSERT_GT(squares, 0);
    // Squares crowd the centre; parks are spread evenly.
    EXPECT_LT(squareDistance / squares, 0.9 * parkDistance / parks);  // 0.75 in theory
}

TEST(CityGenerator, PatchesAreFacesOfTheStreetGraph) {
    const City& c = cityOf(5000);
    const auto streets = streetsByNodes(c);
    std::map<uint64_t, int> uses;
    for (const Patch& p : c.patches) {
        ASSERT_GE(p.nodes.size(), 3u);
        ASSERT_EQ(p.nodes.size(), p.outline.size());
        EXPECT_GT(signedArea(p.outline), 0.0);  // counter-clockwise
        for (size_t k = 0; k < p.nodes.size(); ++k) {
            ASSERT_LT(p.nodes[k], c.nodes.size());
            EXPECT_EQ(p.outline[k], glm::vec2(c.nodes[p.nodes[k]].pos));
            const uint64_t e = nodePair(p.nodes[k], p.nodes[(k + 1) % p.nodes.size()]);
            EXPECT_TRUE(streets.count(e)) << "outline step is not a street";
            ++uses[e];
        }
    }
    // A street borders one or two patches; every kept street borders one.
    for (const StreetEdge& e : c.streets) {
        const int u = uses[nodePair(e.a, e.b)];
        EXPECT_GE(u, 1);
        EXPECT_LE(u, 2);
    }
}

TEST(CityGenerator, StreetsAreValidAndArterialsWider) {
    const City& c = cityOf(5000);
    const GeneratorConfig cfg;
    int arterials = 0;
    for (const StreetEdge& e : c.streets) {
        ASSERT_LT(e.a, c.nodes.size());
        ASSERT_LT(e.b, c.nodes.size());
        EXPECT_NE(e.a, e.b);
        EXPECT_FLOAT_EQ(e.width, e.arterial ? cfg.arterialWidth : cfg.streetWidth);
        arterials += e.arterial;
    }
    EXPECT_GT(arterials, 0);
    EXPECT_LT(arterials, static_cast<int>(c.streets.size()) / 2);
}

TEST(CityGenerator, BlocksAreConvexAndInsideTheirOutlines) {
    const City& c = cityOf(5000);
    int merged = 0;
    for (const Patch& p : c.patches) {
        if (p.block.empty()) continue;
        EXPECT_TRUE(isConvex(p.block, 1e-4));
        for (glm::vec2 v : p.block) EXPECT_TRUE(pointInPolygon(v, p.outline));
        merged += p.outline.size() > 4;
    }
    EXPECT_GT(merged, 0);  // some local streets were removed
}

TEST(CityGenerator, BoundsCentreAndMaxHeight) {
    const City& c = cityOf(5000);
    for (const Patch& p : c.patches)
        for (glm::vec2 v : p.outline) {
            EXPECT_GE(v.x, c.bounds.min.x);
            EXPECT_GE(v.y, c.bounds.min.y);
            EXPECT_LE(v.x, c.bounds.max.x);
            EXPECT_LE(v.y, c.bounds.max.y);
        }
    EXPECT_GT(c.centre.x, c.bounds.min.x);
    EXPECT_LT(c.centre.x, c.bounds.max.x);
    float top = 0.0f;
    for (const Building& b : c.buildings) top = std::max(top, b.height + roofRise(b));
    EXPECT_FLOAT_EQ(c.maxHeight, top);
}

TEST(CityGenerator, PatchesAreKeptNearestFirst) {
    const City& c = cityOf(5000);
    const double last = distanceFromCentre(c, c.patches.back());
    for (const Patch& p : c.patches) EXPECT_LE(distanceFromCentre(c, p), last + 0.05);
    EXPECT_LT(distanceFromCentre(c, c.patches.front()), GeneratorConfig{}.blockSize);
}

TEST(CityGenerator, ProgressIsReportedAndReachesOne) {
    std::vector<float> calls;
    generateCity(config(2000), [&](float f) { calls.push_back(f); });
    ASSERT_GE(calls.size(), 3u);
    EXPECT_LT(calls.size(), 200u);  // occasionally, not per building
    for (size_t i = 1; i < calls.size(); ++i) EXPECT_GE(calls[i], calls[i - 1]);
    EXPECT_GE(calls.front(), 0.0f);
    EXPECT_EQ(calls.back(), 1.0f);
}
