#include "ui/ui_pass.hpp"

#include "render/offscreen_target.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include <glm/common.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vedute::ui {

namespace {

// A buffer that holds at least `bytes`, grown to the next power of two.
void ensure(vk::Context& ctx, vk::Buffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage, const char* what) {
    if (b && b.size() >= bytes) return;
    VkDeviceSize size = 4096;
    while (size < bytes) size *= 2;
    b = vk::Buffer(ctx, size, usage, vk::MemoryUse::Upload, what);
}

}  // namespace

UiPass::UiPass(vk::Context& ctx, const render::TargetFormats& formats, const UiFontAtlas& font,
               std::shared_ptr<UiChannel> channel)
    : ctx_(ctx), channel_(std::move(channel)) {
    uploadFont(font);
    layout_ = vk::createSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
              {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
              {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    pool_ = vk::createPool(ctx, kSlots,
                           {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * kSlots},
                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSlots}});
    for (Slot& s : slots_) {
        s.frame = vk::Buffer(ctx, sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload,
                             "ui frame constants");
        s.set = vk::allocateSet(ctx, pool_.get(), layout_.get());
        vk::writeStorageBuffer(ctx, s.set, 0, s.frame.get());
        vk::writeSampledImage(ctx, s.set, 2, sampler_.get(), font_.view());
    }
    pipelineLayout_ = vk::createPipelineLayout(ctx, {layout_.get()});
    vk::GraphicsPipelineDesc d;
    d.layout = pipelineLayout_.get();
    d.vertexShader = "ui.vert";
    d.fragmentShader = "ui.frag";
    d.cullMode = VK_CULL_MODE_NONE;  // ImGui does not keep a winding
    d.depthTest = false;
    d.depthWrite = false;
    d.blend = true;
    d.colorFormat = formats.color;
    d.depthFormat = formats.depth;
    d.samples = formats.samples;
    pipeline_ = vk::createGraphicsPipeline(ctx, d);
}

void UiPass::uploadFont(const UiFontAtlas& font) {
    vk::ImageDesc d;
    d.width = font.width;
    d.height = font.height;
    d.format = VK_FORMAT_R8G8B8A8_UNORM;  // coverage, not colour: no sRGB decoding
    d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    font_ = vk::Image(ctx_, d, "ui font atlas");
    vk::uploadImage(ctx_, font_, font.rgba.data(), font.rgba.size());
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = VK_FILTER_LINEAR;
    sci.minFilter = VK_FILTER_LINEAR;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sci.maxLod = 0.0f;
    VkSampler s;
    vk::check(vkCreateSampler(ctx_.device(), &sci, nullptr, &s), "vkCreateSampler");
    sampler_ = vk::Sampler(ctx_.device(), s);
}

bool UiPass::active(const render::FrameContext&) const {
    return channel_->enabled && channel_->data && !channel_->data->commands.empty();
}

void UiPass::fill(Slot& s, const UiDrawData& d) {
    // The slot's previous frame has completed (FrameContext::slot): its
    // buffers and descriptor set may be replaced and rewritten now.
    const VkDeviceSize vbytes = d.vertices.size() * sizeof(UiVertex);
    const VkDeviceSize ibytes = d.indices.size() * sizeof(uint16_t);
    const VkBuffer oldVertices = s.vertices.get();
    ensure(ctx_, s.vertices, vbytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "ui vertices");
    ensure(ctx_, s.indices, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "ui indices");
    if (s.vertices.get() != oldVertices) vk::writeStorageBuffer(ctx_, s.set, 1, s.vertices.get());
    std::memcpy(s.vertices.mapped(), d.vertices.data(), vbytes);
    std::memcpy(s.indices.mapped(), d.indices.data(), ibytes);
    s.vertices.flush();
    s.indices.flush();
    // Points to clip space: x' = x * 2 / width - 1 - pos * 2 / width (Vulkan's y points down, as ImGui's).
    const glm::vec2 scale = 2.0f / glm::max(d.displaySize, glm::vec2(1e-6f));
    const glm::vec4 so(scale, -1.0f - d.displayPos * scale);
    std::memcpy(s.frame.mapped(), &so, sizeof so);
    s.frame.flush();
}

void UiPass::prepare(render::FrameContext& f) {
    Slot& s = slots_[f.slot % kSlots];
    s.data.reset();
    if (!active(f)) return;
    s.data = channel_->data;
    fill(s, *s.data);
}

void UiPass::record(render::FrameContext& f) {
    const Slot& s = slots_[f.slot % kSlots];
    f.beginRendering();
    const UiDrawData& d = *s.data;
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 1, &s.set, 0, nullptr);
    vkCmdBindIndexBuffer(f.cmd, s.indices.get(), 0, VK_INDEX_TYPE_UINT16);
    const glm::vec2 target(float(f.target.width()), float(f.target.height()));
    for (const UiDrawCommand& c : d.commands) {
        // Clip rectangle to framebuffer pixels, inside the target.
        const glm::vec2 lo = glm::clamp((glm::vec2(c.clip.x, c.clip.y) - d.displayPos) * d.framebufferScale,
                                        glm::vec2(0.0f), target);
        const glm::vec2 hi = glm::clamp((glm::vec2(c.clip.z, c.clip.w) - d.displayPos) * d.framebufferScale,
                                        glm::vec2(0.0f), target);
        if (hi.x <= lo.x || hi.y <= lo.y || c.indexCount == 0) continue;
        VkRect2D sc{{int32_t(lo.x), int32_t(lo.y)}, {uint32_t(hi.x - std::floor(lo.x)), uint32_t(hi.y - std::floor(lo.y))}};
        sc.extent.width = std::min(sc.extent.width, uint32_t(target.x) - uint32_t(sc.offset.x));
        sc.extent.height = std::min(sc.extent.height, uint32_t(target.y) - uint32_t(sc.offset.y));
        vkCmdSetScissor(f.cmd, 0, 1, &sc);
        vkCmdDrawIndexed(f.cmd, c.indexCount, 1, c.firstIndex, c.vertexOffset, 0);
    }
    f.endRendering();
}

}  // namespace vedute::ui
