// What a drawing pass draws: one type whoever built it. The GPU cull pass
// fills the indirect part (commands and a count in its buffers); the host
// fills the direct part (the ground, everything at once, or one command per
// host-culled object). A drawing pass binds its pipeline once and calls
// recordFaces / recordEdges: one record path for every source.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

namespace vedute::render {

// Commands written by the GPU: `commands` at `offset`, their number at
// `countOffset` in `count`, at most `maxDraws`.
struct IndirectDraws {
    VkBuffer commands = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkBuffer count = VK_NULL_HANDLE;
    VkDeviceSize countOffset = 0;
    uint32_t maxDraws = 0;
    explicit operator bool() const { return commands != VK_NULL_HANDLE && maxDraws > 0; }
};

struct DrawList {
    // Faces: the host commands first (recorded one by one), then the indirect ones.
    std::span<const VkDrawIndexedIndirectCommand> faces;
    IndirectDraws indirectFaces;
    // Edges as stroke quads, 6 vertices per edge, firstInstance = object.
    std::span<const VkDrawIndirectCommand> edges;
    IndirectDraws indirectEdges;
    // Per-object LOD words (tier | fade << 16, see shared_types.h) the edge
    // shader reads through this address; 0: no LOD, every edge drawn full.
    VkDeviceAddress objectLod = 0;
    // Host-culled frames (a baseline): one draw of each drawn object's edges
    // (6 vertices an edge, firstInstance = object), the shadow pass's casters.
    // Empty: the cull pass's face lists say which, or (no culling) every object.
    std::span<const VkDrawIndirectCommand> casters;

    void recordFaces(VkCommandBuffer cmd) const;  // indexed draws
    void recordEdges(VkCommandBuffer cmd) const;  // non-indexed draws
    bool hasFaces() const { return !faces.empty() || bool(indirectFaces); }
    bool hasEdges() const { return !edges.empty() || bool(indirectEdges); }
};

}  // namespace vedute::render
