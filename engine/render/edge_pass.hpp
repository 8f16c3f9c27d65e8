// The edge pass (paper sections 3 and 5): feature edges drawn as textured,
// camera-facing stroke quads, expanded in the vertex shader from the edge
// buffer (vertex pulling), alpha-blended over the tone-shaded faces and
// depth-tested against them.
//
// Visibility: strokes are depth-tested, not depth-written. Each stroke's
// endpoints are pulled toward the eye along their view rays (so nothing
// moves on screen) by
//     bias = depth_bias * distance + slope_bias * (halfwidth_px + 1) * pixel_size * tan(theta)
// where theta is the angle between the view ray and the steepest
// front-facing face next to the edge (tan clamped to 4). The slope term
// covers the half of the stroke that lies over a face receding at a grazing
// angle; the constant term covers depth quantization. Edges whose adjacent
// faces both face away are dropped before rasterization (closed meshes)
// unless the style draws hidden edges, which a second draw with the depth
// test inverted renders faint and dashed.
#pragma once

#include "render/stroke_atlas.hpp"
#include "render/tone_pass.hpp"
#include "vk/buffer.hpp"
#include "vk/deletion_queue.hpp"
#include "vk/handle.hpp"

#include "shared_types.h"

#include <array>
#include <memory>

namespace vedute::vk { class Context; }

namespace vedute::render {

class EdgeBuffer;
struct EdgeStyle;
struct CullOutput;

struct CpuDrawList;

// Where the quads come from: expanded in the vertex shader from edges pulled
// from the edge buffer (the engine's way), or two benchmark baselines: a
// pre-expanded vertex buffer (each edge stored six times), or a geometry
// shader (edge.geom, one invocation per edge emitting a 4-vertex strip; it
// needs the geometryShader device feature, else record() throws). All three
// draw the same quads from the same draw commands (6 vertices per edge).
enum class EdgeSource { Pulled, Expanded, Geometry };

class EdgePass {
public:
    static constexpr uint32_t kSlots = 2;  // frames in flight

    EdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats);

    // New stroke textures; the old ones are destroyed once frame `lastUse`
    // (the last frame that may sample them) has completed.
    void setStrokes(const StrokeSet& set, vk::DeletionQueue& deletions, uint64_t lastUse);

    // For frame slot `slot` (whose previous use has completed): writes the
    // style's uniforms and points the slot's descriptors at the current strokes.
    void prepare(uint32_t slot, const EdgeStyle& style);
    // Inside dynamic rendering, after the tone pass.
    // cull: draw from the cull pass's commands; nullptr: the first
    // `directEdges` edges in one draw.
    void record(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frameSet, const EdgeBuffer& edges,
                uint32_t directEdges, bool drawHidden, EdgeSource source = EdgeSource::Pulled,
                const CullOutput* cull = nullptr) const;
    // Host-culled baseline: one vkCmdDraw per entry of draws.edges (per
    // object, firstInstance = object), LOD words from draws.objectLod.
    void recordPerObject(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frameSet, const EdgeBuffer& edges,
                         bool drawHidden, EdgeSource source, const CpuDrawList& draws) const;
    // Whether EdgeSource::Geometry can be drawn on this device.
    bool geometrySupported() const { return bool(visibleGeometry_); }

private:
    template <class Draw>
    void recordWith(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frameSet, const EdgeBuffer& edges,
                    bool drawHidden, EdgeSource source, VkDeviceAddress lod, const Draw& draw) const;

    vk::Context& ctx_;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline visible_, hidden_;                  // vertex-pulled
    vk::Pipeline visibleExpanded_, hiddenExpanded_;  // pre-expanded baseline
    vk::Pipeline visibleGeometry_, hiddenGeometry_;  // geometry-shader baseline (when supported)
    VkShaderStageFlags pushStages_ = 0;
    std::unique_ptr<StrokeAtlas> atlas_;
    uint64_t atlasVersion_ = 0;
    struct Slot {
        vk::Buffer uniforms;
        VkDescriptorSet set = VK_NULL_HANDLE;
        uint64_t atlasVersion = 0;
    };
    std::array<Slot, kSlots> slots_;
};

}  // namespace vedute::render
