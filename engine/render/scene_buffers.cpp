#include "render/scene_buffers.hpp"

#include "city/mesh.hpp"
#include "core/error.hpp"
#include "render/tile_selection.hpp"
#include "render/wall_coordinates.hpp"
#include "shared_types.h"
#include "vk/context.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

namespace vedute::render {

namespace {
int8_t snorm8(float v) { return int8_t(std::lround(std::fmax(-1.0f, std::fmin(1.0f, v)) * 127.0f)); }
}  // namespace

FaceVertex faceVertex(const city::MeshVertex& v) {
    return {{v.pos.x, v.pos.y, v.pos.z},
            {snorm8(v.normal.x), snorm8(v.normal.y), snorm8(v.normal.z), int8_t(v.hint)},
            packMaterial(uint8_t(v.surface), v.landmark, v.building)};
}

uint32_t packMaterial(uint8_t surfaceClass, bool landmark, uint32_t building) {
    uint32_t b = building == city::kNoBuilding ? 0xffffffu : (building & 0xffffffu);
    return (surfaceClass & MATERIAL_CLASS_MASK) | (landmark ? MATERIAL_LANDMARK_BIT : 0u) |
           (b << MATERIAL_BUILDING_SHIFT);
}

SceneBuffers::SceneBuffers(vk::Context& ctx, const city::CityMesh& mesh, const SceneOptions& options)
    : SceneBuffers(ctx, mesh, cutScene(mesh, options.coarseForms), options.expandedEdges, options.partBounds) {}

SceneBuffers::Cut SceneBuffers::cutScene(const city::CityMesh& mesh, bool coarseForms) {
    Cut c;
    c.objects = cutObjects(mesh);
    if (coarseForms) c.coarse = coarseGeometry(mesh, c.objects);
    return c;
}

SceneBuffers::SceneBuffers(vk::Context& ctx, const city::CityMesh& mesh, const Cut& cut, bool expandedEdges,
                           PartBounds partBounds)
    : edges_(ctx, mesh, cut.objects.edgeOrder, expandedEdges), objects_(ctx, mesh, cut.objects, partBounds, &cut.coarse),
      groundFirst_(mesh.groundFirstIndex), groundCount_(mesh.groundIndexCount) {
    static std::atomic<uint64_t> nextId{1};
    id_ = nextId.fetch_add(1);
    boundsMin_ = mesh.boundsMin;
    boundsMax_ = mesh.boundsMax;
    closedShells_ = mesh.closedShells;
    if (mesh.indices.empty() && mesh.edges.empty()) throw Error("scene: the mesh has no faces and no edges");
    if (mesh.indices.size() % 3 != 0) throw Error("scene: index count is not a multiple of 3");
    if (mesh.hintColors.size() > city::kMaxHintColors)
        throw Error("scene: more than " + std::to_string(city::kMaxHintColors) + " colour hints");
    const size_t hints = mesh.hintColors.size();
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        if (mesh.vertices[i].hint > hints)
            throw Error("scene: vertex " + std::to_string(i) + " has colour hint " +
                        std::to_string(mesh.vertices[i].hint) + " but the mesh has " + std::to_string(hints));
    // Colour hints: a full table (any 8-bit index reads inside it), entry 0 "none".
    static_assert(city::kMaxHintColors < HINT_TABLE_SIZE);
    std::vector<gpu::vec4> table(HINT_TABLE_SIZE, gpu::vec4(0.0f));
    for (size_t k = 0; k < hints; ++k) table[k + 1] = gpu::vec4(mesh.hintColors[k], 1.0f);
    hintCount_ = uint32_t(hints);
    hints_ = vk::Buffer(ctx, table.size() * sizeof(gpu::vec4),
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                            VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        vk::MemoryUse::DeviceLocal, "colour hints");
    vk::uploadBuffer(ctx, hints_, table.data(), table.size() * sizeof(gpu::vec4));
    uploadFaces(ctx, mesh, cut);
    indexCount_ = uint32_t(mesh.indices.size());
    directIndices_ = indexCount_;
    directEdges_ = uint32_t(mesh.edges.size());
    for (const auto& r : mesh.buildings)
        if (r.generalized) {
            directIndices_ = std::min(directIndices_, r.firstIndex);
            directEdges_ = std::min(directEdges_, r.firstEdge);
        }
    vertexCount_ = uint32_t(mesh.vertices.size());
    uploadTiles(ctx, mesh);
}

void SceneBuffers::uploadTiles(vk::Context& ctx, const city::CityMesh& mesh) {
    tileRecords_ = tileRecords(mesh);
    createTileTable(ctx);
}

void SceneBuffers::createTileTable(vk::Context& ctx) {
    // One workgroup row of the tile dispatch (cull_pass.cpp): 65,535 groups.
    constexpr size_t kMaxSceneTiles = size_t(65535) * CULL_GROUP_SIZE;
    if (tileRecords_.size() > kMaxSceneTiles) throw Error("scene: more than " + std::to_string(kMaxSceneTiles) + " tiles");
    tiles_ = vk::Buffer(ctx, std::max<size_t>(tileRecords_.size(), 1) * sizeof(gpu::GpuTile),
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        vk::MemoryUse::DeviceLocal, "tiles");
    if (!tileRecords_.empty())
        vk::uploadBuffer(ctx, tiles_, tileRecords_.data(), tileRecords_.size() * sizeof(gpu::GpuTile));
}

void SceneBuffers::setTileResident(vk::Context& ctx, uint32_t tile, bool resident) {
    if (tile >= tileRecords_.size()) throw Error("scene: no tile " + std::to_string(tile));
    gpu::GpuTile& t = tileRecords_[tile];
    const uint32_t flags = resident ? (t.flags | TILE_FLAG_RESIDENT) : (t.flags & ~TILE_FLAG_RESIDENT);
    if (flags == t.flags) return;
    t.flags = flags;
    ++tileVersion_;
    vk::uploadBuffer(ctx, tiles_, &t, sizeof t, VkDeviceSize(tile) * sizeof(gpu::GpuTile));
}

void SceneBuffers::setTilesResident(vk::Context& ctx, const std::vector<std::pair<uint32_t, bool>>& tiles) {
    uint32_t lo = UINT32_MAX, hi = 0;
    for (const auto& [tile, resident] : tiles) {
        if (tile >= tileRecords_.size()) throw Error("scene: no tile " + std::to_string(tile));
        gpu::GpuTile& t = tileRecords_[tile];
        const uint32_t flags = resident ? (t.flags | TILE_FLAG_RESIDENT) : (t.flags & ~TILE_FLAG_RESIDENT);
        if (flags == t.flags) continue;
        t.flags = flags;
        lo = std::min(lo, tile), hi = std::max(hi, tile);
    }
    if (lo > hi) return;
    ++tileVersion_;
    vk::uploadBuffer(ctx, tiles_, &tileRecords_[lo], VkDeviceSize(hi - lo + 1) * sizeof(gpu::GpuTile),
                     VkDeviceSize(lo) * sizeof(gpu::GpuTile));
}

// Vertices, wall coordinates and indices: the mesh's (in the cut's order),
// then the coarse forms' (geometry_lod.hpp).
void SceneBuffers::uploadFaces(vk::Context& ctx, const city::CityMesh& mesh, const Cut& cut) {
    const CoarseGeometry& coarse = cut.coarse;
    const size_t meshVerts = mesh.vertices.size(), vertexTotal = meshVerts + coarse.vertices.size();
    // Edge-only scenes keep tiny face buffers so bindings stay valid.
    const size_t indexTotal = mesh.indices.size() + coarse.indices.size();
    VkDeviceSize vbytes = std::max<size_t>(vertexTotal, 1) * sizeof(FaceVertex);
    VkDeviceSize ibytes = std::max<size_t>(indexTotal, 3) * sizeof(uint32_t);
    vertices_ = vk::Buffer(ctx, vbytes,
                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryUse::DeviceLocal, "vertex buffer");
    indices_ = vk::Buffer(ctx, ibytes,
                          VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                              VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          vk::MemoryUse::DeviceLocal, "index buffer");
    // Converted chunk by chunk into the staging memory: no host copy of every vertex.
    vk::uploadGenerated(ctx, vertices_, vertexTotal, sizeof(FaceVertex), [&](size_t first, size_t n, void* out) {
        auto* dst = static_cast<FaceVertex*>(out);
        for (size_t i = first; i < first + n; ++i)
            *dst++ = faceVertex(i < meshVerts ? mesh.vertices[i] : coarse.vertices[i - meshVerts]);
    });
    const std::vector<WallVertex> walls = wallCoordinates(mesh);
    const std::vector<WallVertex> coarseWalls = coarseWallCoordinates(coarse, uint32_t(meshVerts));
    walls_ = vk::Buffer(ctx, std::max<size_t>(walls.size() + coarseWalls.size(), 1) * sizeof(WallVertex),
                        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        vk::MemoryUse::DeviceLocal, "wall coordinates");
    vk::uploadBuffer(ctx, walls_, walls.data(), walls.size() * sizeof(WallVertex));
    vk::uploadBuffer(ctx, walls_, coarseWalls.data(), coarseWalls.size() * sizeof(WallVertex),
                     walls.size() * sizeof(WallVertex));
    const std::vector<uint32_t>& indices = cut.objects.indices.empty() ? mesh.indices : cut.objects.indices;
    vk::uploadBuffer(ctx, indices_, indices.data(), indices.size() * sizeof(uint32_t));
    if (!coarse.indices.empty())
        vk::uploadBuffer(ctx, indices_, coarse.indices.data(), coarse.indices.size() * sizeof(uint32_t),
                         indices.size() * sizeof(uint32_t));
}

}  // namespace vedute::render
