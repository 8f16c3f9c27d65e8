#include "vk/descriptors.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vedute::vk {

DescriptorSetLayout createSetLayout(Context& ctx, const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    ci.bindingCount = uint32_t(bindings.size());
    ci.pBindings = bindings.data();
    VkDescriptorSetLayout l;
    check(vkCreateDescriptorSetLayout(ctx.device(), &ci, nullptr, &l), "vkCreateDescriptorSetLayout");
    return DescriptorSetLayout(ctx.device(), l);
}

DescriptorPool createPool(Context& ctx, uint32_t maxSets, const std::vector<VkDescriptorPoolSize>& sizes) {
    VkDescriptorPoolCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    ci.maxSets = maxSets;
    ci.poolSizeCount = uint32_t(sizes.size());
    ci.pPoolSizes = sizes.data();
    VkDescriptorPool p;
    check(vkCreateDescriptorPool(ctx.device(), &ci, nullptr, &p), "vkCreateDescriptorPool");
    return DescriptorPool(ctx.device(), p);
}

VkDescriptorSet allocateSet(Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &layout;
    VkDescriptorSet set;
    check(vkAllocateDescriptorSets(ctx.device(), &ai, &set), "vkAllocateDescriptorSets");
    return set;
}

namespace {
void writeBuffer(Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                 VkDeviceSize size, VkDeviceSize offset = 0) {
    VkDescriptorBufferInfo bi{buffer, offset, size};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = &bi;
    vkUpdateDescriptorSets(ctx.device(), 1, &w, 0, nullptr);
}
}  // namespace

void writeUniformBuffer(Context& ctx, VkDescriptorSet set, uint32_t binding, VkBuffer buffer, VkDeviceSize size) {
    writeBuffer(ctx, set, binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer, size);
}

void writeStorageBuffer(Context& ctx, VkDescriptorSet set, uint32_t binding, VkBuffer buffer) {
    writeBuffer(ctx, set, binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer, VK_WHOLE_SIZE);
}

void writeStorageBuffer(Context& ctx, VkDescriptorSet set, uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                        VkDeviceSize size) {
    writeBuffer(ctx, set, binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer, size, offset);
}

namespace {
void writeImage(Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkSampler sampler,
                VkImageView view, VkImageLayout layout) {
    VkDescriptorImageInfo ii{sampler, view, layout};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pImageInfo = &ii;
    vkUpdateDescriptorSets(ctx.device(), 1, &w, 0, nullptr);
}
}  // namespace

void writeSampledImage(Context& ctx, VkDescriptorSet set, uint32_t binding, VkSampler sampler, VkImageView view,
                       VkImageLayout layout) {
    writeImage(ctx, set, binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sampler, view, layout);
}

void writeStorageImage(Context& ctx, VkDescriptorSet set, uint32_t binding, VkImageView view) {
    writeImage(ctx, set, binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL);
}

}  // namespace vedute::vk
