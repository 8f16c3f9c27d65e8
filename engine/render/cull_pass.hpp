// The cull pass: one compute dispatch per frame over every object (frustum
// test, edge LOD tier) writing compacted indirect draw commands and their
// counts; the tone and edge passes then draw with vkCmdDraw*IndirectCount,
// two draw calls whatever the city size.
#pragma once

#include "render/cull_reference.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"

#include <array>

namespace vedute::vk { class Context; }

namespace vedute::render {

class SceneBuffers;

struct CullCounts {
    uint32_t faceDraws = 0, edgeDraws = 0, fullTier = 0, middleTier = 0, edgesDrawn = 0, frustumCulled = 0;
    uint32_t prismsDrawn = 0;    // generalized patches
    uint32_t generalizedAway = 0;  // objects left out by generalization
};

// Where the passes find the cull pass's output for one frame slot.
struct CullOutput {
    VkBuffer faceCommands = VK_NULL_HANDLE;
    VkBuffer edgeCommands = VK_NULL_HANDLE;
    VkBuffer counters = VK_NULL_HANDLE;     // uint[CULL_COUNTERS], see shared_types.h
    VkDeviceAddress objectLod = 0;          // uint per object: tier | fade << 16
    uint32_t maxDraws = 0;
};

class CullPass {
public:
    static constexpr uint32_t kSlots = 2;

    CullPass(vk::Context& ctx, const SceneBuffers& scene);

    // Records: clear the counters, dispatch, and make the results visible to
    // indirect draws and vertex shaders. No waits. With
    // CULL_FLAG_DETERMINISTIC in u, commands are placed in object order by
    // two more dispatches (prefix sums) instead of atomics.
    void record(VkCommandBuffer cmd, uint32_t slot, const gpu::CullUniforms& u);
    CullOutput output(uint32_t slot) const;
    // After the slot's frame completed.
    CullCounts counts(uint32_t slot) const;
    // Records a copy of the slot's per-object LOD words into dst (after record()).
    void copyObjectLod(VkCommandBuffer cmd, uint32_t slot, VkBuffer dst) const;
    // After the slot's frame completed: per-object LOD words (tests).
    std::vector<uint32_t> objectLod(uint32_t slot) const;
    // After the slot's frame completed: the objects whose faces were drawn (tests).
    std::vector<uint32_t> drawnObjects(uint32_t slot) const;
    uint64_t sceneId() const { return sceneId_; }

private:
    vk::Context& ctx_;
    uint64_t sceneId_;
    uint32_t objects_;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline classify_, scan_, scatter_;  // cull.comp, cull_scan.comp, cull_scatter.comp
    uint32_t groupsX_ = 0, groupsY_ = 0;
    struct Slot {
        vk::Buffer uniforms, faceCommands, edgeCommands, counters, objectLod, groups;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    std::array<Slot, kSlots> slots_;
};

}  // namespace vedute::render
