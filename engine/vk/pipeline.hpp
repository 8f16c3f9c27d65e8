// Shader modules from embedded SPIR-V and graphics pipelines for dynamic
// rendering (no VkRenderPass).
#pragma once

#include "vk/handle.hpp"

#include <vector>

namespace vedute::vk {

class Context;

// A module from the SPIR-V embedded at build time, by shader file name.
ShaderModule loadShader(Context& ctx, const char* name);

struct GraphicsPipelineDesc {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    const char* vertexShader = nullptr;
    const char* fragmentShader = nullptr;
    const char* geometryShader = nullptr;  // optional (needs the geometryShader device feature)
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reversed Z
    bool blend = false;  // premultiplied-free straight alpha blending
    VkFormat colorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  // VK_FORMAT_UNDEFINED: no colour attachment
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool blendMax = false;  // colour = max(source, destination) per channel (instead of `blend`): masks
    // Specialization constants of every stage (the same ids in each); must
    // outlive createGraphicsPipeline only.
    const VkSpecializationInfo* specialization = nullptr;
};

Pipeline createGraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& desc);
Pipeline createComputePipeline(Context& ctx, VkPipelineLayout layout, const char* shader);

PipelineLayout createPipelineLayout(Context& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                    const std::vector<VkPushConstantRange>& push = {});

}  // namespace vedute::vk
