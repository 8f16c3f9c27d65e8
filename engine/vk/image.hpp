// A 2D VkImage with its own memory allocation and one default view.
#pragma once

#include "vk/handle.hpp"
#include "vk/memory_tally.hpp"

namespace vedute::vk {

class Context;

struct ImageDesc {
    uint32_t width = 1, height = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = 0;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
};

class Image {
public:
    Image() = default;
    Image(Context& ctx, const ImageDesc& desc, const char* what);

    VkImage get() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }
    const ImageDesc& desc() const { return desc_; }
    VkImageAspectFlags aspect() const { return aspect_; }
    explicit operator bool() const { return bool(image_); }

private:
    RawImage image_;
    Memory memory_;
    ImageView view_;
    ImageDesc desc_;
    VkImageAspectFlags aspect_ = VK_IMAGE_ASPECT_COLOR_BIT;
    TalliedAllocation tally_;  // counted in the Context's allocatedBytes()
};

bool isDepthFormat(VkFormat f);

// Fills every layer of a sampled colour image (TRANSFER_DST usage, one mip
// level, 4-byte texels) from `data` (the layers one after another, tightly
// packed; anything else throws) through a staging
// buffer, and leaves it SHADER_READ_ONLY_OPTIMAL for fragment shaders.
// Waits for the copy.
void uploadImage(Context& ctx, const Image& image, const void* data, VkDeviceSize bytes);

// One synchronization2 global memory barrier (buffers, compute results).
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// One synchronization2 image layout transition.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace vedute::vk
