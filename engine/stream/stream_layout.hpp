// A streamed scene's layout for a GPU budget on one device (issue 15): the
// tileset's tile records (content to come: not resident; a tile without
// content resident when all its children are) and pools shared out by
// what tiles hold, cut to what the device allows of one buffer.
#pragma once

#include "models/tileset_stream.hpp"
#include "render/scene_buffers.hpp"

#include <cstdint>
#include <string>

namespace vedute::vk { class Context; }

namespace vedute::stream {

// What one device allows: its largest device-local heap, one allocation,
// and one storage buffer binding (object, cluster and tile records).
struct DeviceLimits {
    uint64_t heapBytes = 0, allocationBytes = 0, storageRange = 0;
};
DeviceLimits deviceLimits(const vk::Context& ctx);

// The share of a device's heap a budget may take: the rest is the
// renderer's (cull lists, shadow candidates, targets: they grow with the
// pools' records and edges).
inline constexpr double kMaxHeapShare = 0.75;

// Throws vedute::Error (one line) when the budget is more than
// kMaxHeapShare of the heap, or cannot hold the tile table and a first tile.
render::StreamedSceneLayout streamedLayout(const models::StreamedTileset& ts, uint64_t gpuBytes,
                                           const DeviceLimits& device, const std::string& deviceName);

}  // namespace vedute::stream
