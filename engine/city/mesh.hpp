// Building meshes: triangulated faces with flat normals and semantic classes,
// and classified feature edges with the normals of both adjacent faces.
#pragma once

#include "city/city.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace vedute::city {

// Semantic class of a face; selects the palette entry.
enum class SurfaceClass : uint8_t {
    Wall = 0,
    Roof = 1,
    Ground = 2,  // a building's bottom face
    Street = 3,  // the street surface under the city
    Block = 4,   // the top of a built patch
    Park = 5,
    Square = 6,
    Window = 7,  // a loaded model's window surfaces (CityJSON "Window")
    Door = 8,    // and door surfaces (CityJSON "Door")
    Tree = 9,    // tree crowns and trunks
};
inline constexpr int kSurfaceClassCount = 10;
const char* surfaceClassName(SurfaceClass c);

enum class EdgeClass : uint8_t {
    GroundOutline = 0,   // wall meets ground
    VerticalCorner = 1,  // wall meets wall
    Eave = 2,            // wall top meets a sloped roof plane along the slope's foot
    Ridge = 3,           // two roof planes meet at the top
    Hip = 4,             // two roof planes meet along a sloped line
    Rake = 5,            // gable wall meets a roof plane (sloped roof outline)
    RoofOutline = 6,     // wall top meets a flat roof
    // Edges of general meshes (not from the building mesher):
    Crease = 7,          // dihedral angle above the feature threshold
    Smooth = 8,          // nearly coplanar faces: drawn only where it is a silhouette
    Boundary = 9,        // one adjacent face only (n1 is zero)
};
inline constexpr int kEdgeClassCount = 10;
inline constexpr int kBuildingEdgeClassCount = 7;  // the classes the building mesher emits
const char* edgeClassName(EdgeClass c);
// Structural importance in [0, 1] by class (outlines and ridges highest).
float edgeImportance(EdgeClass c);

struct MeshVertex {
    glm::vec3 pos;
    glm::vec3 normal;   // the face normal (faces are flat)
    SurfaceClass surface;
    bool landmark;
    uint32_t building;  // building index, or kNoBuilding for ground surfaces
    // Colour hint of the face: 0 none, k >= 1 is CityMesh::hintColors[k - 1]
    // (a loaded model's own colour, blended into the palette tones by the
    // style's model_colors strength). Last, with a default, so aggregate
    // initialisation without it keeps working.
    uint8_t hint = 0;
};
inline constexpr uint32_t kNoBuilding = 0xffffffffu;
inline constexpr size_t kMaxHintColors = 255;  // MeshVertex::hint 1..255

struct MeshEdge {
    glm::vec3 p0, p1;
    glm::vec3 n0, n1;  // normals of the two adjacent faces
    EdgeClass cls;
    float importance;
    uint32_t building;
};

// Ranges of one building inside a CityMesh.
inline constexpr uint32_t kNoPatch = 0xffffffffu;
struct BuildingRange {
    uint32_t firstIndex = 0, indexCount = 0;
    uint32_t firstEdge = 0, edgeCount = 0;
    uint32_t patch = kNoPatch;  // the patch the object stands in (generalization)
    bool generalized = false;   // a patch's stand-in prism, not a building
    bool trees = false;         // a patch's trees (depth cues), not a building
    float floorHeight = 0.0f;   // storey height (m; 0: unknown, the style's default)
    uint32_t tile = 0xffffffffu;  // a tileset's tile (CityMesh::tiles index; kNoTile: none, always drawn)
};
inline constexpr uint32_t kNoTile = 0xffffffffu;

// One tile of a 3D Tiles tileset loaded with every level (models::LoadOptions::tileLod):
// what the renderer selects it by (screen-space error, render/tile_selection.hpp).
struct MeshTile {
    glm::vec3 centre{0.0f};     // bounding sphere, in the mesh's frame
    float radius = 0.0f;
    float geometricError = 0.0f;  // m
    uint32_t parent = kNoTile;
    uint32_t firstChild = 0, childCount = 0;  // tiles are stored breadth first: children consecutive
    uint32_t depth = 0;
    uint32_t firstObject = 0, objectCount = 0;  // its objects (BuildingRange::tile), consecutive
    bool add = false;           // refine ADD (its content stays under its children's); else REPLACE
    bool resident = true;       // its content is loaded (streaming clears it)
};

