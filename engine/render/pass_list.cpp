#include "render/pass_list.hpp"

#include "core/error.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/pipeline_stats.hpp"

#include <array>

namespace vedute::render {

namespace {

constexpr VkAccessFlags2 kWriteBits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

// What every pass that renders into the target may do to its attachments.
const std::array<ResourceUse, 2> kAttachmentUses = {{
    {FrameResource::Color, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
    {FrameResource::Depth, VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
}};

// The last writer of each frame resource, and who read it since.
class HazardTracker {
public:
    // One global barrier for the pass's uses: read-after-write and
    // write-after-write make the writes visible; write-after-read waits for the readers.
    void barrierFor(VkCommandBuffer cmd, const std::vector<ResourceUse>& uses) {
        VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        for (const ResourceUse& u : uses) {
            const State& s = state_[size_t(u.resource)];
            if (s.writeStages) {
                b.srcStageMask |= s.writeStages;
                b.srcAccessMask |= s.writeAccess;
                b.dstStageMask |= u.stages;
                b.dstAccessMask |= u.access;
            }
            if ((u.access & kWriteBits) && s.readStages) {
                b.srcStageMask |= s.readStages;
                b.dstStageMask |= u.stages;
            }
        }
        if (b.srcStageMask == 0) return;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &b;
        vkCmdPipelineBarrier2(cmd, &dep);
    }
    void after(const std::vector<ResourceUse>& uses) {
        for (const ResourceUse& u : uses) {
            State& s = state_[size_t(u.resource)];
            if (u.access & kWriteBits) s = {u.stages, u.access & kWriteBits, 0};
            else s.readStages |= u.stages;
        }
    }

private:
    struct State {
        VkPipelineStageFlags2 writeStages = 0;
        VkAccessFlags2 writeAccess = 0;
        VkPipelineStageFlags2 readStages = 0;
    };
    std::array<State, size_t(FrameResource::Count)> state_{};
};

}  // namespace

void PassList::add(std::unique_ptr<FramePass> pass) { passes_.push_back(std::move(pass)); }

std::unique_ptr<FramePass> PassList::replace(std::string_view name, std::unique_ptr<FramePass> pass) {
    for (auto& p : passes_)
        if (name == p->name()) {
            std::swap(p, pass);
            return pass;
        }
    throw Error("renderer: no pass named '" + std::string(name) + "' to replace");
}

void PassList::insertBefore(std::string_view name, std::unique_ptr<FramePass> pass) {
    for (auto it = passes_.begin(); it != passes_.end(); ++it)
        if (name == (*it)->name()) {
            passes_.insert(it, std::move(pass));
            return;
        }
    throw Error("renderer: no pass named '" + std::string(name) + "' to insert before");
}

bool PassList::drawsStrokes() const {
    for (const auto& p : passes_)
        if (p->drawsStrokes()) return true;
    return false;
}

void PassList::prepare(FrameContext& f) const {
    for (const auto& p : passes_) p->prepare(f);
}

void PassList::record(FrameContext& f, vk::GpuTimer& timer, vk::PipelineStats& stats) const {
    std::vector<FramePass*> active;
    for (const auto& p : passes_)
        if (p->active(f)) active.push_back(p.get());
    size_t lastRendering = active.size();
    for (size_t i = 0; i < active.size(); ++i)
        if (active[i]->rendersToTarget()) lastRendering = i;
    HazardTracker hazards;
    for (size_t i = 0; i < active.size(); ++i) {
        FramePass& p = *active[i];
        std::vector<ResourceUse> uses = p.uses(f);
        if (p.rendersToTarget()) uses.insert(uses.end(), kAttachmentUses.begin(), kAttachmentUses.end());
        hazards.barrierFor(f.cmd, uses);
        f.lastRendering = i == lastRendering;
        const bool timed = p.timed(f), counted = timed && p.pipelineStatistics();
        if (timed) timer.begin(f.cmd, p.name());
        if (counted) stats.begin(f.cmd, p.name());
        p.record(f);
        if (counted) stats.end(f.cmd);
        if (timed) timer.end(f.cmd);
        hazards.after(uses);
    }
}

}  // namespace vedute::render
