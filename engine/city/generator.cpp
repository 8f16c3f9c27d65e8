// generateCity(): street grid -> faces (patches) -> blocks -> lots ->
// buildings, nearest patches to the centre first, until exactly
// cfg.buildings buildings stand; then heights, landmarks and clean-up.
#include "city/generator.hpp"

#include "city/geometry.hpp"
#include "city/lots.hpp"
#include "city/random.hpp"
#include "city/roof_shape.hpp"
#include "city/street_grid.hpp"
#include "city/street_network.hpp"
#include "city/trees.hpp"
#include "core/error.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace vedute::city {
namespace {

constexpr double kSetback = 1.0;          // footprint to lot boundary, m (half the gap between buildings)
constexpr double kMaxFrontYard = 2.0;     // extra distance from the street, m
constexpr double kMinBuildingSide = 4.0;  // smaller rectangles are not built, m
constexpr double kMinLShapeSide = 9.0;    // an L needs room for its notch, m
constexpr double kGridMargin = 1.2;       // patches generated beyond the estimate
constexpr int kMaxGrowth = 4;             // a regrown grid side stays within 4x the estimate
constexpr int kMaxAttempts = 8;
// Landmarks: taller by this factor than their patch, with steep roofs.
constexpr float kLandmarkMinFactor = 2.0f, kLandmarkMaxFactor = 3.0f;
// Heights fall off as exp(-(r / (kFalloff R))^2) from the centre to the edge R.
constexpr double kFalloff = 0.35;
constexpr double kHeightSigma = 0.25;  // log-normal jitter of eave heights

constexpr uint64_t kPatchSalt = 0x7061746368ull;     // "patch"
constexpr uint64_t kHeightSalt = 0x686569676874ull;  // "height"
constexpr uint64_t kLandmarkSalt = 0x6c616e64ull;    // "land"
constexpr uint64_t kTreeSalt = 0x74726565ull;        // "tree"

// Progress that only moves forward (a regrown grid does not go back).
struct Reporter {
    const Progress& fn;
    float last = -1.0f;
    void operator()(float f) {
        if (fn && f > last) {
            last = f;
            fn(f);
        }
    }
};

// exp(x) from basic arithmetic only, so heights are bit-identical on every
// platform: (1 + x/4096)^4096 by twelve squarings (relative error < 0.5%
// for |x| < 4, which is plenty for shaping heights).
double portableExp(double x) {
    double y = 1.0 + std::clamp(x, -40.0, 10.0) / 4096.0;
    for (int i = 0; i < 12; ++i) y *= y;
    return y;
}

glm::vec2 toVec2(glm::dvec2 p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

// Rough buildings per patch of the grid, calibrated against the lot
// subdivision (a low guess only costs a regrown grid).
double estimateBuildingsPerPatch(const GeneratorConfig& cfg) {
    const double every = cfg.arterialEvery;
    const double meanWidth = (cfg.arterialWidth + (every - 1.0) * cfg.streetWidth) / every;
    const double inner = std::max(cfg.blockSize - meanWidth, 0.2 * cfg.blockSize);
    // Lots fill the block, or only a ring along the streets when the block
    // is much deeper than two lots (the inside becomes courtyards).
    const double byArea = inner * inner / (double{cfg.lotWidth} * cfg.lotDepth);
    const double byFrontage = 4.0 * inner / cfg.lotWidth;
    const double lots = std::max(1.0, 0.75 * std::min(byArea, byFrontage));
    return std::max(0.5, lots * (1.0 - cfg.parkFraction - cfg.squareFraction));
}

// An even grid side whose inscribed disc holds about `patches` patches.
int gridCellsFor(double patches) {
    const int cells = static_cast<int>(std::ceil(std::sqrt(patches * 4.0 / std::numbers::pi)));
    return std::max(2, cells + (cells & 1));
}

PatchKind choosePatchKind(const GeneratorConfig& cfg, Rng& rng, double distance, double radius) {
    // Squares are three times as likely at the centre as on average and
    // vanish towards the edge (the mean over the disc stays squareFraction).
    const double closeness = std::max(0.0, 1.0 - distance / radius);
    const double park = cfg.parkFraction;
    const double square = std::min(3.0 * cfg.squareFraction * closeness, 0.95 - park);
    const double x = rng.uniformDouble();
    if (x < park) return PatchKind::Park;
    if (x < park + square) return PatchKind::Square;
    return PatchKind::Block;
}

RoofStyle drawRoof(const std::array<double, kRoofStyleCount>& cumulative, Rng& rng) {
    const double x = rng.uniformDouble() * cumulative.back();
    for (int i = 0; i < kRoofStyleCount; ++i)
        if (x < cumulative[i]) return static_cast<RoofStyle>(i);
    return static_cast<RoofStyle>(kRoofStyleCount - 1);
}

float drawPitch(RoofStyle s, Rng& rng) {
    switch (s) {
        case RoofStyle::Gable: return rng.range(30.0f, 45.0f);
        case RoofStyle::Hip: return rng.range(25.0f, 35.0f);
        case RoofStyle::Pyramid: return rng.range(30.0f, 45.0f);
        case RoofStyle::Flat: break;
    }
    return 0.0f;
}

glm::vec2 footprintCentre(const Footprint& f) {
    glm::vec2 c(0.0f);
    for (glm::vec2 p : f) c += p;
    return c / static_cast<float>(std::max<int>(f.count, 1));
}

// Everything one generation attempt works with.
struct Generation {
    const GeneratorConfig& cfg;
    Reporter& report;
    City city;
    std::vector<uint32_t> patchFace;  // face of each kept patch
    std::array<double, kRoofStyleCount> roofCumulative{};
    std::vector<SmallPolygon> lots, lotStack;  // scratch

    Generation(const GeneratorConfig& c, Reporter& r) : cfg(c), report(r) {
        double sum = 0.0;
        for (int i = 0; i < kRoofStyleCount; ++i) roofCumulative[i] = sum += cfg.roofMix[i];
    }

    // Buildings on the lots of one block, until the city is full.
    void addBuildings(const SmallPolygon& block, uint32_t patchIndex, Rng& rng) {
        lots.clear();
        subdivideBlock(block, {cfg.lotWidth, cfg.lotDepth}, rng, lots, lotStack);
        for (const SmallPolygon& lot : lots) {
            if (city.buildings.size() >= cfg.buildings) return;
            const double frontYard = rng.range(0.0f, static_cast<float>(kMaxFrontYard));
            const double depth = cfg.lotDepth * rng.range(0.55f, 0.9f);
            LotRect r;
            if (!lotRectangle(lot, kSetback, frontYard, depth, kMinBuildingSide, r)) continue;

            Building b;
            b.roof = drawRoof(roofCumulative, rng);
            b.roofPitchDeg = drawPitch(b.roof, rng);
            const bool lShape = b.roof == RoofStyle::Flat && r.width() >= kMinLShapeSide &&
                                r.depth() >= kMinLShapeSide && rng.chance(cfg.lShapeFraction);
            if (lShape) {
                const double nw = r.width() * rng.range(0.35f, 0.6f), nd = r.depth() * rng.range(0.35f, 0.6f);
                b.footprint = lShapeFootprint(r, nw, nd, rng.chance(0.5f));
            } else {
                b.footprint = rectangleFootprint(r);
            }
            b.axis = toVec2(r.width() >= r.depth() ? r.u : r.v);
            b.floorHeight = cfg.floorHeight;
            b.height = cfg.floorHeight;  // set by assignHeights
            b.patch = patchIndex;
            city.buildings.push_back(b);
        }
    }

    // Patches nearest the centre first until the city holds cfg.buildings
    // buildings; false when the grid ran out of patches first.
    bool build(int cells) {
        const StreetGrid grid = buildStreetGrid(cfg, cells);
        report(0.03f);
        const FaceSet faces = extractFaces(grid.nodes, grid.streets);
        report(0.06f);

        std::vector<std::pair<double, uint32_t>> order(faces.size());
        std::vector<glm::dvec2> ring;
        for (uint32_t f = 0; f < faces.size(); ++f) {
            ring.clear();
            for (uint32_t n : faces.faceNodes(f)) ring.push_back(grid.nodes[n].pos);
            const glm::dvec2 d = centroid(std::span<const glm::dvec2>(ring)) - grid.centre;
            order[f] = {glm::dot(d, d), f};
        }
        std::sort(order.begin(), order.end());  // (distance, face): a total order

        const double patchesNeeded = static_cast<double>(cfg.buildings) / estimateBuildingsPerPatch(cfg);
        const double radius = cfg.blockSize * std::max(1.0, std::sqrt(patchesNeeded / std::numbers::pi));
        city.centre = toVec2(grid.centre);
        city.buildings.reserve(cfg.buildings);
        size_t nextReport = 0;
        const size_t reportStep = std::max<size_t>(1, cfg.buildings / 40);

        for (size_t rank = 0; rank < order.size() && city.buildings.size() < cfg.buildings; ++rank) {
            const uint32_t f = order[rank].second;
            const auto nodes = faces.faceNodes(f);
            const auto edges = faces.faceEdges(f);
            Patch patch;
            patch.nodes.assign(nodes.begin(), nodes.end());
            SmallPolygon outline;
            std::array<double, SmallPolygon::kCapacity> halfWidths{};
            for (size_t k = 0; k < nodes.size(); ++k) {
                patch.outline.push_back(toVec2(grid.nodes[nodes[k]].pos));
                if (outline.push(grid.nodes[nodes[k]].pos, kFrontage)) halfWidths[k] = 0.5 * grid.streets[edges[k]].width;
            }
            SmallPolygon block;
            if (outline.count == static_cast<int>(nodes.size())) block = insetConvex(outline, halfWidths);
            for (int k = 0; k < block.count; ++k) patch.block.push_back(toVec2(block.pts[k]));

            Rng rng(hashCombine(cfg.seed ^ kPatchSalt, rank));
            patch.kind = choosePatchKind(cfg, rng, std::sqrt(order[rank].first), radius);
            const auto patchIndex = static_cast<uint32_t>(city.patches.size());
            patch.firstBuilding = static_cast<uint32_t>(city.buildings.size());
            if (patch.kind == PatchKind::Block && !block.empty()) addBuildings(block, patchIndex, rng);
            patch.buildingCount = static_cast<uint32_t>(city.buildings.size()) - patch.firstBuilding;
            city.patches.push_back(std::move(patch));
            patchFace.push_back(f);

            if (city.buildings.size() >= nextReport) {
                report(0.06f + 0.8f * static_cast<float>(city.buildings.size()) / static_cast<float>(cfg.buildings));
                nextReport = city.buildings.size() + reportStep;
            }
        }
        if (city.buildings.size() < cfg.buildings) return false;

        assignHeights();
        report(0.9f);
        chooseLandmarks(faces, grid.streets.size());
        report(0.95f);
        plantTrees(grid, faces);  // after the landmarks: they may widen their footprints
        report(0.97f);
        keepUsedStreets(grid, faces);
        finish();
        return true;
    }

    // Eave heights: a smooth falloff from centreHeight to edgeHeight with
    // log-normal jitter, rounded to whole floors (at least one).
    void assignHeights() {
        double radius = cfg.blockSize;
        for (const Building& b : city.buildings)
            radius = std::max(radius, double{glm::length(footprintCentre(b.footprint) - city.centre)});
        for (size_t i = 0; i < city.buildings.size(); ++i) {
            Building& b = city.buildings[i];
            Rng rng(hashCombine(cfg.seed ^ kHeightSalt, i));
            const double t = glm::length(footprintCentre(b.footprint) - city.centre) / (kFalloff * radius);
            const double typical = cfg.edgeHeight + (double{cfg.centreHeight} - cfg.edgeHeight) * portableExp(-t * t);
            const double h = typical * portableExp(kHeightSigma * rng.normalish());
            const double floors = std::max(1.0, std::round(h / cfg.floorHeight));
            b.height = static_cast<float>(floors) * cfg.floorHeight;
        }
    }

    // Landmarks: big footprints near the centre, preferably facing a square,
    // at most one per patch while there are enough patches.
    void chooseLandmarks(const FaceSet& faces, size_t streetCount) {
        const size_t count = std::min<size_t>(
            city.buildings.size(),
            std::max<size_t>(1, static_cast<size_t>(std::llround(double(cfg.buildings) * cfg.landmarkRate))));

        std::vector<uint8_t> squareStreet(streetCount, 0);
        for (size_t p = 0; p < city.patches.size(); ++p)
            if (city.patches[p].kind == PatchKind::Square)
                for (uint32_t e : faces.faceEdges(patchFace[p])) squareStreet[e] = 1;

        double radius = cfg.blockSize;
        for (const Building& b : city.buildings)
            radius = std::max(radius, double{glm::length(footprintCentre(b.footprint) - city.centre)});

        struct Candidate {
            bool primary;  // the best of its patch
            double score;
            uint32_t building;
        };
        std::vector<Candidate> candidates(city.buildings.size());
        for (size_t p = 0; p < city.patches.size(); ++p) {
            const Patch& patch = city.patches[p];
            bool facesSquare = false;
            for (uint32_t e : faces.faceEdges(patchFace[p])) facesSquare = facesSquare || squareStreet[e];
            uint32_t best = patch.firstBuilding;
            for (uint32_t i = patch.firstBuilding; i < patch.firstBuilding + patch.buildingCount; ++i) {
                const Building& b = city.buildings[i];
                const double r = glm::length(footprintCentre(b.footprint) - city.centre) / (0.25 * radius);
                const double area = std::abs(signedArea(std::span<const glm::vec2>(b.footprint.begin(), b.footprint.count)));
                candidates[i] = {false, area * (facesSquare ? 3.0 : 1.0) / (1.0 + r * r), i};
                if (candidates[i].score > candidates[best].score) best = i;
            }
            if (patch.buildingCount > 0) candidates[best].primary = true;
        }
        auto better = [](const Candidate& a, const Candidate& b) {
            if (a.primary != b.primary) return a.primary;
            if (a.score != b.score) return a.score > b.score;
            return a.building < b.building;
        };
        std::nth_element(candidates.begin(), candidates.begin() + static_cast<ptrdiff_t>(count - 1), candidates.end(),
                         better);

        // Mean and tallest height of each patch before any landmark rises.
        std::vector<float> patchMean(city.patches.size(), 0.0f), patchMax(city.patches.size(), 0.0f);
        for (size_t p = 0; p < city.patches.size(); ++p) {
            const Patch& patch = city.patches[p];
            double sum = 0.0;
            for (uint32_t i = patch.firstBuilding; i < patch.firstBuilding + patch.buildingCount; ++i) {
                sum += city.buildings[i].height;
                patchMax[p] = std::max(patchMax[p], city.buildings[i].height);
            }
            if (patch.buildingCount) patchMean[p] = static_cast<float>(sum / patch.buildingCount);
        }
        for (size_t k = 0; k < count; ++k) {
            const uint32_t i = candidates[k].building;
            makeLandmark(i, patchMean[city.buildings[i].patch], patchMax[city.buildings[i].patch]);
        }
    }

    // Rises 2-3 times above its patch (and at least a floor above the
    // tallest neighbour) with a steep tower roof.
    void makeLandmark(uint32_t index, float neighbourHeight, float tallestNeighbour) {
        Building& b = city.buildings[index];
        Rng rng(hashCombine(cfg.seed ^ kLandmarkSalt, index));
        b.landmark = true;
        if (b.footprint.count != 4) {
            // An L becomes its bounding rectangle (the rectangle of its lot's
            // building site, so it still fits the lot).
            const glm::vec2 o = b.footprint[0];
            const glm::vec2 u = glm::normalize(b.footprint[1] - b.footprint[0]);
            const glm::vec2 v(-u.y, u.x);
            float u1 = 0.0f, v1 = 0.0f;
            for (glm::vec2 p : b.footprint) {
                u1 = std::max(u1, glm::dot(p - o, u));
                v1 = std::max(v1, glm::dot(p - o, v));
            }
            b.footprint.pts = {};
            b.footprint.pts[0] = o;
            b.footprint.pts[1] = o + u * u1;
            b.footprint.pts[2] = o + u * u1 + v * v1;
            b.footprint.pts[3] = o + v * v1;
            b.footprint.count = 4;
            b.axis = u1 >= v1 ? u : v;
        }
        // Towers and spires: pyramid or hip roofs where the mix has any, else
        // the building keeps its style (a flat-roofed tower, a steep gable).
        const float pyramid = cfg.roofMix[static_cast<int>(RoofStyle::Pyramid)];
        const float hip = cfg.roofMix[static_cast<int>(RoofStyle::Hip)];
        const float l0 = glm::length(b.footprint[1] - b.footprint[0]), l1 = glm::length(b.footprint[2] - b.footprint[1]);
        const bool squarish = std::max(l0, l1) < 1.4f * std::min(l0, l1);
        if (pyramid > 0.0f && (squarish || hip <= 0.0f))
            b.roof = RoofStyle::Pyramid;
        else if (hip > 0.0f)
            b.roof = RoofStyle::Hip;
        b.roofPitchDeg = b.roof == RoofStyle::Flat ? 0.0f : rng.range(50.0f, 65.0f);
        const float factor = rng.range(kLandmarkMinFactor, kLandmarkMaxFactor);
        const float own = std::round(b.height / b.floorHeight);
        const float floors = std::max({own + 2.0f, std::round(factor * neighbourHeight / b.floorHeight),
                                       std::round(tallestNeighbour / b.floorHeight) + 1.0f});
        b.height = floors * b.floorHeight;
    }

    // Park trees and street trees, patch by patch (each patch and kind its
    // own stream, so a larger city keeps the trees of its middle and either
    // kind turned off leaves the other as it was).
    void plantTrees(const StreetGrid& grid, const FaceSet& faces) {
        for (uint32_t p = 0; p < city.patches.size(); ++p) {
            Patch& patch = city.patches[p];
            patch.firstTree = static_cast<uint32_t>(city.trees.size());
            Rng parkRng(hashCombine(cfg.seed ^ kTreeSalt, 2 * uint64_t{p}));
            Rng streetRng(hashCombine(cfg.seed ^ kTreeSalt, 2 * uint64_t{p} + 1));
            if (patch.kind == PatchKind::Park)
                placeParkTrees(patch.block, p, cfg.parkTreeDensity, parkRng, city.trees);
            const auto nodes = faces.faceNodes(patchFace[p]);
            const auto edges = faces.faceEdges(patchFace[p]);
            SmallPolygon face;
            std::array<double, SmallPolygon::kCapacity> widths{};
            for (size_t k = 0; k < nodes.size(); ++k) {
                const StreetEdge& street = grid.streets[edges[k]];
                if (face.push(grid.nodes[nodes[k]].pos, street.arterial ? kArterialSide : 0)) widths[k] = street.width;
            }
            if (face.count == static_cast<int>(nodes.size())) {
                const std::span<const Building> own(city.buildings.data() + patch.firstBuilding, patch.buildingCount);
                placeStreetTrees(face, std::span<const double>(widths.data(), nodes.size()), own, p,
                                 cfg.streetTreeSpacing, streetRng, city.trees);
            }
            patch.treeCount = static_cast<uint32_t>(city.trees.size()) - patch.firstTree;
        }
    }

    // Keeps the streets and nodes the kept patches use, renumbered in order.
    void keepUsedStreets(const StreetGrid& grid, const FaceSet& faces) {
        std::vector<uint32_t> edgeMap(grid.streets.size(), UINT32_MAX), nodeMap(grid.nodes.size(), UINT32_MAX);
        for (uint32_t f : patchFace)
            for (uint32_t e : faces.faceEdges(f)) edgeMap[e] = 0;
        for (size_t e = 0; e < grid.streets.size(); ++e) {
            if (edgeMap[e] == UINT32_MAX) continue;
            nodeMap[grid.streets[e].a] = nodeMap[grid.streets[e].b] = 0;
        }
        for (size_t n = 0; n < grid.nodes.size(); ++n) {
            if (nodeMap[n] == UINT32_MAX) continue;
            nodeMap[n] = static_cast<uint32_t>(city.nodes.size());
            city.nodes.push_back(grid.nodes[n]);
        }
        for (size_t e = 0; e < grid.streets.size(); ++e) {
            if (edgeMap[e] == UINT32_MAX) continue;
            StreetEdge s = grid.streets[e];
            s.a = nodeMap[s.a];
            s.b = nodeMap[s.b];
            city.streets.push_back(s);
        }
        for (Patch& p : city.patches)
            for (uint32_t& n : p.nodes) n = nodeMap[n];
    }

    void finish() {
        Bounds2 bounds{glm::vec2(INFINITY), glm::vec2(-INFINITY)};
        for (const Patch& p : city.patches)
            for (glm::vec2 v : p.outline) {
                bounds.min = glm::min(bounds.min, v);
                bounds.max = glm::max(bounds.max, v);
            }
        city.bounds = bounds;
        city.maxHeight = 0.0f;
        for (const Building& b : city.buildings) city.maxHeight = std::max(city.maxHeight, b.height + roofRise(b));
    }
};

}  // namespace

City generateCity(const GeneratorConfig& cfg, const Progress& progress) {
    validate(cfg);
    Reporter report{progress};
    report(0.0f);
    const double patches = kGridMargin * static_cast<double>(cfg.buildings) / estimateBuildingsPerPatch(cfg);
    int cells = gridCellsFor(patches);
    const int maxCells = kMaxGrowth * cells + 16;
    for (int attempt = 0; attempt < kMaxAttempts && cells <= maxCells; ++attempt) {
        Generation gen(cfg, report);
        if (gen.build(cells)) {
            report(1.0f);
            return std::move(gen.city);
        }
        // Too few lots: grow the grid by the shortfall (with margin) and redo.
        const double got = std::max<double>(1.0, static_cast<double>(gen.city.buildings.size()));
        const double grow = std::sqrt(1.3 * static_cast<double>(cfg.buildings) / got);
        const int next = static_cast<int>(std::ceil(cells * std::min(grow, 4.0)));
        cells = std::max(cells + 2, next + (next & 1));
    }
    throw Error("buildings: cannot place " + std::to_string(cfg.buildings) +
                " buildings with these block and lot sizes; use larger blocks or smaller lots");
}

}  // namespace vedute::city
