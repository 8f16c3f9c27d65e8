// Benchmark baseline (issue 6a): culling on the host with one draw call per
// visible object, the way a classic engine does it. Every frame the CPU tests
// every object's bounds with the cull pass's own rules (cull_reference:
// frustum with stroke reach, landmark margin, generalization, edge LOD tier
// and fade), writes the per-object LOD words the edge shader reads, and lists
// one vkCmdDrawIndexed (faces) and one vkCmdDraw (edges) per visible object,
// in object order like the deterministic GPU cull. HostCullPass takes the
// place of the frame's "cull" pass with them; the host time lands in
// FrameStats::cpuRecordMs.
#pragma once

#include "render/cull_frame_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/frame_pass.hpp"
#include "vk/buffer.hpp"

#include "shared_types.h"

#include <array>
#include <memory>
#include <vector>

namespace vedute::vk { class Context; }

namespace vedute::render { class SceneBuffers; }

namespace vedute::baselines {

using render::CullCounts;
using render::CullResult;
using render::SceneBuffers;

struct CpuDrawList {
    std::vector<VkDrawIndexedIndirectCommand> faces;  // firstInstance = object
    std::vector<VkDrawIndirectCommand> edges;         // 6 vertices per edge, firstInstance = object
    VkDeviceAddress objectLod = 0;                    // uint per object, as the cull pass writes it
    CullCounts counts;                                // faceDraws/edgeDraws: draw calls listed
    std::vector<VkDrawIndirectCommand> casters;       // each drawn object's edges (ground shadows)
};

class CpuCuller {
public:
    static constexpr uint32_t kSlots = render::kFramesInFlight;

    // The host copy of the bounds this mode needs is read back from the
    // scene's object buffer once, here (no mesh needed, nothing kept otherwise).
    CpuCuller(vk::Context& ctx, const SceneBuffers& scene);
    // From records already on the host (objectRecords(mesh)).
    CpuCuller(vk::Context& ctx, uint64_t sceneId, std::vector<gpu::GpuObject> objects);

    // For frame slot `slot` (whose previous use has completed): culls every
    // object and fills the slot's list and LOD words.
    const CpuDrawList& cull(uint32_t slot, const gpu::CullUniforms& u);
    uint64_t sceneId() const { return sceneId_; }
    const std::vector<gpu::GpuObject>& objects() const { return objects_; }

private:
    void allocate(vk::Context& ctx);
    uint64_t sceneId_;
    std::vector<gpu::GpuObject> objects_;
    struct Slot {
        vk::Buffer lod;  // host-written, read by the edge shader through its address
        CpuDrawList list;
    };
    std::array<Slot, kSlots> slots_;
};

// The object's LOD word exactly as cull.comp computes it (tier, faces bit,
// fade << 16) for a visible object; TIER_CULLED and no faces otherwise.
// whole: o's object's record when o is a part (its LOD is the object's), else o.
uint32_t cpuObjectLod(const gpu::GpuObject& o, const gpu::GpuObject& whole, const gpu::CullUniforms& u,
                      const CullResult& r);

// The frame's "cull" pass, on the host: no occlusion, no GPU work.
class HostCullPass final : public render::FramePass {
public:
    const char* name() const override { return "cull"; }
    bool timed(const render::FrameContext&) const override { return false; }  // host time: in cpuRecordMs
    void prepare(render::FrameContext& f) override;
    std::vector<render::ResourceUse> uses(const render::FrameContext&) const override { return {}; }
    void record(render::FrameContext& f) override;

private:
    std::unique_ptr<CpuCuller> culler_;  // for the scene last drawn
    render::DirectDraws everything_;     // a scene without objects
    std::array<std::vector<VkDrawIndexedIndirectCommand>, CpuCuller::kSlots> faces_;  // the ground, then the objects
};

}  // namespace vedute::baselines
