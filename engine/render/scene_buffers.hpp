// The scene on the GPU, uploaded once: one vertex and one index buffer for
// every building's and the ground's faces, and the edge buffer.
#pragma once

#include "render/edge_buffer.hpp"
#include "render/object_buffer.hpp"
#include "render/scene_pools.hpp"
#include "shared_types.h"
#include "vk/buffer.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace vedute::city {
struct CityMesh;
struct MeshVertex;
}  // namespace vedute::city
namespace vedute::vk { class Context; }

namespace vedute::render {

// 20 bytes: position, snorm8 normal, packed material (see shared_types.h).
// normal[3] is not a normal component: it holds the colour hint index
// (MeshVertex::hint, 0 none), read by tone.vert as the w of a second,
// R8G8B8A8_UINT attribute over the same four bytes.
struct FaceVertex {
    float pos[3];
    int8_t normal[4];
    uint32_t material;
};
static_assert(sizeof(FaceVertex) == 20);

uint32_t packMaterial(uint8_t surfaceClass, bool landmark, uint32_t building);
// A mesh vertex as the face passes read it.
FaceVertex faceVertex(const city::MeshVertex& v);

struct SceneOptions {
    // Also build the pre-expanded edge vertex buffer (benchmark baseline).
    bool expandedEdges = false;
    // Objects larger than a cluster are cut into parts
    // (render/object_clusters.hpp), culled by these bounds.
    PartBounds partBounds = PartBounds::Own;
    // Build geometry LOD's cheaper forms (geometry_lod.hpp). Without them
    // every record's coarse range is its full one: styles with geometry
    // LOD draw the same image at full cost, and the scene saves the forms'
    // vertices and indices (up to a second copy of the index buffer).
    bool coarseForms = true;
};

// A streamed scene (issue 15): the tileset's tiles, none of their content
// resident, and pools for their content of a fixed size (the GPU budget).
struct StreamedSceneLayout {
    std::vector<gpu::GpuTile> tiles;  // tile_selection.hpp's records; TILE_FLAG_RESIDENT clear where content is to come
    PoolCapacity capacity;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

struct PreparedTile;

class SceneBuffers {
public:
    SceneBuffers(vk::Context& ctx, const city::CityMesh& mesh, const SceneOptions& options);
    SceneBuffers(vk::Context& ctx, const city::CityMesh& mesh, bool expandedEdges = false,
                 PartBounds partBounds = PartBounds::Own)
        : SceneBuffers(ctx, mesh, SceneOptions{expandedEdges, partBounds, true}) {}

    // Empty pools: tiles come with placeTile. Throws vedute::Error for more
    // records than a vertex's 24-bit object index names, or no tiles.
    SceneBuffers(vk::Context& ctx, const StreamedSceneLayout& layout);

