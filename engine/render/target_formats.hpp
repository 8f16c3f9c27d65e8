// What a frame renders into: colour and depth formats and the sample count.
// Every pass that builds a graphics pipeline needs them; nothing else here.
#pragma once

#include <vulkan/vulkan.h>

namespace vedute::render {

struct TargetFormats {
    VkFormat color = VK_FORMAT_R16G16B16A16_SFLOAT;
    VkFormat depth = VK_FORMAT_D32_SFLOAT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

}  // namespace vedute::render
