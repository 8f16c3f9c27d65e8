// All feature edges of a scene in one storage buffer, read by the edge pass
// through its device address (vertex pulling: no vertex buffers).
#pragma once

#include "vk/buffer.hpp"

#include "shared_types.h"

#include <cstdint>
#include <vector>

namespace vedute::city { struct CityMesh; }
namespace vedute::vk { class Context; }

namespace vedute::render {

// A frame-stable seed per edge: from its building and its index there, so
// an edge keeps its jitter whatever else is in the scene.
uint32_t edgeSeed(uint32_t building, uint32_t indexInBuilding);
uint32_t packSnorm8(float x, float y, float z);
// In the mesh's order, or with `order` (not empty) edge k = mesh.edges[order[k]]
// (ObjectCut::edgeOrder); seeds are the mesh order's either way.
std::vector<gpu::GpuEdge> packEdges(const city::CityMesh& mesh, const std::vector<uint32_t>& order = {});
// Each edge's index within its run of edges of one building (its seed's input).
std::vector<uint32_t> edgeRunIndices(const city::CityMesh& mesh);
// Edge i of the mesh as the GPU reads it.
gpu::GpuEdge packEdge(const city::CityMesh& mesh, size_t i, uint32_t indexInBuilding);

class EdgeBuffer {
public:
    // withExpanded: also build the benchmark baseline's vertex buffer (each
    // edge stored six times, once per quad corner).
    // order: see packEdges.
    EdgeBuffer(vk::Context& ctx, const city::CityMesh& mesh, const std::vector<uint32_t>& order,
               bool withExpanded = false);
    // An empty pool of `capacity` edges (a streamed scene's; SceneBuffers::placeTile fills ranges of it).
    EdgeBuffer(vk::Context& ctx, uint64_t capacity);
    vk::Buffer& pool() { return buffer_; }

    VkDeviceAddress address() const { return buffer_.address(); }
    uint32_t count() const { return count_; }
    uint64_t bytes() const { return (count_ ? buffer_.size() : 0) + (expanded_ ? expanded_.size() : 0); }
    VkBuffer expandedVertices() const { return expanded_.get(); }  // VK_NULL_HANDLE unless built

private:
    vk::Buffer buffer_;
    vk::Buffer expanded_;
    uint32_t count_ = 0;
};

}  // namespace vedute::render
