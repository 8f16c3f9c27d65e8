// The city model: streets, patches, buildings. Pure data, no GPU types.
//
// Coordinates: metres, right-handed, Z up, X east, Y north. The ground is z = 0.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vedute::city {

enum class RoofStyle : uint8_t { Flat = 0, Hip = 1, Gable = 2, Pyramid = 3 };
inline constexpr int kRoofStyleCount = 4;
const char* roofStyleName(RoofStyle s);

enum class PatchKind : uint8_t { Block = 0, Park = 1, Square = 2 };
const char* patchKindName(PatchKind k);

// A street-network node (an intersection or a street end).
struct StreetNode {
    glm::dvec2 pos{0.0};
};

// An undirected street segment between two nodes.
struct StreetEdge {
    uint32_t a = 0, b = 0;
    float width = 10.0f;    // full carriageway + pavement width in metres
    bool arterial = false;  // a main road (wider)
};

// A patch is one bounded face of the planar street graph (the dual of the
// street network): the land enclosed by streets.
struct Patch {
    // Face polygon along street centre lines, counter-clockwise, as node ids.
    std::vector<uint32_t> nodes;
    // The same face as coordinates (counter-clockwise, not closed).
    std::vector<glm::vec2> outline;
    // The buildable land: the outline pulled in by each street's half width.
    // Counter-clockwise, convex for the synthetic generator.
    std::vector<glm::vec2> block;
    PatchKind kind = PatchKind::Block;
    uint32_t firstBuilding = 0;  // buildings of this patch are contiguous
    uint32_t buildingCount = 0;
    uint32_t firstTree = 0;  // and so are its trees (City::trees)
    uint32_t treeCount = 0;
};

// A building footprint: a simple polygon, counter-clockwise, up to 8 corners
// (rectangles have 4, L-shapes 6). Stored inline so a million buildings are
// one allocation.
inline constexpr int kMaxFootprint = 8;
struct Footprint {
    std::array<glm::vec2, kMaxFootprint> pts{};
    uint8_t count = 0;
    const glm::vec2* begin() const { return pts.data(); }
    const glm::vec2* end() const { return pts.data() + count; }
    glm::vec2 operator[](int i) const { return pts[i]; }
};

struct Building {
    Footprint footprint;
    // Unit direction of the building's main axis (along which a gable/hip
    // ridge runs); footprint rectangles are aligned to it.
    glm::vec2 axis{1.0f, 0.0f};
    float height = 10.0f;       // eave (wall-top) height above ground, metres
    float floorHeight = 3.2f;   // storey height; height is a whole number of floors
    float roofPitchDeg = 0.0f;  // roof slope in degrees (0 for flat)
    RoofStyle roof = RoofStyle::Flat;
    bool landmark = false;      // a few tall or special buildings; never generalized
    uint32_t patch = 0;         // index into City::patches
};

// A tree: an object of known size, a depth cue (paper section 2). Park
// trees stand scattered in parks, street trees in rows on the pavements of
// arterials; a street tree belongs to the patch on whose side it stands.
struct Tree {
    glm::vec2 pos{0.0f};       // the trunk's foot (z = 0)
    float height = 10.0f;      // top of the crown above the ground, m
    float crownRadius = 3.0f;  // horizontal radius of the crown, m
    uint32_t patch = 0;        // index into City::patches
    bool street = false;       // a street tree (else a park tree)
};

struct Bounds2 {
    glm::vec2 min{0.0f}, max{0.0f};
};

struct City {
    std::vector<StreetNode> nodes;
    std::vector<StreetEdge> streets;
    std::vector<Patch> patches;
    std::vector<Building> buildings;
    std::vector<Tree> trees;  // patch by patch (Patch::firstTree, treeCount)
    Bounds2 bounds;          // of all patches' outlines
    glm::vec2 centre{0.0f};  // the densest point (tallest buildings)
    float maxHeight = 0.0f;  // highest roof point over all buildings
};

// Roof ridge/apex height above the eave for a building (0 for flat roofs).
float roofRise(const Building& b);

// A stable 64-bit hash of everything in the city (for determinism tests).
uint64_t hashCity(const City& c);

}  // namespace vedute::city
