// The quadtree writeTileset builds (tileset_export.cpp) and its implicit
// tiling form (tileset_export_implicit.cpp). Internal to engine/models.
#pragma once

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace vedute::models::tileset_export {

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    void grow(glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x; }
    glm::vec3 centre() const { return 0.5f * (lo + hi); }
};

// A box over a cell of prisms (tileset_districts.hpp).
struct DistrictBox {
    glm::vec2 lo{0.0f}, hi{0.0f};
    float height = 0.0f;  // above z = 0, as a patch's prism stands
};

// A quadtree node: an xy square (level, x, y: the square's place in the
// root square's regular subdivision, as implicit tiling numbers tiles);
// leaves hold objects, the deepest inner nodes the prisms whose centres
// they cover, the inner nodes above them district boxes over the prisms of
// their inner children. Empty quadrants are not nodes.
struct Node {
    int level = 0;
    uint32_t x = 0, y = 0;
    std::vector<uint32_t> objects, prisms;
    std::vector<DistrictBox> districts;
    std::vector<uint32_t> ground;  // a leaf's block surfaces: triangles of the ground (tileset_ground.hpp)
    std::vector<Node> children;
    Box bounds;        // of what it and its children hold
    float tallest = 0; // the tallest object under it (m)
    // Its geometric error (m): 0 for a leaf; the tallest object for the
    // prisms' tiles (what a mean-height block leaves out); above them at
    // least twice the largest child's and a district cell's side, so each
    // level stands for a range of distances of its own.
    float error = 0;
    bool hasContent() const { return !objects.empty() || !prisms.empty() || !districts.empty(); }
};

// One subtree of 15 levels at most (its bitstreams hold 4^levels bits).
inline constexpr int kMaxImplicitDepth = 14;

// A 3D Tiles box volume (centre and half axes; at least 1 cm thick).
nlohmann::ordered_json boxVolume(const Box& b);

// The content file of implicit tile (level, x, y): the template's form.
inline constexpr const char* kContentTemplate = "content/{level}/{x}/{y}.glb";
std::string fillContentTemplate(int level, uint32_t x, uint32_t y);

// The tile holding the implicit tree of `root` (whose square is lo..hi),
// and its subtree file under `dir`; throws vedute::Error naming
// `tilesetPath` when it cannot be written.
nlohmann::ordered_json implicitRoot(const Node& root, const Box& square, const std::filesystem::path& dir,
                                    const std::string& tilesetPath);

}  // namespace vedute::models::tileset_export
