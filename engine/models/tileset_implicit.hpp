// 3D Tiles 1.1 implicit tiling: a quadtree or octree described by subtree
// files (binary ".subtree", magic "subt", or JSON), whose availability
// bitstreams (or constants) say which tiles exist, which have content and
// which child subtrees exist, each in Morton order within its level.
#pragma once

#include "core/json_checks.hpp"
#include "models/tileset_tree.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vedute::models::tiles {

struct ImplicitTiling {
    bool octree = false;                   // else QUADTREE
    int subtreeLevels = 1, availableLevels = 1;
    std::string subtreeUri;                // template: {level} {x} {y} {z}
    std::vector<std::string> contentUris;  // templates, one per content of the tile
    std::string baseDir;                   // the tileset's folder
};

// The implicitTiling object at `path` (checked: scheme, level counts, subtree URI).
ImplicitTiling readImplicitTiling(const json_checks::Ctx& c, const json_checks::json& j, const std::string& path,
                                  std::vector<std::string> contentUris, const std::string& baseDir);

// A template with {level}, {x}, {y}, {z} filled in.
std::string fillTemplate(const std::string& uri, int level, uint64_t x, uint64_t y, uint64_t z);

// One subtree's availability, read from its file.
class Subtree {
public:
    // Throws vedute::Error "<file>: <JSON path>: <why>" for a malformed
    // file (truncated bitstreams included).
    Subtree(const std::string& file, const ImplicitTiling& t);
    bool tile(uint64_t index) const { return tiles_.get(index); }
    bool content(size_t which, uint64_t index) const { return which < content_.size() && content_[which].get(index); }
    bool childSubtree(uint64_t morton) const { return children_.get(morton); }

private:
    struct Availability {
        bool constant = true, value = false;
        std::vector<uint8_t> bits;  // LSB first
        bool get(uint64_t i) const { return constant ? value : (i / 8 < bits.size() && (bits[i / 8] >> (i % 8)) & 1); }
    };
    Availability tiles_, children_;
    std::vector<Availability> content_;
    friend struct SubtreeParser;
};

// Fills `root` (name, transform and refinement set) from the subtree files:
// its contents and its available descendants, each named "tile L/X/Y[/Z]".
// An unreadable subtree file is a warning, its tiles left out.
void expandImplicit(const ImplicitTiling& t, Tile& root, TreeBudget& budget, std::vector<std::string>& warnings);

}  // namespace vedute::models::tiles
