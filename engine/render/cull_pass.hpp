// The cull pass: one compute dispatch per frame over every object (frustum
// test, edge LOD tier) writing compacted indirect draw commands and their
// counts; the tone and edge passes then draw with vkCmdDraw*IndirectCount,
// two draw calls whatever the city size. Barriers toward the passes that
// read the commands come from the frame's pass list (pass_list.hpp).
#pragma once

#include "render/cull_reference.hpp"
#include "render/frame_pass.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <array>
#include <memory>

namespace vedute::vk { class Context; }

namespace vedute::render {

class SceneBuffers;
struct CullPipelines;

class CullPass {
public:
    static constexpr uint32_t kSlots = kFramesInFlight;

    // subgroupScatter: rank commands with subgroup arithmetic where the
    // device has it (false: the shared-memory fallback, for tests).
    // pipelines: shared with other scenes' passes (cull_pipelines.hpp);
    // null: its own.
    CullPass(vk::Context& ctx, const SceneBuffers& scene, bool subgroupScatter = true,
             std::shared_ptr<const CullPipelines> pipelines = nullptr);

    // Records: clear the counters and dispatch; no waits. The barriers
    // toward the passes that draw from the results come from the frame's
    // pass list (their declared uses); only the copy of the counters for the
    // host (SINGLE and LATE) is ordered here. With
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
    // A shadow map cascade's receiver grid (CULL_FLAG_RECEIVERS, read by
    // the slot's dispatches; SHADOW_RECEIVER_WORDS words at offset); until
    // set, a grid that is never read.
    void setReceivers(uint32_t slot, VkBuffer buffer, VkDeviceSize offset);
    // Face commands and count of one phase (SINGLE and EARLY share the first
    // list), the edge commands (written by SINGLE or LATE), and the
    // per-object LOD words the edge shader reads.
    IndirectDraws faceDraws(uint32_t slot, uint32_t phase) const;
    IndirectDraws edgeDraws(uint32_t slot) const;
    // The face commands the tone pass draws in that phase: the merged list
    // when the slot's frame merged its draws (setMerge), else faceDraws().
    // faceDraws() stays one command per drawn record (firstInstance = the
    // record), for the passes that read the object from it (shadows).
    IndirectDraws drawnFaces(uint32_t slot, uint32_t phase) const;
    // The same for edges: merged runs (firstInstance: a record whose LOD
    // word draws as every record's of the run), else edgeDraws().
    IndirectDraws drawnEdges(uint32_t slot) const;
    // Merged draws (off by default; the main view's CullFramePass turns
    // them on from FrameSettings::mergeDraws): after the commands, runs of
    // consecutive drawn records whose ranges are contiguous (edges: and
    // whose LOD words draw alike) become one draw of drawnFaces() and
    // drawnEdges(); a few microseconds a draw on lavapipe. Takes effect
    // from the next SINGLE or EARLY record().
    void setMerge(bool on) { mergeDraws_ = on; }
    VkDeviceAddress objectLodAddress(uint32_t slot) const;
    // Whether a SINGLE or LATE dispatch has recorded which objects are
    // visible (the early phase's guess); without it a frame needs no early phase.
    bool hasHistory() const { return hasHistory_; }
    // Hierarchical culling (on by default): clusters (patches) first, then
    // only the objects of the visible ones; off: every object is tested.
    void setHierarchical(bool on) { hierarchical_ = on; }
    uint32_t clusterCount() const { return clusterCount_; }
    // After the slot's frame completed (the copy is recorded by the SINGLE or LATE record()).
    CullCounts counts(uint32_t slot) const;
    // Records a copy of the slot's per-object LOD words into dst (after record()).
    void copyObjectLod(VkCommandBuffer cmd, uint32_t slot, VkBuffer dst) const;
    // After the slot's frame completed: per tile, 1 when selected (tests).
    std::vector<uint32_t> tileSelection(uint32_t slot) const;
    uint32_t tileCount() const { return tileCount_; }
    // After the slot's frame completed: per-object LOD words (tests).
    std::vector<uint32_t> objectLod(uint32_t slot) const;
    // After the slot's frame completed: the objects whose faces were drawn (tests).
    std::vector<uint32_t> drawnObjects(uint32_t slot) const;
    // After the slot's frame completed: the objects of the face commands in
    // command order (early list, then late).
    std::vector<uint32_t> faceCommandOrder(uint32_t slot) const;
    // After the slot's frame completed: the face commands' index ranges
    // by object (object, firstIndex, indexCount), in command order (tests).
    struct FaceDraw {
        uint32_t object = 0, firstIndex = 0, indexCount = 0;
    };
    std::vector<FaceDraw> faceDraws(uint32_t slot) const;
    // After the slot's frame completed: the face commands of both phases
    // (early list, then late; tests): the merged ones the tone pass drew
    // (drawnFaces()) or, with merged false, the per-record ones (faceDraws()).
    std::vector<VkDrawIndexedIndirectCommand> faceCommands(uint32_t slot, bool merged) const;
    std::vector<VkDrawIndirectCommand> edgeCommands(uint32_t slot, bool merged) const;  // likewise
    uint64_t sceneId() const { return sceneId_; }
    const std::shared_ptr<const CullPipelines>& pipelines() const { return pipelines_; }

private:
    vk::Context& ctx_;
    uint64_t sceneId_;
    uint32_t objects_;
    std::shared_ptr<const CullPipelines> pipelines_;
    // Borrowed from pipelines_.
    const vk::DescriptorSetLayout& layout_;
    const vk::PipelineLayout& pipelineLayout_;
    const vk::Pipeline &classify_, &scan_, &scatter_;  // cull.comp, cull_scan.comp, cull_scatter.comp
    const vk::Pipeline &clusters_, &clusterScan_, &clusterScatter_;  // cull_cluster*.comp
    const vk::Pipeline &mergeCount_, &mergeScan_, &merge_;  // cull_merge*.comp
    const vk::Pipeline& tiles_;  // cull_tiles.comp
    uint32_t tileCount_ = 0;
    vk::DescriptorPool pool_;
    uint32_t groupsX_ = 0, groupsY_ = 0;
    uint32_t clusterCount_ = 0, clusterGroupsX_ = 0, clusterGroupsY_ = 0;
    bool hierarchical_ = true;
    bool hasHistory_ = false;
    bool mergeDraws_ = false;
    vk::Buffer visibility_;  // per object, then per cluster: visible at the end of the last frame (occlusion)
    vk::Buffer noReceivers_;  // bound until setReceivers()
    vk::Image emptyPyramid_;
    vk::Sampler emptySampler_;
    struct Slot {
        vk::Buffer uniforms, faceCommands, edgeCommands, counters, countersHost, objectLod, groups, clusterWork;
        vk::Buffer drawRanges;  // CULL_BINDING_DRAW_RANGES
        vk::Buffer tileSelection;  // CULL_BINDING_TILE_SELECTION
        bool merged = false;    // this slot's frame merged its face draws
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    std::array<Slot, kSlots> slots_;

    // The steps of record(): uniforms, fills and the barrier into the phase;
    // the cluster dispatches (hierarchical); the object dispatches; the
    // counters' copy for the host.
    void beginPhase(VkCommandBuffer cmd, Slot& s, const gpu::CullUniforms& u, uint32_t phase) const;
    void recordClusters(VkCommandBuffer cmd, const Slot& s, uint32_t phase) const;
    void recordObjects(VkCommandBuffer cmd, const Slot& s, bool hierarchical, bool deterministic) const;
    void recordMerge(VkCommandBuffer cmd, bool deterministic) const;
    void recordTiles(VkCommandBuffer cmd) const;
    void copyCounts(VkCommandBuffer cmd, const Slot& s) const;
};

}  // namespace vedute::render
