#include "city/lots.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedute::city {
namespace {

// A piece is split across its frontage when that is longer than this many
// lot widths, and parallel to it when deeper than this many lot depths.
constexpr double kSplitWidthFactor = 1.5;
constexpr double kSplitDepthFactor = 1.7;
// Pieces smaller than this share of a square of the smaller lot dimension
// are slivers (too small for a building).
constexpr double kMinLotAreaFactor = 0.25;
// A block smaller than this holds no building at all (m^2).
constexpr double kMinBlockArea = 16.0;
// Bound on pieces per block (a block is at most a few hundred lots).
constexpr size_t kMaxPieces = 100000;

// The longest edge tagged as frontage, or -1.
int longestFrontage(const SmallPolygon& poly, double& length) {
    int best = -1;
    length = 0.0;
    for (int i = 0; i < poly.count; ++i) {
        if (!(poly.tags[i] & kFrontage)) continue;
        const double len = glm::length(poly.pts[(i + 1) % poly.count] - poly.pts[i]);
        if (len > length) {
            length = len;
            best = i;
        }
    }
    return best;
}

glm::vec2 toVec2(glm::dvec2 p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

// The x-interval where the horizontal line y = c crosses a convex ring given in
// local coordinates; false when it misses.
bool sliceConvex(const std::array<glm::dvec2, SmallPolygon::kCapacity>& local, int n, double c, double& lo,
                 double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 a = local[i], b = local[(i + 1) % n];
        if (a.y == c) {
            lo = std::min(lo, a.x);
            hi = std::max(hi, a.x);
        }
        if ((a.y < c && b.y > c) || (a.y > c && b.y < c)) {
            const double x = a.x + (c - a.y) / (b.y - a.y) * (b.x - a.x);
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
    }
    return lo <= hi;
}

}  // namespace

void subdivideBlock(const SmallPolygon& block, const LotParams& params, Rng& rng, std::vector<SmallPolygon>& lots,
                    std::vector<SmallPolygon>& stack) {
    const double side = std::min(params.lotWidth, params.lotDepth);
    const double minArea = kMinLotAreaFactor * side * side;
    stack.clear();
    stack.push_back(block);
    size_t pieces = 0;
    while (!stack.empty() && ++pieces < kMaxPieces) {
        const SmallPolygon piece = stack.back();
        stack.pop_back();
        // The whole block is kept however small; split pieces below minArea are slivers.
        if (piece.empty() || signedArea(piece.ring()) < (pieces == 1 ? kMinBlockArea : minArea)) continue;
        double frontage = 0.0;
        const int edge = longestFrontage(piece, frontage);
        if (edge < 0) continue;  // no street access: a courtyard

        const glm::dvec2 o = piece.pts[edge];
        const glm::dvec2 u = (piece.pts[(edge + 1) % piece.count] - o) / frontage;
        const glm::dvec2 v(-u.y, u.x);
        double depth = 0.0;
        for (int i = 0; i < piece.count; ++i) depth = std::max(depth, glm::dot(piece.pts[i] - o, v));

        SmallPolygon a, b;
        if (frontage > kSplitWidthFactor * params.lotWidth) {
            // Cut across the frontage after about half of the lots it holds.
            const double lotsAlong = std::max(2.0, std::round(frontage / params.lotWidth));
            const double t = std::floor(lotsAlong / 2.0) / lotsAlong + rng.range(-0.04f, 0.04f);
            splitConvex(piece, o + u * (t * frontage), u, a, b);
        } else if (depth > kSplitDepthFactor * params.lotDepth) {
            // Cut off a front lot about lotDepth deep; the back piece may still
            // touch another street, or become a courtyard.
            splitConvex(piece, o + v * (params.lotDepth * rng.range(0.9f, 1.1f)), v, a, b);
        } else {
            lots.push_back(piece);
            continue;
        }
        // Push the far piece first so lots come out in order along the street.
        stack.push_back(b);
        stack.push_back(a);
    }
}

bool lotRectangle(const SmallPolygon& lot, double setback, double frontYard, double depth, double minSide,
                  LotRect& out) {
    double frontage = 0.0;
    const int edge = longestFrontage(lot, frontage);
    if (edge < 0) return false;
    out.origin = lot.pts[edge];
    out.u = (lot.pts[(edge + 1) % lot.count] - out.origin) / frontage;
    out.v = glm::dvec2(-out.u.y, out.u.x);

    const SmallPolygon inner = insetConvex(lot, setback);
    if (inner.empty()) return false;
    std::array<glm::dvec2, SmallPolygon::kCapacity> local;
    double vMin = std::numeric_limits<double>::infinity(), vMax = -vMin;
    for (int i = 0; i < inner.count; ++i) {
        const glm::dvec2 d = inner.pts[i] - out.origin;
        local[i] = {glm::dot(d, out.u), glm::dot(d, out.v)};
        vMin = std::min(vMin, local[i].y);
        vMax = std::max(vMax, local[i].y);
    }
    out.v0 = vMin + frontYard;
    const double deepest = std::min(vMax - out.v0, depth);
    if (deepest < minSide) return false;
    double lo0, hi0;
    if (!sliceConvex(local, inner.count, out.v0, lo0, hi0)) return false;

    // For a convex ring the left bound is convex and the right bound concave
    // in v, so a rectangle fits iff it fits at its two horizontal sides. A
    // rectangle reaching the back of a slanted lot gets narrow, so try a few
    // depths and keep the largest area.
    double bestArea = 0.0;
    for (const double share : {1.0, 0.85, 0.7, 0.55, 0.4}) {
        const double d = deepest * share;
        double lo1, hi1;
        if (d < minSide || !sliceConvex(local, inner.count, out.v0 + d, lo1, hi1)) continue;
        const double u0 = std::max(lo0, lo1), u1 = std::min(hi0, hi1);
        if (u1 - u0 < minSide || (u1 - u0) * d <= bestArea) continue;
        bestArea = (u1 - u0) * d;
        out.u0 = u0;
        out.u1 = u1;
        out.v1 = out.v0 + d;
    }
    return bestArea > 0.0;
}

Footprint rectangleFootprint(const LotRect& r) {
    Footprint f;
    f.pts[0] = toVec2(r.at(r.u0, r.v0));
    f.pts[1] = toVec2(r.at(r.u1, r.v0));
    f.pts[2] = toVec2(r.at(r.u1, r.v1));
    f.pts[3] = toVec2(r.at(r.u0, r.v1));
    f.count = 4;
    return f;
}

Footprint lShapeFootprint(const LotRect& r, double notchWidth, double notchDepth, bool notchRight) {
    const double u0 = r.u0, u1 = r.u1, v0 = r.v0, v1 = r.v1;
    const std::array<glm::dvec2, 6> local =
        notchRight ? std::array<glm::dvec2, 6>{{{u0, v0},
                                                {u1, v0},
                                                {u1, v1 - notchDepth},
                                                {u1 - notchWidth, v1 - notchDepth},
                                                {u1 - notchWidth, v1},
                                                {u0, v1}}}
                   : std::array<glm::dvec2, 6>{{{u0, v0},
                                                {u1, v0},
                                                {u1, v1},
                                                {u0 + notchWidth, v1},
                                                {u0 + notchWidth, v1 - notchDepth},
                                                {u0, v1 - notchDepth}}};
    Footprint f;
    for (int i = 0; i < 6; ++i) f.pts[i] = toVec2(r.at(local[i].x, local[i].y));
    f.count = 6;
    return f;
}

}  // namespace vedute::city