    VkBuffer vertexBuffer() const { return vertices_.get(); }
    VkBuffer indexBuffer() const { return indices_.get(); }
    // One WallVertex per vertex (render/wall_coordinates.hpp): the tone
    // pass's second vertex stream, for the procedural windows.
    VkBuffer wallBuffer() const { return walls_.get(); }
    uint32_t indexCount() const { return indexCount_; }
    uint32_t vertexCount() const { return vertexCount_; }
    const EdgeBuffer& edges() const { return edges_; }
    // The colour hint table (HINT_TABLE_SIZE vec4, entry k = hintColors[k - 1],
    // entry 0 and unused entries zero), always present; read by the tone pass.
    VkDeviceAddress hintAddress() const { return hints_.address(); }
    uint32_t hintCount() const { return hintCount_; }
    // Unique per SceneBuffers ever made (passes key their per-scene state on
    // it; an address can be reused by a later scene).
    uint64_t id() const { return id_; }
    const ObjectBuffer& objects() const { return objects_; }
    // The street and patch surfaces: drawn directly, never culled.
    uint32_t groundFirstIndex() const { return groundFirst_; }
    uint32_t groundIndexCount() const { return groundCount_; }
    // Without culling everything is drawn directly except the generalized
    // prisms, which come last: indices and edges before the first of them.
    uint32_t directIndexCount() const { return directIndices_; }
    uint32_t directEdgeCount() const { return directEdges_; }
    // The scene's bounds (CityMesh::boundsMin/Max).
    glm::vec3 boundsMin() const { return boundsMin_; }
    glm::vec3 boundsMax() const { return boundsMax_; }
    // CityMesh::closedShells.
    bool closedShells() const { return closedShells_; }
    // A tileset's tiles (CityMesh::tiles as GpuTile records, tile_selection.hpp;
    // a one-record placeholder when none): the cull pass selects them.
    VkBuffer tiles() const { return tiles_.get(); }
    uint32_t tileCount() const { return uint32_t(tileRecords_.size()); }
    // Marks a tile's content loaded or not (streaming; TILE_FLAG_RESIDENT):
    // its parent stands in while it is not. Uploads the record at once
    // (waits for the device); frames recorded after it see it.
    void setTileResident(vk::Context& ctx, uint32_t tile, bool resident);
    // A streamed scene's tiles (nothing is drawn of a scene without culling:
    // its pools hold only what is resident). placeTile writes a tile's
    // content into free ranges of every pool and marks it resident; false,
    // and nothing written, when some pool has no free range that long.
    // removeTile marks it not resident, vacates its records and frees its
    // ranges. Both write the buffers in place: no frame that reads this
    // scene may be in flight (Renderer::finish first). Throws vedute::Error
    // on a scene that is not streamed, a tile out of range, or a tile
    // placed twice.
    bool streamed() const { return pools_ != nullptr; }
    bool placeTile(vk::Context& ctx, const PreparedTile& tile);
    bool removeTile(vk::Context& ctx, uint32_t tile);
    const ScenePools* pools() const { return pools_.get(); }
    // A tile whose content could not be loaded: it counts as having none
    // (its parent refines past it, as the whole load leaves it out).
    void markTileEmpty(vk::Context& ctx, uint32_t tile);
    // The tile records as the GPU has them (the vacant tile last in a streamed scene).
    const std::vector<gpu::GpuTile>& tileTable() const { return tileRecords_; }
    // The same for several tiles at once: one upload of the records between
    // the first and the last of them.
    void setTilesResident(vk::Context& ctx, const std::vector<std::pair<uint32_t, bool>>& tiles);
    // Changes with every setTileResident that changed a flag (a still frame is one without).
    uint64_t tileVersion() const { return tileVersion_; }
    uint64_t bytes() const {
        return vertices_.size() + indices_.size() + edges_.bytes() + objects_.bytes() + hints_.size() + walls_.size() +
               tiles_.size();
    }

private:
    // The scene's order of faces and edges, and the coarse forms of its records.
    struct Cut {
        ObjectCut objects;
        CoarseGeometry coarse;
    };
    static Cut cutScene(const city::CityMesh& mesh, bool coarseForms);
    SceneBuffers(vk::Context& ctx, const city::CityMesh& mesh, const Cut& cut, bool expandedEdges,
                 PartBounds partBounds);
    void uploadFaces(vk::Context& ctx, const city::CityMesh& mesh, const Cut& cut);
    void uploadTiles(vk::Context& ctx, const city::CityMesh& mesh);
    void createTileTable(vk::Context& ctx);
    void uploadTile(vk::Context& ctx, uint32_t tile);
    std::vector<uint8_t> mergeHints(vk::Context& ctx, const std::vector<glm::vec3>& colours);

    EdgeBuffer edges_;
    ObjectBuffer objects_;
    uint32_t groundFirst_ = 0, groundCount_ = 0;
    uint32_t directIndices_ = 0, directEdges_ = 0;
    uint64_t id_;
    vk::Buffer vertices_;
    vk::Buffer indices_;
    vk::Buffer hints_;
    vk::Buffer walls_;
    vk::Buffer tiles_;
    std::vector<gpu::GpuTile> tileRecords_;
    std::unique_ptr<ScenePools> pools_;     // streamed scenes only
    std::vector<glm::vec3> hintColors_;     // streamed scenes: the hint table's colours so far
    uint64_t tileVersion_ = 0;
    uint32_t hintCount_ = 0;
    uint32_t indexCount_ = 0;
    uint32_t vertexCount_ = 0;
    glm::vec3 boundsMin_{0.0f}, boundsMax_{0.0f};
    bool closedShells_ = false;
};

}  // namespace vedute::render
