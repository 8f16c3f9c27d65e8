#include "render/stroke_atlas.hpp"

#include "render/style.hpp"
#include "vk/buffer.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

#include <cstring>

namespace vedute::render {

StrokeSet strokeSetFor(const EdgeStyle& e) {
    if (!e.startImage.empty())
        return {loadStrokeImage(e.startImage), loadStrokeImage(e.middleImage), loadStrokeImage(e.endImage)};
    return proceduralStroke(e.procedural);
}

StrokeAtlas::StrokeAtlas(vk::Context& ctx, const StrokeSet& set) {
    const StrokeImage* layers[3] = {&set.start, &set.middle, &set.end};
    vk::ImageDesc d;
    d.width = kStrokeTexWidth;
    d.height = kStrokeTexHeight;
    d.format = VK_FORMAT_R8G8B8A8_UNORM;  // white ink with coverage in alpha: not colour data
    d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    d.layers = 3;
    image_ = vk::Image(ctx, d, "stroke textures");

    const VkDeviceSize layerBytes = VkDeviceSize(kStrokeTexWidth) * kStrokeTexHeight * 4;
    vk::Buffer staging(ctx, layerBytes * 3, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::Upload, "stroke staging");
    for (int i = 0; i < 3; ++i)
        std::memcpy(static_cast<char*>(staging.mapped()) + layerBytes * i, layers[i]->rgba.data(), layerBytes);
    staging.flush();
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        vk::imageBarrier(cmd, image_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 3};
        region.imageExtent = {kStrokeTexWidth, kStrokeTexHeight, 1};
        vkCmdCopyBufferToImage(cmd, staging.get(), image_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        vk::imageBarrier(cmd, image_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });

    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = VK_FILTER_LINEAR;
    sci.minFilter = VK_FILTER_LINEAR;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;  // the middle texture repeats along the stroke
    sci.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sci.maxLod = 0.0f;
    VkSampler s;
    vk::check(vkCreateSampler(ctx.device(), &sci, nullptr, &s), "vkCreateSampler");
    sampler_ = vk::Sampler(ctx.device(), s);
}

}  // namespace vedute::render
