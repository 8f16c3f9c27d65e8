#include "render/edge_buffer.hpp"

#include "city/mesh.hpp"
#include "core/error.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <cmath>

namespace vedute::render {

uint32_t edgeSeed(uint32_t building, uint32_t indexInBuilding) {
    // splitmix64 finaliser over (building, index): well mixed, portable.
    uint64_t z = (uint64_t(building) << 32 | indexInBuilding) + 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return uint32_t((z ^ (z >> 31)) >> 16);
}

uint32_t packSnorm8(float x, float y, float z) {
    auto q = [](float v) { return uint32_t(uint8_t(int8_t(std::lround(std::fmax(-1.0f, std::fmin(1.0f, v)) * 127.0f)))); };
    return q(x) | q(y) << 8 | q(z) << 16;
}

std::vector<uint32_t> edgeRunIndices(const city::CityMesh& mesh) {
    std::vector<uint32_t> local(mesh.edges.size());
    uint32_t lastBuilding = city::kNoBuilding, k = 0;
    for (size_t i = 0; i < mesh.edges.size(); ++i) {
        k = mesh.edges[i].building == lastBuilding ? k + 1 : 0;
        lastBuilding = mesh.edges[i].building;
        local[i] = k;
    }
    return local;
}

gpu::GpuEdge packEdge(const city::CityMesh& mesh, size_t i, uint32_t indexInBuilding) {
    const city::MeshEdge& e = mesh.edges[i];
    bool landmark = false;
    if (e.building != city::kNoBuilding && e.building < mesh.buildings.size()) {
        const auto& r = mesh.buildings[e.building];
        if (r.indexCount > 0) landmark = mesh.vertices[mesh.indices[r.firstIndex]].landmark;
    }
    gpu::GpuEdge g{};
    g.p0 = e.p0;
    g.importance = e.importance;
    g.p1 = e.p1;
    g.building = e.building;
    g.n0 = packSnorm8(e.n0.x, e.n0.y, e.n0.z);
    g.n1 = packSnorm8(e.n1.x, e.n1.y, e.n1.z);
    g.classFlags = uint32_t(e.cls) | (landmark ? EDGE_LANDMARK_BIT : 0u);
    g.seed = edgeSeed(e.building, indexInBuilding);
    return g;
}

std::vector<gpu::GpuEdge> packEdges(const city::CityMesh& mesh, const std::vector<uint32_t>& order) {
    const std::vector<uint32_t> local = edgeRunIndices(mesh);
    std::vector<gpu::GpuEdge> out(mesh.edges.size());
    for (size_t k = 0; k < out.size(); ++k) {
        const size_t i = order.empty() ? k : order[k];
        out[k] = packEdge(mesh, i, local[i]);
    }
    return out;
}

EdgeBuffer::EdgeBuffer(vk::Context& ctx, const city::CityMesh& mesh, const std::vector<uint32_t>& order,
                       bool withExpanded) {
    // Packed on the way into the staging memory, in the cut's order: no host
    // copy of the packed edges (the seeds count edges per building in the
    // mesh's order, kept as 4 bytes an edge).
    const size_t count = mesh.edges.size();
    if (!order.empty() && order.size() != count) throw Error("edge buffer: the edge order has the wrong size");
    const std::vector<uint32_t> local = edgeRunIndices(mesh);
    auto at = [&](size_t k) {
        const size_t i = order.empty() ? k : order[k];
        return packEdge(mesh, i, local[i]);
    };
    count_ = uint32_t(count);
    // Keep a valid (tiny) buffer even without edges so the pass can bind it.
    VkDeviceSize bytes = std::max<VkDeviceSize>(sizeof(gpu::GpuEdge), count * sizeof(gpu::GpuEdge));
    buffer_ = vk::Buffer(ctx, bytes,
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::DeviceLocal, "edge buffer");
    vk::uploadGenerated(ctx, buffer_, count, sizeof(gpu::GpuEdge), [&](size_t first, size_t n, void* out) {
        auto* dst = static_cast<gpu::GpuEdge*>(out);
        for (size_t k = first; k < first + n; ++k) *dst++ = at(k);
    });
    if (withExpanded && count > 0) {
        expanded_ = vk::Buffer(ctx, count * 6 * sizeof(gpu::GpuEdge),
                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               vk::MemoryUse::DeviceLocal, "pre-expanded edge vertices");
        vk::uploadGenerated(ctx, expanded_, count * 6, sizeof(gpu::GpuEdge),
                            [&](size_t first, size_t n, void* out) {
                                auto* dst = static_cast<gpu::GpuEdge*>(out);
                                for (size_t v = first; v < first + n; ++v) *dst++ = at(v / 6);
                            });
    }
}

EdgeBuffer::EdgeBuffer(vk::Context& ctx, uint64_t capacity) {
    if (capacity > UINT32_MAX) throw Error("edge buffer: more than 2^32 edges");
    count_ = uint32_t(capacity);
    buffer_ = vk::Buffer(ctx, std::max<VkDeviceSize>(1, capacity) * sizeof(gpu::GpuEdge),
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::DeviceLocal, "edge pool");
}

}  // namespace vedute::render
