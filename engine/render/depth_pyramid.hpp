// Hierarchical depth (Hi-Z) for occlusion culling: a mip chain where each
// texel holds the farthest depth (reversed Z: the smallest value) of the
// pixels it covers, built in compute from a target's depth buffer. The base
// is half the largest power of two not above the target size in each axis,
// so every level halves exactly; a base texel takes the minimum over every
// pixel (and sample) it touches, which keeps the test conservative. At most
// PYRAMID_MAX_LEVELS levels, built in one dispatch: the late cull leaves
// boxes wider than the deepest level's texels untested (visible).
#pragma once

#include "vk/handle.hpp"
#include "vk/image.hpp"

#include <vector>

namespace vedute::vk { class Context; }

namespace vedute::render {

class DepthPyramid {
public:
    // For a depth image of this size and sample count (sampled usage).
    DepthPyramid(vk::Context& ctx, const vk::Image& depth);

    // Records the build. The depth image must be in DEPTH_ATTACHMENT_OPTIMAL
    // after depth writes; it is returned to that layout, and the pyramid is
    // left readable by compute shaders (GENERAL layout).
    void build(VkCommandBuffer cmd) const;

    VkImageView view() const { return image_.view(); }  // all levels
    VkImage image() const { return image_.get(); }
    VkSampler sampler() const { return sampler_.get(); }
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    uint32_t levels() const { return levels_; }

private:
    vk::Context& ctx_;
    VkImage depth_;
    VkImageView depthView_;
    uint32_t srcWidth_, srcHeight_, width_, height_, levels_;
    bool multisampled_;
    vk::Image image_;
    std::vector<vk::ImageView> levelViews_;
    vk::Sampler sampler_;
    vk::DescriptorSetLayout layout_;
    vk::DescriptorPool pool_;
    vk::PipelineLayout pipelineLayout_;
    vk::Pipeline build_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace vedute::render
