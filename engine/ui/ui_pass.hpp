// The viewer's UI as a frame pass (Dear ImGui's geometry, ui::UiDrawData):
// drawn into the frame's target after everything else (before the
// read-back), alpha-blended, with ImGui's clip rectangles as scissors.
// Vertices are pulled from a storage buffer per frame slot (grown as
// needed); the font atlas is one sampled image. Switched off, the frame is
// exactly what it is without the pass (screenshots without the UI).
#pragma once

#include "render/frame_pass.hpp"
#include "render/target_formats.hpp"
#include "ui/ui_draw_data.hpp"
#include "vk/buffer.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <array>
#include <memory>

namespace vedute::ui {

// What the UI hands its pass, shared so that either may be destroyed first.
struct UiChannel {
    std::shared_ptr<const UiDrawData> data;  // what the next frames draw; null: nothing
    bool enabled = true;                     // the switch: off, frames have no UI in them
};

class UiPass final : public render::FramePass {
public:
    static constexpr uint32_t kSlots = render::kFramesInFlight;

    UiPass(vk::Context& ctx, const render::TargetFormats& formats, const UiFontAtlas& font,
           std::shared_ptr<UiChannel> channel = std::make_shared<UiChannel>());

    // What the next frames draw (until replaced); null: nothing.
    void setDrawData(std::shared_ptr<const UiDrawData> data) { channel_->data = std::move(data); }
    // The switch: off, the frame has no UI (and the pass does not run).
    void setEnabled(bool on) { channel_->enabled = on; }
    bool enabled() const { return channel_->enabled; }

    const char* name() const override { return "ui"; }
    void prepare(render::FrameContext& f) override;  // copies the geometry into the frame's slot
    bool active(const render::FrameContext&) const override;
    bool rendersToTarget() const override { return true; }
    std::vector<render::ResourceUse> uses(const render::FrameContext&) const override { return {}; }
    void record(render::FrameContext& f) override;

private:
    struct Slot {
        vk::Buffer frame;     // scale and offset (std140 storage)
        vk::Buffer vertices;  // storage, pulled
        vk::Buffer indices;
        VkDescriptorSet set = VK_NULL_HANDLE;
        std::shared_ptr<const UiDrawData> data;  // what this slot's frame draws
    };
    void uploadFont(const UiFontAtlas& font);
    void fill(Slot& s, const UiDrawData& d);

    vk::Context& ctx_;
    std::shared_ptr<UiChannel> channel_;
    vk::Image font_;
    vk::Sampler sampler_;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline pipeline_;
    std::array<Slot, kSlots> slots_;
};

}  // namespace vedute::ui
