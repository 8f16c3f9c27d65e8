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
//
// The quads are expanded in the vertex shader from edges pulled from the
// edge buffer. Benchmark baselines (engine/baselines/) derive from this
// pass to feed the same quads another way (pre-expanded vertices, a
// geometry shader): EdgeShaders says which shaders, bindSource() binds
// what they read.
#pragma once

#include "render/frame_pass.hpp"
#include "render/stroke_atlas.hpp"
#include "render/target_formats.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"

#include <array>
#include <memory>
#include <string>

namespace vedute::render {

class EdgeBuffer;
struct EdgeStyle;

// The shaders and vertex input of the edge pipelines.
struct EdgeShaders {
    const char* vertexShader = "edge.vert";
    const char* geometryShader = nullptr;
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
};

class EdgePass : public FramePass {
public:
    static constexpr uint32_t kSlots = kFramesInFlight;

    EdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats,
             const EdgeShaders& shaders = {});

    const char* name() const override { return "edges"; }
    // Stroke textures for the style (replaced ones retired until the frames
    // that sample them completed) and the slot's uniforms and descriptors.
    void prepare(FrameContext& f) override;
    bool active(const FrameContext& f) const override { return f.strokes && !f.computeStrokes; }
    bool rendersToTarget() const override { return true; }
    bool drawsStrokes() const override { return true; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    // Inside a rendering after the faces: the frame's edge list, twice when
    // the style draws hidden edges (behind the faces first).
    void record(FrameContext& f) override;

protected:
    // Binds what the vertex stage reads besides the edge buffer's address.
    virtual void bindSource(VkCommandBuffer, const EdgeBuffer&) const {}
    vk::Context& ctx_;

private:
    void setStrokes(const EdgeStyle& style, FrameContext& f);
    VkShaderStageFlags pushStages_ = 0;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline visible_, hidden_;
    std::unique_ptr<StrokeAtlas> atlas_;
    std::string strokeKey_;  // which stroke textures atlas_ holds
    uint64_t atlasVersion_ = 0;
    struct Slot {
        vk::Buffer uniforms;
        VkDescriptorSet set = VK_NULL_HANDLE;
        uint64_t atlasVersion = 0;
    };
    std::array<Slot, kSlots> slots_;
};

}  // namespace vedute::render
