// SceneBuffers as a streamed scene (issue 15): fixed pools, tiles placed
// into free ranges and removed again (scene_buffers.hpp).
#include "render/scene_buffers.hpp"

#include "city/mesh.hpp"
#include "core/error.hpp"
#include "render/tile_content.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <atomic>
#include <string>

namespace vedute::render {

namespace {

constexpr uint64_t kMaxRecords = 0xffffffu;  // a vertex's material names its object in 24 bits (0xffffff: none)

// What fills the record pool where no tile lies: never drawn (split, so
// never counted), and in the vacant tile, which is never selected.
gpu::GpuObject vacantRecord(uint32_t vacantTile) {
    gpu::GpuObject o{};
    o.flags = OBJECT_FLAG_SPLIT;
    o.tile = vacantTile;
    o.patchIndex = city::kNoPatch;
    return o;
}

uint32_t checkedRecords(const StreamedSceneLayout& l) {
    if (l.tiles.empty()) throw Error("scene: a streamed scene needs at least one tile");
    if (l.capacity.records > kMaxRecords)
        throw Error("scene: more than " + std::to_string(kMaxRecords) + " object records in the pools");
    if (l.capacity.indices > UINT32_MAX || l.capacity.vertices > UINT32_MAX || l.capacity.clusters > UINT32_MAX)
        throw Error("scene: pools past 2^32 elements");
    return uint32_t(l.capacity.records);
}

template <class T>
void uploadRange(vk::Context& ctx, vk::Buffer& pool, const std::vector<T>& data, uint64_t first) {
    if (!data.empty()) vk::uploadBuffer(ctx, pool, data.data(), data.size() * sizeof(T), first * sizeof(T));
}

}  // namespace

SceneBuffers::SceneBuffers(vk::Context& ctx, const StreamedSceneLayout& layout)
    : edges_(ctx, layout.capacity.edges),
      objects_(ctx, checkedRecords(layout), uint32_t(layout.capacity.clusters),
               vacantRecord(uint32_t(layout.tiles.size()))) {
    static std::atomic<uint64_t> nextId{1ull << 48};  // apart from the whole scenes' ids
    id_ = nextId.fetch_add(1);
    boundsMin_ = layout.boundsMin;
    boundsMax_ = layout.boundsMax;
    closedShells_ = false;  // loaded content may have open surfaces
    pools_ = std::make_unique<ScenePools>(layout.capacity);
    const PoolCapacity& c = layout.capacity;
    auto pool = [&](VkDeviceSize bytes, VkBufferUsageFlags usage, const char* what) {
        return vk::Buffer(ctx, std::max<VkDeviceSize>(bytes, 16), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          vk::MemoryUse::DeviceLocal, what);
    };
    vertices_ = pool(c.vertices * sizeof(FaceVertex),
                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "vertex pool");
    walls_ = pool(c.vertices * sizeof(WallVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "wall coordinate pool");
    indices_ = pool(std::max<uint64_t>(c.indices, 3) * sizeof(uint32_t),
                    VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "index pool");
    std::vector<gpu::vec4> table(HINT_TABLE_SIZE, gpu::vec4(0.0f));
    hints_ = pool(table.size() * sizeof(gpu::vec4),
                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT, "colour hints");
    vk::uploadBuffer(ctx, hints_, table.data(), table.size() * sizeof(gpu::vec4));
    vertexCount_ = uint32_t(c.vertices);
    indexCount_ = uint32_t(c.indices / 3 * 3);
    directIndices_ = directEdges_ = 0;  // the pools hold vacant ranges: nothing is drawn without culling
    groundFirst_ = groundCount_ = 0;
    tileRecords_ = layout.tiles;
    gpu::GpuTile vacant{};  // the vacant records' tile: no content, so never selected
    vacant.parent = GPU_NO_TILE;
    vacant.sphere = gpu::vec4(0.0f, 0.0f, 0.0f, -1.0f);
    tileRecords_.push_back(vacant);
    createTileTable(ctx);
}

void SceneBuffers::uploadTile(vk::Context& ctx, uint32_t tile) {
    ++tileVersion_;
    vk::uploadBuffer(ctx, tiles_, &tileRecords_[tile], sizeof(gpu::GpuTile), VkDeviceSize(tile) * sizeof(gpu::GpuTile));
}

// The tile's hint colours in the scene's table (kMaxHintColors at most;
// past that, a tile's new colours draw without a hint); entry k of the
// result is the scene's hint for the tile's hint k.
std::vector<uint8_t> SceneBuffers::mergeHints(vk::Context& ctx, const std::vector<glm::vec3>& colours) {
    std::vector<uint8_t> map(colours.size() + 1, 0);
    for (size_t k = 0; k < colours.size(); ++k) {
        auto it = std::find(hintColors_.begin(), hintColors_.end(), colours[k]);
        if (it == hintColors_.end() && hintColors_.size() < city::kMaxHintColors) {
            hintColors_.push_back(colours[k]);
            const gpu::vec4 entry(colours[k], 1.0f);
            vk::uploadBuffer(ctx, hints_, &entry, sizeof entry, hintColors_.size() * sizeof(gpu::vec4));
            it = hintColors_.end() - 1;
        }
        if (it != hintColors_.end()) map[k + 1] = uint8_t(1 + (it - hintColors_.begin()));
    }
    hintCount_ = uint32_t(hintColors_.size());
    return map;
}

bool SceneBuffers::placeTile(vk::Context& ctx, const PreparedTile& t) {
    if (!pools_) throw Error("scene: placeTile on a scene that is not streamed");
    if (t.tile + 1 >= tileRecords_.size()) throw Error("scene: no tile " + std::to_string(t.tile));
    TileRanges sizes;
    sizes.vertexCount = t.vertices.size();
    sizes.indexCount = t.indices.size();
    sizes.edgeCount = t.edges.size();
    sizes.recordCount = t.records.size();
    sizes.clusterCount = t.clusters.size();
    const std::optional<TileRanges> r = pools_->place(t.tile, sizes);
    if (!r) return false;
    const uint32_t objectBase = uint32_t(r->firstRecord), vertexBase = uint32_t(r->firstVertex);
    const uint32_t indexBase = uint32_t(r->firstIndex), edgeBase = uint32_t(r->firstEdge);
    const std::vector<uint8_t> hints = mergeHints(ctx, t.hintColors);

    std::vector<FaceVertex> vertices = t.vertices;
    for (FaceVertex& v : vertices) {
        const uint32_t b = v.material >> MATERIAL_BUILDING_SHIFT;
        if (b != 0xffffffu) v.material = (v.material & ((1u << MATERIAL_BUILDING_SHIFT) - 1u)) |
                                         ((b + objectBase) << MATERIAL_BUILDING_SHIFT);
        const uint8_t h = uint8_t(v.normal[3]);
        v.normal[3] = int8_t(h < hints.size() ? hints[h] : 0);
    }
    std::vector<uint32_t> indices = t.indices;
    for (uint32_t& i : indices) i += vertexBase;
    std::vector<gpu::GpuEdge> edges = t.edges;
    for (gpu::GpuEdge& e : edges)
        if (e.building != city::kNoBuilding) e.building += objectBase;
    std::vector<gpu::GpuObject> records = t.records;
    for (gpu::GpuObject& o : records) {
        o.firstIndex += indexBase;
        o.coarseFirstIndex += indexBase;
        o.firstEdge += edgeBase;
        o.identity += objectBase;
        o.cluster += uint32_t(r->firstCluster);
        o.tile = t.tile;
    }
    std::vector<gpu::GpuCluster> clusters = t.clusters;
    for (gpu::GpuCluster& k : clusters) k.firstObject += objectBase;

    uploadRange(ctx, vertices_, vertices, r->firstVertex);
    uploadRange(ctx, walls_, t.walls, r->firstVertex);
    uploadRange(ctx, indices_, indices, r->firstIndex);
    uploadRange(ctx, edges_.pool(), edges, r->firstEdge);
    uploadRange(ctx, objects_.recordPool(), records, r->firstRecord);
    uploadRange(ctx, objects_.clusterPool(), clusters, r->firstCluster);
    gpu::GpuTile& tile = tileRecords_[t.tile];
    tile.flags |= TILE_FLAG_RESIDENT;
    tile.firstObject = objectBase;
    tile.objectCount = t.objects;
    uploadTile(ctx, t.tile);
    return true;
}

bool SceneBuffers::removeTile(vk::Context& ctx, uint32_t tile) {
    if (!pools_) throw Error("scene: removeTile on a scene that is not streamed");
    if (tile + 1 >= tileRecords_.size()) throw Error("scene: no tile " + std::to_string(tile));
    const std::optional<TileRanges> r = pools_->remove(tile);
    if (!r) return false;
    // Vacant records and empty clusters where it was: a later tile that
    // takes fewer records of the range leaves none of these drawn twice.
    uploadRange(ctx, objects_.recordPool(),
                std::vector<gpu::GpuObject>(r->recordCount, vacantRecord(uint32_t(tileRecords_.size() - 1))),
                r->firstRecord);
    uploadRange(ctx, objects_.clusterPool(), std::vector<gpu::GpuCluster>(r->clusterCount), r->firstCluster);
    gpu::GpuTile& t = tileRecords_[tile];
    t.flags &= ~TILE_FLAG_RESIDENT;
    t.objectCount = 0;
    uploadTile(ctx, tile);
    return true;
}

void SceneBuffers::markTileEmpty(vk::Context& ctx, uint32_t tile) {
    if (tile + 1 >= tileRecords_.size()) throw Error("scene: no tile " + std::to_string(tile));
    if (pools_ && pools_->find(tile)) removeTile(ctx, tile);
    gpu::GpuTile& t = tileRecords_[tile];
    t.flags = (t.flags & ~TILE_FLAG_CONTENT) | TILE_FLAG_RESIDENT;
    uploadTile(ctx, tile);
}

}  // namespace vedute::render
