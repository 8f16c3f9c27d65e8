// The stroke textures of a style on the GPU: one 2D array image (start,
// middle, end layers) and its sampler. lavapipe has no descriptor indexing,
// so strokes share one array instead of separate textures.
#pragma once

#include "render/stroke_textures.hpp"
#include "vk/handle.hpp"
#include "vk/image.hpp"

namespace vedute::vk { class Context; }

namespace vedute::render {

struct EdgeStyle;

// The stroke set a style asks for: procedural, or three image files.
StrokeSet strokeSetFor(const EdgeStyle& e);

class StrokeAtlas {
public:
    StrokeAtlas(vk::Context& ctx, const StrokeSet& set);

    VkImageView view() const { return image_.view(); }
    VkSampler sampler() const { return sampler_.get(); }
    uint32_t layers() const { return 3; }

private:
    vk::Image image_;
    vk::Sampler sampler_;
};

}  // namespace vedute::render
