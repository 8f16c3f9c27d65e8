#include "render/scene_pools.hpp"

#include "core/error.hpp"
#include "render/scene_buffers.hpp"
#include "render/wall_coordinates.hpp"
#include "shared_types.h"

#include <algorithm>
#include <string>

namespace vedute::render {

namespace {

constexpr uint64_t kVertexBytes = sizeof(FaceVertex) + sizeof(WallVertex);

// Elements per building of a synthetic city's tileset, every level
// (measured on the 20k city written by vedute-citygen --tileset and
// streamed whole, TileStreaming test): 78.5 vertices (glTF content: a
// triangle's corners each their own), 78.5 indices, 40.5 edges (trees'
// crowns included), 1.1 records (the inner tiles' prisms) and 0.02
// clusters per building. A wide view of a large city wants its coarse
// levels, which are mostly records (a prism each; the 10M city's street
// path filled a 1.1 record pool with half the vertices free), so records
// get four a building, and clusters a tenth (0.02 used: runs of
// records cut at every tile, shorter in other models).
struct PerBuilding {
    double vertices = 78.5, indices = 78.5, edges = 40.5, records = 4.0, clusters = 0.1;
};

}  // namespace

uint64_t PoolCapacity::bytes() const {
    return vertices * kVertexBytes + indices * sizeof(uint32_t) + edges * sizeof(gpu::GpuEdge) +
           records * sizeof(gpu::GpuObject) + clusters * sizeof(gpu::GpuCluster);
}

PoolCapacity poolCapacityFor(uint64_t bytes) {
    const PerBuilding k;
    const double perBuilding = k.vertices * kVertexBytes + k.indices * sizeof(uint32_t) +
                               k.edges * sizeof(gpu::GpuEdge) + k.records * sizeof(gpu::GpuObject) +
                               k.clusters * sizeof(gpu::GpuCluster);
    const double buildings = double(bytes) / perBuilding;
    PoolCapacity c;
    c.vertices = uint64_t(buildings * k.vertices);
    c.indices = uint64_t(buildings * k.indices) / 3 * 3;
    c.edges = uint64_t(buildings * k.edges);
    c.records = uint64_t(buildings * k.records);
    c.clusters = uint64_t(buildings * k.clusters);
    return c;
}

ScenePools::ScenePools(const PoolCapacity& capacity)
    : capacity_(capacity), vertices_(capacity.vertices), indices_(capacity.indices), edges_(capacity.edges),
      records_(capacity.records), clusters_(capacity.clusters) {}

bool ScenePools::fits(const TileRanges& s) const {
    return s.vertexCount <= vertices_.largestFree() && s.indexCount <= indices_.largestFree() &&
           s.edgeCount <= edges_.largestFree() && s.recordCount <= records_.largestFree() &&
           s.clusterCount <= clusters_.largestFree();
}

std::optional<TileRanges> ScenePools::place(uint32_t tile, const TileRanges& s) {
    if (placed_.count(tile)) throw Error("scene pools: tile " + std::to_string(tile) + " is already placed");
    if (!fits(s)) return std::nullopt;
    TileRanges r = s;
    // fits() checked every pool's longest free range: none of these fails.
    r.firstVertex = *vertices_.allocate(s.vertexCount);
    r.firstIndex = *indices_.allocate(s.indexCount);
    r.firstEdge = *edges_.allocate(s.edgeCount);
    r.firstRecord = *records_.allocate(s.recordCount);
    r.firstCluster = *clusters_.allocate(s.clusterCount);
    placed_.emplace(tile, r);
    return r;
}

std::optional<TileRanges> ScenePools::remove(uint32_t tile) {
    auto it = placed_.find(tile);
    if (it == placed_.end()) return std::nullopt;
    const TileRanges r = it->second;
    placed_.erase(it);
    vertices_.release(r.firstVertex, r.vertexCount);
    indices_.release(r.firstIndex, r.indexCount);
    edges_.release(r.firstEdge, r.edgeCount);
    records_.release(r.firstRecord, r.recordCount);
    clusters_.release(r.firstCluster, r.clusterCount);
    return r;
}

const TileRanges* ScenePools::find(uint32_t tile) const {
    auto it = placed_.find(tile);
    return it == placed_.end() ? nullptr : &it->second;
}

PoolCapacity ScenePools::used() const {
    PoolCapacity u;
    u.vertices = vertices_.used(), u.indices = indices_.used(), u.edges = edges_.used();
    u.records = records_.used(), u.clusters = clusters_.used();
    return u;
}

std::optional<uint32_t> ScenePools::tileOfRecord(uint64_t record) const {
    for (const auto& [tile, r] : placed_)
        if (record >= r.firstRecord && record < r.firstRecord + r.recordCount) return tile;
    return std::nullopt;
}

const TileRanges* ScenePools::rangesOf(uint32_t tile) const {
    const auto it = placed_.find(tile);
    return it == placed_.end() ? nullptr : &it->second;
}

uint64_t ScenePools::usedBytes() const {
    return vertices_.used() * kVertexBytes + indices_.used() * sizeof(uint32_t) + edges_.used() * sizeof(gpu::GpuEdge) +
           records_.used() * sizeof(gpu::GpuObject) + clusters_.used() * sizeof(gpu::GpuCluster);
}

}  // namespace vedute::render
