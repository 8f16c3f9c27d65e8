// An offscreen render target: colour (multisampled when asked) resolved to a
// single-sample image, a depth buffer, and a host-visible read-back buffer.
#pragma once

#include "image/image.hpp"
#include "render/target_formats.hpp"
#include "vk/buffer.hpp"
#include "vk/image.hpp"


namespace vedute::render {

class OffscreenTarget {
public:
    OffscreenTarget(vk::Context& ctx, uint32_t width, uint32_t height, VkSampleCountFlagBits samples);

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    const TargetFormats& formats() const { return formats_; }
    // Depth (reversed Z, possibly multisampled; sampled usage). Between
    // passes it is in DEPTH_ATTACHMENT_OPTIMAL; a reader transitions it and back.
    const vk::Image& depth() const { return depth_; }
    // The single-sample colour (the resolve target). Between passes it is in
    // COLOR_ATTACHMENT_OPTIMAL; a compute writer (the compute stroke path)
    // transitions it to GENERAL and back. Storage usage where the device
    // allows it for the format (storageColor()).
    const vk::Image& color() const { return color_; }
    bool storageColor() const { return storageColor_; }
    uint64_t id() const { return id_; }  // unique per target: what per-target state was built for

    // Records the start of one render pass into the target. The first pass
    // of a frame clears colour and depth; later ones load what the earlier
    // left (passes are separate renderings so timestamps can sit between);
    // the last one resolves multisampling when it ends.
    void beginPass(VkCommandBuffer cmd, bool first, bool last, const float clearColor[4]) const;
    void endPass(VkCommandBuffer cmd) const;
    // Records: copy the colour to the read-back buffer (after the last pass).
    void copyToReadback(VkCommandBuffer cmd) const;
    // Records, in a command buffer submitted after a frame's (its read-back
    // left the colour in TRANSFER_SRC_OPTIMAL): the resolved colour blitted
    // to `dst` (in TRANSFER_DST_OPTIMAL, dstWidth x dstHeight; scaled
    // linearly when the sizes differ). An sRGB `dst` gets sRGB-encoded
    // values, as the 8-bit read-back does: how a viewer presents a frame.
    // The next frame's first pass waits for the blit (its frame-start barrier).
    void blitColorTo(VkCommandBuffer cmd, VkImage dst, uint32_t dstWidth, uint32_t dstHeight) const;
    // After the frame completed: the pixels as linear float RGBA.
    image::ImageRGBA read() const;
    // The same as image::toSrgb8(read()), without the float copy (16 bytes
    // a pixel, 33 MB at 1920 x 1080): what 8-bit formats are written from.
    image::Image8 readSrgb8() const;

private:
    uint32_t width_, height_;
    TargetFormats formats_;
    vk::Image msaaColor_;  // only when samples > 1
    vk::Image color_;      // single-sample (resolve target)
    vk::Image depth_;
    vk::Buffer readback_;
    uint64_t id_;
    bool storageColor_ = false;
};

// Largest supported sample count not above `want` for colour and depth.
VkSampleCountFlagBits supportedSamples(const vk::Context& ctx, uint32_t want);

}  // namespace vedute::render
