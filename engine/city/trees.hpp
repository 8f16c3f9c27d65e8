// Trees: objects of known size that tell the eye how far away things are
// (paper section 2). The generator scatters them in parks and lines the
// pavements of arterials with them; the sizes stay within narrow bounds so
// a tree reads as a scale.
#pragma once

#include "city/city.hpp"
#include "city/geometry.hpp"
#include "city/random.hpp"

#include <span>
#include <vector>

namespace vedute::city {

// Every tree's size lies within these bounds (metres).
inline constexpr float kTreeMinHeight = 8.0f, kTreeMaxHeight = 14.0f;
inline constexpr float kTreeMinCrown = 2.5f, kTreeMaxCrown = 4.0f;
// Park trees stand at least this far apart (crowns may just touch: groves)...
inline constexpr double kParkTreeSpacing = 7.5;
// ...and this far inside the park's edge (a crown and a step).
inline constexpr double kParkTreeEdgeMargin = kTreeMaxCrown + 1.0;
// A street tree keeps its crown this far from the nearest building wall.
inline constexpr double kCrownClearance = 0.5;
// Street trees stop this far short of the corners of their row.
inline constexpr double kCornerClearance = 5.0;

// Each side's pavement of a street of full width w (the rest is carriageway).
double pavementWidth(double streetWidth);
// Distance of a street tree row from the street's centre line: on the
// pavement, a metre from the kerb.
double streetTreeOffset(double streetWidth);

// Edge tag of a patch face (see placeStreetTrees): the street is an arterial.
inline constexpr uint8_t kArterialSide = 2;

// About `density` trees per hectare scattered over a park's block (dart
// throwing: at least kParkTreeSpacing apart, kParkTreeEdgeMargin inside the
// block's edge); appended to `out`.
void placeParkTrees(std::span<const glm::vec2> block, uint32_t patch, double density, Rng& rng,
                    std::vector<Tree>& out);

// Rows of street trees `spacing` apart on the pavements of a patch's
// arterial sides. `face` is the patch along street centre lines (convex,
// counter-clockwise), edges tagged kArterialSide for arterials, `widths`
// the full width of each edge's street. A tree whose crown would come within
// kCrownClearance of one of `buildings` (the patch's) is left out, so the
// others keep the row's spacing.
void placeStreetTrees(const SmallPolygon& face, std::span<const double> widths, std::span<const Building> buildings,
                      uint32_t patch, double spacing, Rng& rng, std::vector<Tree>& out);

// Distance from p to a footprint (0 inside it).
double distanceToFootprint(glm::dvec2 p, const Footprint& f);

}  // namespace vedute::city