struct CityMesh {
    std::vector<MeshVertex> vertices;
    std::vector<uint32_t> indices;     // triangle list, counter-clockwise seen from outside
    std::vector<MeshEdge> edges;
    // One per City::buildings entry (same index), then one group of trees
    // per patch with trees (`trees`), then one generalized prism per built
    // patch (meshCity), then nothing else. Everything before the first
    // prism is what a frame without culling draws.
    std::vector<BuildingRange> buildings;
    std::vector<glm::vec3> patchCentres;   // by patch index: where generalization distances are measured
    uint32_t groundFirstIndex = 0, groundIndexCount = 0;  // street + patch surfaces
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
    // Linear RGB colour hints referred to by MeshVertex::hint (hint k is
    // entry k - 1; at most kMaxHintColors). Only the glTF loader sets them
    // (material baseColorFactor); the synthetic city, CityJSON and OSM have none.
    std::vector<glm::vec3> hintColors;
    // Every shell is closed and wound as `indices` says (the generator's
    // buildings, trees and prisms): seen from the light, its faces turned
    // away lie behind ones turned toward it, so the shadow map may leave
    // them out. Loaded models may have open surfaces (models::loadModel
    // clears it).
    bool closedShells = true;
    // A tileset's tiles (empty for everything else), breadth first: tile 0 is
    // the root; objects name theirs in BuildingRange::tile.
    std::vector<MeshTile> tiles;
};

// Appends one building's faces (walls, roof, bottom) and feature edges, and
// its BuildingRange to out.buildings; grows out's bounds.
// Each face polygon is one planar polygon (e.g. a gable-end wall is one
// pentagon), so no edges are emitted between coplanar triangles.
void meshBuilding(const Building& b, uint32_t buildingIndex, CityMesh& out);

// Meshes the whole city: ground (street plane + patch surfaces), every
// building, the trees of each patch (meshTrees), and per built patch its
// generalized stand-in (paper sections 2
// and 3: a prism over the patch's block with its buildings' mean height,
// drawn instead of them beyond a distance; flagged `generalized`).
// `progress` (optional) hears the share done, 0..1, every 1024 buildings
// and at the end; it may throw to abandon the meshing (the viewer's
// cancellation).
CityMesh meshCity(const City& c, const std::function<void(float)>& progress = {});
// One patch's trees as one object (its BuildingRange has `trees` set and
// `patch`): per tree a low-poly crown (a vertically scaled icosahedron, 20
// triangles, its 30 edges EdgeClass::Smooth, so strokes outline only its
// silhouette) on a three-sided trunk (6 triangles, no edges; open at the
// ground and inside the crown, where nothing sees it), SurfaceClass::Tree.
void meshTrees(std::span<const Tree> trees, uint32_t objectIndex, uint32_t patch, CityMesh& out);
inline constexpr size_t kTreeVertices = 72, kTreeIndices = 78, kTreeEdges = 30;  // what meshTrees appends per tree
inline constexpr float kTreeTrunkRadius = 0.3f;  // m

// The ground meshCity lays (the street plane under the city, each patch's
// block surface on it) appended to `out` as its ground range
// (groundFirstIndex, groundIndexCount).
void meshGround(const City& c, CityMesh& out);
// The height of a patch's generalized prism: its buildings' mean eave
// height plus half their roof rise (0 without buildings).
float patchPrismHeight(const City& c, const Patch& patch);

// The generalized prism of one patch (a convex counter-clockwise block ring).
void meshPatchPrism(const std::vector<glm::vec2>& block, float height, uint32_t objectIndex, uint32_t patch,
                    CityMesh& out);

}  // namespace vedute::city
