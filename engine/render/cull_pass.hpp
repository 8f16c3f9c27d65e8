// The cull pass: one compute dispatch per frame over every object (frustum
// test, edge LOD tier) writing compacted indirect draw commands and their
// counts; the tone and edge passes then draw with vkCmdDraw*IndirectCount,
// two draw calls whatever the city size.
#pragma once

#include "render/cull_reference.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <array>

namespace vedute::vk { class Context; }

namespace vedute::render {

class SceneBuffers;

struct CullCounts {
    uint32_t faceDraws = 0;  // objects whose faces were drawn (both phases with occlusion)
    uint32_t edgeDraws = 0, fullTier = 0, middleTier = 0, edgesDrawn = 0, frustumCulled = 0;
    uint32_t prismsDrawn = 0;    // generalized patches
    uint32_t generalizedAway = 0;  // objects left out by generalization
    uint32_t lateFaceDraws = 0;    // of faceDraws, drawn in the late (occlusion) phase
    uint32_t occluded = 0;         // hidden by the depth pyramid (all objects of hidden clusters, see shared_types.h)
    uint32_t clustersVisible = 0;  // hierarchical culling: clusters whose objects were tested
    uint32_t edgesFull = 0;        // of edgesDrawn, those drawn with full strokes (the rest: middle only)
    uint32_t clustersOccluded = 0; // clusters dropped whole by the occlusion test (their objects: in occluded)
};

// Where the passes find the cull pass's output for one frame slot.
struct CullOutput {
    VkBuffer faceCommands = VK_NULL_HANDLE;
    VkBuffer edgeCommands = VK_NULL_HANDLE;
    VkBuffer counters = VK_NULL_HANDLE;     // uint[CULL_COUNTERS], see shared_types.h
    VkDeviceAddress objectLod = 0;          // uint per object: tier | fade << 16
    uint32_t maxDraws = 0;
    VkDeviceSize faceOffset = 0;             // where this phase's face commands start (bytes)
    VkDeviceSize faceCountOffset = 0;        // where its count is in `counters` (bytes)
};

class CullPass {
public:
    static constexpr uint32_t kSlots = 2;

    // subgroupScatter: rank commands with subgroup arithmetic where the
    // device has it (false: the shared-memory fallback, for tests).
    CullPass(vk::Context& ctx, const SceneBuffers& scene, bool subgroupScatter = true);

    // Records: clear the counters, dispatch, and make the results visible to
    // indirect draws and vertex shaders. No waits. With
    // CULL_FLAG_DETERMINISTIC in u, commands are placed in object order by
    // two more dispatches (prefix sums) instead of atomics.
    // phase: CULL_PHASE_SINGLE, or EARLY then (after the depth pyramid is
    // built from the early faces) LATE, with CULL_FLAG_OCCLUSION in u. The
    // early call clears the counters and writes the uniforms; the late one
    // uses them.
    void record(VkCommandBuffer cmd, uint32_t slot, const gpu::CullUniforms& u, uint32_t phase = CULL_PHASE_SINGLE);
    // The depth pyramid the late phase tests against (a view of all levels in
    // GENERAL layout); VK_NULL_HANDLE (and the default): a 1x1 "nothing
    // drawn" pyramid. Call before each record() of the slot.
    void setPyramid(uint32_t slot, VkImageView view, VkSampler sampler);
    // Face commands and count of one phase (SINGLE and EARLY share the first list).
    CullOutput output(uint32_t slot, uint32_t phase = CULL_PHASE_SINGLE) const;
    // Hierarchical culling (on by default): clusters (patches) first, then
    // only the objects of the visible ones; off: every object is tested.
    void setHierarchical(bool on) { hierarchical_ = on; }
    uint32_t clusterCount() const { return clusterCount_; }
    // After the slot's frame completed (the copy is recorded by the SINGLE or LATE record()).
    CullCounts counts(uint32_t slot) const;
    // Records a copy of the slot's per-object LOD words into dst (after record()).
    void copyObjectLod(VkCommandBuffer cmd, uint32_t slot, VkBuffer dst) const;
    // After the slot's frame completed: per-object LOD words (tests).
    std::vector<uint32_t> objectLod(uint32_t slot) const;
    // After the slot's frame completed: the objects whose faces were drawn (tests).
    std::vector<uint32_t> drawnObjects(uint32_t slot) const;
    // After the slot's frame completed: the objects of the face commands in
    // command order (early list, then late).
    std::vector<uint32_t> faceCommandOrder(uint32_t slot) const;
    uint64_t sceneId() const { return sceneId_; }

private:
    vk::Context& ctx_;
    uint64_t sceneId_;
    uint32_t objects_;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline classify_, scan_, scatter_;  // cull.comp, cull_scan.comp, cull_scatter.comp
    vk::Pipeline clusters_, clusterScan_, clusterScatter_;  // cull_cluster*.comp
    uint32_t groupsX_ = 0, groupsY_ = 0;
    uint32_t clusterCount_ = 0, clusterGroupsX_ = 0, clusterGroupsY_ = 0;
    bool hierarchical_ = true;
    vk::Buffer visibility_;  // per object: visible at the end of the last frame (occlusion)
    vk::Image emptyPyramid_;
    vk::Sampler emptySampler_;
    struct Slot {
        vk::Buffer uniforms, faceCommands, edgeCommands, counters, countersHost, objectLod, groups, clusterWork;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    std::array<Slot, kSlots> slots_;
};

}  // namespace vedute::render
