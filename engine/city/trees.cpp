// Tree placement: dart throwing in parks, regular rows along arterials.
#include "city/trees.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace vedute::city {
namespace {

constexpr double kPavementShare = 0.2;  // of a street's full width, each side
constexpr double kMinPavement = 1.5, kMaxPavement = 5.0;
constexpr double kKerbGap = 1.0;        // trunk to carriageway, m
constexpr float kStreetMaxCrown = 3.5f; // street trees are the smaller kind
constexpr int kDartsPerTree = 30;       // attempts before a crowded park gives up

glm::vec2 toVec2(glm::dvec2 p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

Tree drawTree(glm::dvec2 pos, uint32_t patch, bool street, Rng& rng) {
    Tree t;
    t.pos = toVec2(pos);
    t.height = rng.range(kTreeMinHeight, kTreeMaxHeight);
    t.crownRadius = rng.range(kTreeMinCrown, street ? kStreetMaxCrown : kTreeMaxCrown);
    t.patch = patch;
    t.street = street;
    return t;
}

// Trunks already placed, bucketed by cells of the minimum spacing: any tree
// closer than that lies in the 3 x 3 cells around a point.
class SpacingGrid {
public:
    SpacingGrid(glm::dvec2 lo, glm::dvec2 hi, double spacing)
        : lo_(lo), cell_(spacing),
          nx_(std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) / spacing)))),
          ny_(std::max(1, static_cast<int>(std::ceil((hi.y - lo.y) / spacing)))),
          cells_(static_cast<size_t>(nx_) * static_cast<size_t>(ny_)) {}

    bool free(glm::dvec2 p) const {
        const int cx = cellX(p), cy = cellY(p);
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y)
            for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx_ - 1); ++x)
                for (glm::dvec2 q : cells_[static_cast<size_t>(y) * nx_ + x])
                    if (glm::length(q - p) < cell_) return false;
        return true;
    }
    void add(glm::dvec2 p) { cells_[static_cast<size_t>(cellY(p)) * nx_ + cellX(p)].push_back(p); }

private:
    int cellX(glm::dvec2 p) const { return std::clamp(static_cast<int>((p.x - lo_.x) / cell_), 0, nx_ - 1); }
    int cellY(glm::dvec2 p) const { return std::clamp(static_cast<int>((p.y - lo_.y) / cell_), 0, ny_ - 1); }

    glm::dvec2 lo_;
    double cell_;
    int nx_, ny_;
    std::vector<std::vector<glm::dvec2>> cells_;
};

bool clearOfBuildings(glm::dvec2 p, double reach, std::span<const Building> buildings) {
    for (const Building& b : buildings)
        if (distanceToFootprint(p, b.footprint) < reach) return false;
    return true;
}

}  // namespace

double pavementWidth(double streetWidth) {
    return std::clamp(kPavementShare * streetWidth, std::min(kMinPavement, 0.5 * streetWidth), kMaxPavement);
}

double streetTreeOffset(double streetWidth) {
    const double pavement = pavementWidth(streetWidth);
    return 0.5 * streetWidth - pavement + std::min(kKerbGap, 0.5 * pavement);
}

double distanceToFootprint(glm::dvec2 p, const Footprint& f) {
    std::array<glm::dvec2, kMaxFootprint> ring;
    for (int i = 0; i < f.count; ++i) ring[i] = glm::dvec2(f[i]);
    const std::span<const glm::dvec2> poly(ring.data(), f.count);
    if (pointInPolygon(p, poly)) return 0.0;
    double d = INFINITY;
    for (int i = 0; i < f.count; ++i) d = std::min(d, distancePointSegment(p, ring[i], ring[(i + 1) % f.count]));
    return d;
}

void placeParkTrees(std::span<const glm::vec2> block, uint32_t patch, double density, Rng& rng,
                    std::vector<Tree>& out) {
    if (block.size() < 3 || !(density > 0.0)) return;
    std::vector<glm::dvec2> ring(block.begin(), block.end());
    const SmallPolygon area = insetConvex(makeSmallPolygon(ring), kParkTreeEdgeMargin);
    if (area.empty()) return;
    const auto target = static_cast<size_t>(std::llround(density * signedArea(area.ring()) / 1e4));
    if (target == 0) return;
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (glm::dvec2 p : area.ring()) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    SpacingGrid grid(lo, hi, kParkTreeSpacing);
    size_t placed = 0;
    for (size_t dart = 0; dart < kDartsPerTree * target && placed < target; ++dart) {
        const glm::dvec2 p(lo.x + (hi.x - lo.x) * rng.uniformDouble(), lo.y + (hi.y - lo.y) * rng.uniformDouble());
        if (!pointInPolygon(p, area.ring()) || !grid.free(p)) continue;
        grid.add(p);
        out.push_back(drawTree(p, patch, false, rng));
        ++placed;
    }
}

void placeStreetTrees(const SmallPolygon& face, std::span<const double> widths, std::span<const Building> buildings,
                      uint32_t patch, double spacing, Rng& rng, std::vector<Tree>& out) {
    if (face.empty() || !(spacing > 0.0)) return;
    std::array<double, SmallPolygon::kCapacity> offsets{};
    for (int k = 0; k < face.count && k < static_cast<int>(widths.size()); ++k) offsets[k] = streetTreeOffset(widths[k]);
    // The rows: each face edge pulled in to its tree line. They meet inside
    // the pavements of the crossing streets, so every point of a row is on a
    // pavement, off every carriageway of the patch.
    const SmallPolygon rows = insetConvex(face, std::span<const double>(offsets.data(), static_cast<size_t>(face.count)));
    for (int i = 0; i < rows.count; ++i) {
        if (rows.tags[i] != kArterialSide) continue;
        const glm::dvec2 a = rows.pts[i], b = rows.pts[(i + 1) % rows.count];
        const double length = glm::length(b - a);
        if (length < 2.0 * kCornerClearance) continue;
        const glm::dvec2 along = (b - a) / length;
        const auto count = static_cast<int>(std::floor((length - 2.0 * kCornerClearance) / spacing)) + 1;
        const double start = 0.5 * (length - (count - 1) * spacing);  // centred in the row
        for (int j = 0; j < count; ++j) {
            const glm::dvec2 p = a + along * (start + j * spacing);
            const Tree t = drawTree(p, patch, true, rng);
            if (clearOfBuildings(p, t.crownRadius + kCrownClearance, buildings)) out.push_back(t);
        }
    }
}

}  // namespace vedute::city
