// Where a streamed scene's tiles lie (issue 15): one RangeAllocator per
// GPU pool (vertices with their wall coordinates, indices, edges, object
// records, cluster records) and each resident tile's ranges. Host-side
// bookkeeping only; SceneBuffers writes the GPU side.
#pragma once

#include "render/range_allocator.hpp"

#include <cstdint>
#include <optional>
#include <unordered_map>

namespace vedute::render {

// Elements each pool holds.
struct PoolCapacity {
    uint64_t vertices = 0, indices = 0, edges = 0, records = 0, clusters = 0;
    // Bytes the pools take on the GPU (a vertex: face vertex + wall coordinates).
    uint64_t bytes() const;
};

// The pools for a budget of GPU bytes, shared out by what a synthetic
// city's tiles hold per building (measured: see scene_pools.cpp); a
// model whose tiles hold more of one kind fills that pool first.
PoolCapacity poolCapacityFor(uint64_t bytes);

// A tile's ranges, in elements of each pool.
struct TileRanges {
    uint64_t firstVertex = 0, vertexCount = 0;
    uint64_t firstIndex = 0, indexCount = 0;
    uint64_t firstEdge = 0, edgeCount = 0;
    uint64_t firstRecord = 0, recordCount = 0;
    uint64_t firstCluster = 0, clusterCount = 0;
};

class ScenePools {
public:
    explicit ScenePools(const PoolCapacity& capacity);
    // Ranges for a tile of these sizes in every pool, or nullopt (nothing
    // taken) when some pool has no free range that long. Throws
    // vedute::Error when the tile already has ranges.
    std::optional<TileRanges> place(uint32_t tile, const TileRanges& sizes);
    // Frees the tile's ranges; nullopt when it had none.
    std::optional<TileRanges> remove(uint32_t tile);
    const TileRanges* find(uint32_t tile) const;
    // The tile whose records hold `record`, if any (a scan of the tiles placed).
    std::optional<uint32_t> tileOfRecord(uint64_t record) const;
    // Where a placed tile's ranges lie; nullptr when it is not placed.
    const TileRanges* rangesOf(uint32_t tile) const;
    // Whether a tile of these sizes would fit now (no pool short).
    bool fits(const TileRanges& sizes) const;

    const PoolCapacity& capacity() const { return capacity_; }
    uint64_t usedBytes() const;  // of the ranges in use
    // Elements in use per pool (the report's "which pool filled first").
    PoolCapacity used() const;
    size_t tiles() const { return placed_.size(); }

private:
    PoolCapacity capacity_;
    RangeAllocator vertices_, indices_, edges_, records_, clusters_;
    std::unordered_map<uint32_t, TileRanges> placed_;
};

}  // namespace vedute::render
