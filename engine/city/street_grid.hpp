// The synthetic street network: a jittered grid with arterials every few
// lines and some local streets removed to merge neighbouring blocks.
#pragma once

#include "city/city.hpp"
#include "city/generator.hpp"

#include <vector>

namespace vedute::city {

struct StreetGrid {
    std::vector<StreetNode> nodes;
    std::vector<StreetEdge> streets;
    glm::dvec2 centre{0.0};  // the central node: a crossing of two arterials
};

// A grid of `cells` x `cells` blocks (cells even) centred on the origin.
// Node jitter and merges depend only on the seed and each node's or cell's
// position relative to the centre, so a larger grid keeps the same middle.
// A local street is removed only between two blocks that are not merged
// otherwise and whose union stays convex.
StreetGrid buildStreetGrid(const GeneratorConfig& cfg, int cells);

}  // namespace vedute::city
