#include "stream/stream_layout.hpp"

#include "core/error.hpp"
#include "render/tile_selection.hpp"
#include "vk/context.hpp"

#include <algorithm>

namespace vedute::stream {

namespace {

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1u << 19)) >> 20) + " MiB"; }

constexpr uint64_t kMaxRecords = 0xffffffu;  // a vertex's material names its object in 24 bits

// Each pool within what the device allows of one buffer (the rest of the
// budget then goes unused: the report's GPU bytes say how much).
void clampToDevice(render::PoolCapacity& c, const DeviceLimits& d) {
    auto clamp = [](uint64_t& n, uint64_t bytesEach, uint64_t limit) { n = std::min(n, limit / bytesEach); };
    clamp(c.vertices, sizeof(render::FaceVertex), d.allocationBytes);
    clamp(c.indices, sizeof(uint32_t), d.allocationBytes);
    c.indices -= c.indices % 3;
    clamp(c.edges, sizeof(gpu::GpuEdge), d.allocationBytes);
    clamp(c.records, sizeof(gpu::GpuObject), std::min(d.allocationBytes, d.storageRange));
    c.records = std::min(c.records, kMaxRecords);
    clamp(c.clusters, sizeof(gpu::GpuCluster), std::min(d.allocationBytes, d.storageRange));
}

// Tile records with no content resident; a tile without content resident
// once all its children are (children come after their parent).
std::vector<gpu::GpuTile> tileTable(const models::StreamedTileset& ts) {
    city::CityMesh skeleton;
    skeleton.tiles = ts.tiles;
    for (size_t t = 0; t < ts.tiles.size(); ++t) skeleton.tiles[t].objectCount = ts.contents[t].empty() ? 0 : 1;
    std::vector<gpu::GpuTile> records = render::tileRecords(skeleton);
    for (size_t t = records.size(); t-- > 0;) {
        gpu::GpuTile& r = records[t];
        r.objectCount = 0;
        bool resident = ts.contents[t].empty();
        for (uint32_t c = r.firstChild; c < r.firstChild + r.childCount && resident; ++c)
            resident = (records[c].flags & TILE_FLAG_RESIDENT) != 0u;
        r.flags = resident ? (r.flags | TILE_FLAG_RESIDENT) : (r.flags & ~TILE_FLAG_RESIDENT);
    }
    return records;
}

}  // namespace

DeviceLimits deviceLimits(const vk::Context& ctx) {
    DeviceLimits d;
    const VkPhysicalDeviceMemoryProperties& m = ctx.memoryProperties();
    for (uint32_t h = 0; h < m.memoryHeapCount; ++h)
        if (m.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) d.heapBytes = std::max(d.heapBytes, m.memoryHeaps[h].size);
    VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 p{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &m3};
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice(), &p);
    d.allocationBytes = m3.maxMemoryAllocationSize;
    d.storageRange = p.properties.limits.maxStorageBufferRange;
    return d;
}

render::StreamedSceneLayout streamedLayout(const models::StreamedTileset& ts, uint64_t gpuBytes,
                                           const DeviceLimits& device, const std::string& deviceName) {
    const uint64_t most = uint64_t(double(device.heapBytes) * kMaxHeapShare);
    if (gpuBytes > most)
        throw Error("GPU budget " + mib(gpuBytes) + " is more than " + deviceName + "'s device memory allows (" +
                    mib(most) + " of its " + mib(device.heapBytes) + "; the rest is the renderer's)");
    render::StreamedSceneLayout l;
    l.tiles = tileTable(ts);
    // Fixed costs first: the tile table (with the vacant tile) and the colour hints.
    const uint64_t fixed = (l.tiles.size() + 1) * sizeof(gpu::GpuTile) + HINT_TABLE_SIZE * sizeof(gpu::vec4) + 4096;
    if (gpuBytes <= fixed + (1u << 20))
        throw Error("GPU budget " + mib(gpuBytes) + " cannot hold the tile table of " +
                    std::to_string(ts.tiles.size()) + " tiles and a first tile (at least " + mib(fixed + (2u << 20)) + ")");
    l.capacity = render::poolCapacityFor(gpuBytes - fixed);
    clampToDevice(l.capacity, device);
    l.boundsMin = ts.boundsMin;
    l.boundsMax = ts.boundsMax;
    return l;
}

}  // namespace vedute::stream
