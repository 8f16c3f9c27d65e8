// Lots inside a block and building footprints on the lots.
#pragma once

#include "city/city.hpp"
#include "city/geometry.hpp"
#include "city/random.hpp"

#include <vector>

namespace vedute::city {

// Edge tag: the edge lies on the block boundary, i.e. faces a street.
inline constexpr uint8_t kFrontage = 1;

struct LotParams {
    double lotWidth = 16.0;  // target frontage
    double lotDepth = 28.0;  // target depth
};

// Splits a convex block (edges tagged kFrontage where they face a street) into
// convex, disjoint lots and appends them to `lots`. A piece is split across
// its longest frontage edge while that edge is much longer than lotWidth (at a
// multiple of lotWidth, so lots come out about lotWidth wide), or parallel to
// it at about lotDepth while it is much deeper than lotDepth. Pieces without
// street frontage (the inside of deep blocks) are left as courtyards and tiny
// slivers are dropped. `stack` is scratch space, reused between calls.
void subdivideBlock(const SmallPolygon& block, const LotParams& params, Rng& rng,
                    std::vector<SmallPolygon>& lots, std::vector<SmallPolygon>& stack);

// A rectangle in a lot's frontage frame: `origin` is the start of the lot's
// longest frontage edge, `u` runs along that edge, `v` into the lot.
struct LotRect {
    glm::dvec2 origin{0.0}, u{1.0, 0.0}, v{0.0, 1.0};
    double u0 = 0.0, u1 = 0.0, v0 = 0.0, v1 = 0.0;

    glm::dvec2 at(double s, double t) const { return origin + u * s + v * t; }
    double width() const { return u1 - u0; }  // along the frontage
    double depth() const { return v1 - v0; }  // away from the street
};

// The widest frontage-aligned rectangle that starts `frontYard` behind the
// frontage, is at most `depth` deep and keeps `setback` from every lot edge.
// False when the lot has no frontage or no rectangle of minSide x minSide fits.
bool lotRectangle(const SmallPolygon& lot, double setback, double frontYard, double depth,
                  double minSide, LotRect& out);

// The rectangle as a counter-clockwise footprint (4 corners).
Footprint rectangleFootprint(const LotRect& r);

// The rectangle with one back corner (away from the street) cut out:
// an L of 6 corners, counter-clockwise. The notch is notchWidth x notchDepth.
Footprint lShapeFootprint(const LotRect& r, double notchWidth, double notchDepth, bool notchRight);

}  // namespace vedute::city
