#include "render/depth_pyramid.hpp"

#include "shared_types.h"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include <algorithm>

namespace vedute::render {

namespace {

uint32_t floorPow2(uint32_t v) {
    uint32_t p = 1;
    while (p * 2 <= v) p *= 2;
    return p;
}

constexpr uint32_t kTile = PYRAMID_TILE;  // base texels a side per workgroup of the pyramid shader

}  // namespace

DepthPyramid::DepthPyramid(vk::Context& ctx, const vk::Image& depth)
    : ctx_(ctx),
      depth_(depth.get()),
      depthView_(depth.view()),
      srcWidth_(depth.desc().width),
      srcHeight_(depth.desc().height),
      // Half the largest power of two: a base texel covers 2-4 pixels a
      // side. Objects are tested at coarser levels anyway, and a quarter of
      // the invocations read the same pixels (llvmpipe pays per invocation).
      width_(std::max(floorPow2(srcWidth_) / 2, 1u)),
      height_(std::max(floorPow2(srcHeight_) / 2, 1u)),
      multisampled_(depth.desc().samples != VK_SAMPLE_COUNT_1_BIT) {
    // As deep as the late cull tests (see PYRAMID_MAX_LEVELS), at most down to 1x1.
    levels_ = 1;
    while ((std::max(width_, height_) >> levels_) > 0 && levels_ < PYRAMID_MAX_LEVELS) ++levels_;
    image_ = vk::Image(ctx, {width_, height_, VK_FORMAT_R32_SFLOAT,
                             VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_SAMPLE_COUNT_1_BIT, levels_},
                       "depth pyramid");
    VkDevice dev = ctx.device();
    for (uint32_t l = 0; l < levels_; ++l) {
        VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vci.image = image_.get();
        vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vci.format = VK_FORMAT_R32_SFLOAT;
        vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, l, 1, 0, 1};
        VkImageView v;
        vk::check(vkCreateImageView(dev, &vci, nullptr, &v), "vkCreateImageView");
        levelViews_.emplace_back(dev, v);
    }
    // Nearest, no filtering: the shaders fetch texels (texelFetch) and reduce themselves.
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sci.maxLod = float(levels_);
    VkSampler s;
    vk::check(vkCreateSampler(dev, &sci, nullptr, &s), "vkCreateSampler");
    sampler_ = vk::Sampler(dev, s);

    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    layout_ = vk::createSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, cs, nullptr},
                                        {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, PYRAMID_MAX_LEVELS, cs, nullptr}});
    pool_ = vk::createPool(ctx, 1,
                           {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                            {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, PYRAMID_MAX_LEVELS}});
    pipelineLayout_ = vk::createPipelineLayout(ctx, {layout_.get()}, {{cs, 0, sizeof(gpu::PyramidPush)}});
    build_ = vk::createComputePipeline(ctx, pipelineLayout_.get(),
                                       multisampled_ ? "depth_pyramid_base_ms.comp" : "depth_pyramid_base.comp");
    set_ = vk::allocateSet(ctx, pool_.get(), layout_.get());
    vk::writeSampledImage(ctx, set_, 0, sampler_.get(), depthView_);
    // Every element written: levels past the last (a small target) repeat
    // it, and the shader never stores to them.
    std::vector<VkDescriptorImageInfo> images;
    for (uint32_t l = 0; l < PYRAMID_MAX_LEVELS; ++l)
        images.push_back({VK_NULL_HANDLE, levelViews_[std::min(l, levels_ - 1)].get(), VK_IMAGE_LAYOUT_GENERAL});
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = 1;
    w.descriptorCount = uint32_t(images.size());
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    w.pImageInfo = images.data();
    vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
    // GENERAL from the start and for good: the cull pass's descriptor
    // points at it in every dispatch, before and after this frame's build.
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        vk::imageBarrier(cmd, image_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
}

void DepthPyramid::build(VkCommandBuffer cmd) const {
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    vk::imageBarrier(cmd, depth_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    // The whole chain is rewritten, once last frame's late cull has read it.
    vk::memoryBarrier(cmd, compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    // One dispatch for every level (depth_pyramid_base.glsl): a thread-pool
    // hand-off on llvmpipe per dispatch, so not one per level.
    gpu::PyramidPush push{{srcWidth_, srcHeight_}, {width_, height_}};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, build_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 1, &set_, 0, nullptr);
    vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (width_ + kTile - 1) / kTile, (height_ + kTile - 1) / kTile, 1);
    // Read by the cull pass.
    vk::memoryBarrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    vk::imageBarrier(cmd, depth_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
}

}  // namespace vedute::render
