#include "render/stroke_atlas.hpp"

#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

#include <cstring>
#include <vector>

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

    const size_t layerBytes = size_t(kStrokeTexWidth) * kStrokeTexHeight * 4;
    std::vector<uint8_t> texels(layerBytes * 3);
    for (int i = 0; i < 3; ++i) std::memcpy(texels.data() + layerBytes * i, layers[i]->rgba.data(), layerBytes);
    vk::uploadImage(ctx, image_, texels.data(), texels.size());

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
