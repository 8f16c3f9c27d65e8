#include "render/offscreen_target.hpp"

#include "image/image_io.hpp"
#include "vk/context.hpp"

#include <glm/gtc/packing.hpp>

#include <atomic>

namespace vedute::render {

VkSampleCountFlagBits supportedSamples(const vk::Context& ctx, uint32_t want) {
    const auto& l = ctx.properties().limits;
    VkSampleCountFlags ok = l.framebufferColorSampleCounts & l.framebufferDepthSampleCounts;
    for (uint32_t s = 64; s > 1; s >>= 1)
        if (s <= want && (ok & s)) return VkSampleCountFlagBits(s);
    return VK_SAMPLE_COUNT_1_BIT;
}

OffscreenTarget::OffscreenTarget(vk::Context& ctx, uint32_t width, uint32_t height, VkSampleCountFlagBits samples)
    : width_(width), height_(height) {
    static std::atomic<uint64_t> next{1};
    id_ = next++;
    formats_.samples = samples;
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), formats_.color, &props);
    storageColor_ = (props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT) != 0;
    vk::ImageDesc c{width, height, formats_.color,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                        (storageColor_ ? VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT) : 0u)};
    color_ = vk::Image(ctx, c, "colour target");
    if (samples != VK_SAMPLE_COUNT_1_BIT) {
        vk::ImageDesc m{width, height, formats_.color, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples};
        msaaColor_ = vk::Image(ctx, m, "multisampled colour target");
    }
    // Sampled: the depth pyramid (occlusion culling) and post-processes read it.
    vk::ImageDesc d{width, height, formats_.depth,
                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, samples};
    depth_ = vk::Image(ctx, d, "depth target");
    readback_ = vk::Buffer(ctx, VkDeviceSize(width) * height * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryUse::Readback, "read-back buffer");
}

void OffscreenTarget::beginPass(VkCommandBuffer cmd, bool first, bool last, const float clearColor[4]) const {
    const vk::Image& draw = msaaColor_ ? msaaColor_ : color_;
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags2 depthAccess =
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    const VkAccessFlags2 colorAccess = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    if (first) {
        // After whatever an earlier frame in flight still does with the images
        // (its read-back, depth pyramid, strokes): ALL_COMMANDS chains with
        // the renderer's frame-start barrier; NONE would not.
        const VkPipelineStageFlags2 before = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        vk::imageBarrier(cmd, draw.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, before, 0,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, colorAccess);
        if (msaaColor_)
            vk::imageBarrier(cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                             VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, before, 0,
                             VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, colorAccess);
        vk::imageBarrier(cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, before, 0, depthStages,
                         depthAccess);
    }
    // Later passes: the frame's pass list orders them after the earlier
    // passes' attachment writes (FramePass::uses).

    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = draw.view();
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color = {{clearColor[0], clearColor[1], clearColor[2], clearColor[3]}};
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = depth_.view();
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    da.clearValue.depthStencil = {0.0f, 0};  // reversed Z: far is 0
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {width_, height_}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &ca;
    ri.pDepthAttachment = &da;
    if (msaaColor_ && last) {
        ca.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        ca.resolveImageView = color_.view();
        ca.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    vkCmdBeginRendering(cmd, &ri);

    VkViewport vp{0.0f, 0.0f, float(width_), float(height_), 0.0f, 1.0f};
    VkRect2D sc{{0, 0}, {width_, height_}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
}

void OffscreenTarget::endPass(VkCommandBuffer cmd) const { vkCmdEndRendering(cmd); }

void OffscreenTarget::copyToReadback(VkCommandBuffer cmd) const {
    vk::imageBarrier(cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width_, height_, 1};
    vkCmdCopyImageToBuffer(cmd, color_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.get(), 1, &region);
    VkBufferMemoryBarrier2 bb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    bb.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    bb.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    bb.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    bb.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    bb.buffer = readback_.get();
    bb.size = VK_WHOLE_SIZE;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.bufferMemoryBarrierCount = 1;
    dep.pBufferMemoryBarriers = &bb;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void OffscreenTarget::blitColorTo(VkCommandBuffer cmd, VkImage dst, uint32_t dstWidth, uint32_t dstHeight) const {
    // After the read-back copy of the frame submitted before (same layout: an
    // execution dependency; the blit only reads).
    vk::imageBarrier(cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = {int32_t(width_), int32_t(height_), 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstOffsets[1] = {int32_t(dstWidth), int32_t(dstHeight), 1};
    const bool sameSize = dstWidth == width_ && dstHeight == height_;
    vkCmdBlitImage(cmd, color_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, sameSize ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
}

image::ImageRGBA OffscreenTarget::read() const {
    readback_.invalidate();
    image::ImageRGBA img;
    img.width = width_;
    img.height = height_;
    img.pixels.resize(size_t(width_) * height_ * 4);
    const auto* half = static_cast<const uint16_t*>(readback_.mapped());
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = glm::unpackHalf1x16(half[i]);
    return img;
}

image::Image8 OffscreenTarget::readSrgb8() const {
    readback_.invalidate();
    return image::toSrgb8FromHalf(static_cast<const uint16_t*>(readback_.mapped()), width_, height_);
}

}  // namespace vedute::render
