// Descriptor plumbing shared by the passes: layouts, pools, sets, writes.
#pragma once

#include "vk/handle.hpp"

#include <vector>

namespace vedute::vk {

class Context;

DescriptorSetLayout createSetLayout(Context& ctx, const std::vector<VkDescriptorSetLayoutBinding>& bindings);
DescriptorPool createPool(Context& ctx, uint32_t maxSets, const std::vector<VkDescriptorPoolSize>& sizes);
// Sets live as long as their pool.
VkDescriptorSet allocateSet(Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout);
void writeUniformBuffer(Context& ctx, VkDescriptorSet set, uint32_t binding, VkBuffer buffer, VkDeviceSize size);
void writeStorageBuffer(Context& ctx, VkDescriptorSet set, uint32_t binding, VkBuffer buffer);  // whole buffer
void writeStorageBuffer(Context& ctx, VkDescriptorSet set, uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                        VkDeviceSize size);  // a range of it
void writeSampledImage(Context& ctx, VkDescriptorSet set, uint32_t binding, VkSampler sampler, VkImageView view,
                       VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
void writeStorageImage(Context& ctx, VkDescriptorSet set, uint32_t binding, VkImageView view);  // GENERAL layout

}  // namespace vedute::vk
