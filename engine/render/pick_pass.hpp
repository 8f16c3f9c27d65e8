// Picking: which object is drawn at a pixel, exactly, and the selected
// object highlighted. A frame with a pick request draws the frame's own
// face lists again (the cull pass's output: the same objects, LODs,
// generalized stand-ins and height scaling the tone pass drew) into a 1 x 1
// R32_UINT image whose one pixel is the target's pixel (the projection
// stretched about its centre), writing each face's object index, depth
// tested; the one value is read back when the frame completes. Exact on the
// visible pixel (the tone pass's sample at the pixel centre), at the cost of
// the frame's vertex work once per click, whatever the city's size; frames
// without a request skip the pass. The pixel's depth is read back too: the
// hit carries the exact point under the cursor (the viewer orbits and zooms
// about it). The selection is FrameUniforms::
// selectedObject: tone.frag tints the object's faces, the edge pass draws
// its strokes in the highlight colour and wider.
//
//     render::Picker picker(renderer);        // adds the "pick" pass (before the read-back)
//     picker.pick({x, y});                    // in the next frame submitted
//     ... frames ...
//     if (auto hit = picker.take()) picker.select(hit->object);
#pragma once

#include "render/frame_pass.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <memory>
#include <optional>

namespace vedute::render {

class Renderer;

struct PickHit {
    uint64_t frame = 0;  // the frame it was read from
    glm::uvec2 pixel{0};
    std::optional<uint32_t> object;  // the object (BuildingRange index) at the pixel; nullopt: ground or sky
    double gpuMs = 0.0;  // what the pick pass took on the GPU (timestamps; 0 where none were read)
    // Where the visible face is at the pixel's centre, in the scene's local
    // coordinates (the mesh's, as the faces were drawn: height scaling
    // included): the pass's depth read back through the frame's inverse
    // view-projection. nullopt: sky (no face at the pixel).
    std::optional<glm::dvec3> point;
    float depth = 0.0f;  // the depth buffer's value there (reversed Z: 1 near, 0 nothing)
};

// What the picker and its pass share, so that either may be destroyed first.
struct PickChannel {
    std::optional<glm::uvec2> request;      // picked in the next frame prepared
    uint32_t selected = SELECTED_NONE;      // FrameUniforms::selectedObject
    uint32_t highlight = 0u;                // FrameUniforms::selectionColor
    std::optional<PickHit> answer;          // the newest pick's, until taken
};

class Picker {
public:
    // Adds the pick pass to the renderer (which keeps it; it picks nothing
    // once the Picker is gone). The renderer must outlive the Picker.
    explicit Picker(Renderer& renderer);
    ~Picker();
    Picker(const Picker&) = delete;
    Picker& operator=(const Picker&) = delete;

    // Picks the pixel (of the target, from its top left) in the next frame submitted.
    void pick(glm::uvec2 pixel) { channel_->request = pixel; }
    // The answer, once the frame with the request completed (then cleared).
    std::optional<PickHit> take();
    // Highlights an object in every frame from the next on; nullopt: none.
    void select(std::optional<uint32_t> object);
    std::optional<uint32_t> selected() const;
    void setHighlight(glm::vec3 linearRgb);  // default: an orange no palette uses

private:
    std::shared_ptr<PickChannel> channel_;
};

class PickPass final : public FramePass {
public:
    PickPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, std::shared_ptr<PickChannel> channel);

    const char* name() const override { return "pick"; }
    void prepare(FrameContext& f) override;  // the selection into the uniforms; takes a request
    bool active(const FrameContext& f) const override { return slots_[f.slot].pixel.has_value(); }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;

private:
    struct Slot {
        vk::Buffer window;    // the pick's stretch of the projection (pick.vert)
        std::shared_ptr<vk::Buffer> readback;  // the object index, then the depth (read when the frame completes)
        std::optional<glm::uvec2> pixel;  // this slot's frame picks it
    };
    void draw(FrameContext& f, const Slot& s) const;

    std::shared_ptr<PickChannel> channel_;
    vk::Image id_, depth_;  // 1 x 1; frames in flight are ordered (the frame-start barrier)
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
    std::array<Slot, kFramesInFlight> slots_;
};

}  // namespace vedute::render
