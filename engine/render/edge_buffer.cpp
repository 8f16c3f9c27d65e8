#include "render/edge_buffer.hpp"

#include "city/mesh.hpp"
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

std::vector<gpu::GpuEdge> packEdges(const city::CityMesh& mesh, const std::vector<uint32_t>& order) {
    std::vector<gpu::GpuEdge> out(mesh.edges.size());
    uint32_t lastBuilding = city::kNoBuilding, local = 0;
    for (size_t i = 0; i < mesh.edges.size(); ++i) {
        const city::MeshEdge& e = mesh.edges[i];
        local = e.building == lastBuilding ? local + 1 : 0;
        lastBuilding = e.building;
        bool landmark = false;
        if (e.building != city::kNoBuilding && e.building < mesh.buildings.size()) {
            const auto& r = mesh.buildings[e.building];
            if (r.indexCount > 0) landmark = mesh.vertices[mesh.indices[r.firstIndex]].landmark;
        }
        gpu::GpuEdge& g = out[i];
        g.p0 = e.p0;
        g.importance = e.importance;
        g.p1 = e.p1;
        g.building = e.building;
        g.n0 = packSnorm8(e.n0.x, e.n0.y, e.n0.z);
        g.n1 = packSnorm8(e.n1.x, e.n1.y, e.n1.z);
        g.classFlags = uint32_t(e.cls) | (landmark ? EDGE_LANDMARK_BIT : 0u);
        g.seed = edgeSeed(e.building, local);
    }
    if (order.empty()) return out;
    std::vector<gpu::GpuEdge> ordered(out.size());
    for (size_t k = 0; k < out.size(); ++k) ordered[k] = out[order[k]];
    return ordered;
}

EdgeBuffer::EdgeBuffer(vk::Context& ctx, const city::CityMesh& mesh, const std::vector<uint32_t>& order,
                       bool withExpanded) {
    std::vector<gpu::GpuEdge> edges = packEdges(mesh, order);
    count_ = uint32_t(edges.size());
    // Keep a valid (tiny) buffer even without edges so the pass can bind it.
    VkDeviceSize bytes = std::max<VkDeviceSize>(sizeof(gpu::GpuEdge), edges.size() * sizeof(gpu::GpuEdge));
    buffer_ = vk::Buffer(ctx, bytes,
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::DeviceLocal, "edge buffer");
    if (!edges.empty()) vk::uploadBuffer(ctx, buffer_, edges.data(), edges.size() * sizeof(gpu::GpuEdge));
    if (withExpanded && !edges.empty()) {
        std::vector<gpu::GpuEdge> six;
        six.reserve(edges.size() * 6);
        for (const auto& e : edges) six.insert(six.end(), 6, e);
        expanded_ = vk::Buffer(ctx, six.size() * sizeof(gpu::GpuEdge),
                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               vk::MemoryUse::DeviceLocal, "pre-expanded edge vertices");
        vk::uploadBuffer(ctx, expanded_, six.data(), six.size() * sizeof(gpu::GpuEdge));
    }
}

}  // namespace vedute::render
