// Stroke textures for the expressive edge pass (after Döllner & Walther
// 2003): every edge is a quad textured with a start cap, a middle that
// repeats along the stroke, and an end cap. This file builds them on the CPU:
// procedural sets (ink, pencil, brush, dashed, charcoal), user images loaded
// through the image module (image/image_reader; defined in
// stroke_image_file.cpp, so the rest needs no image library), and flat test
// textures. No Vulkan here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vedute::render {

// All stroke images share one size so they can live in one texture array
// (lavapipe has no descriptor indexing).
inline constexpr uint32_t kStrokeTexWidth = 256;  // along the stroke (u)
inline constexpr uint32_t kStrokeTexHeight = 32;  // across the stroke (v); v = 0.5 is the stroke's centre line

struct StrokeImage {
    uint32_t width = kStrokeTexWidth, height = kStrokeTexHeight;
    // RGBA8, row-major, row 0 = v 0; straight (not premultiplied) alpha =
    // ink coverage.
    std::vector<uint8_t> rgba;

    const uint8_t* at(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
    uint8_t* at(uint32_t x, uint32_t y) { return &rgba[(size_t(y) * width + x) * 4]; }
    // Coverage in [0, 1].
    float alpha(uint32_t x, uint32_t y) const { return float(at(x, y)[3]) * (1.0f / 255.0f); }
};

struct StrokeSet {
    StrokeImage start, middle, end;  // start cap, repeating middle, end cap
};

// The procedural stroke kinds, in a fixed order: ink, pencil, brush, dashed,
// charcoal.
std::vector<std::string> proceduralStrokeNames();

// Builds a procedural stroke set. Deterministic (own hash noise, no clock, no
// std:: distributions): the same name gives the same bytes everywhere.
// Procedural strokes are white (RGB 255) with the shape in alpha, so the edge
// pass tints them. The middle tiles seamlessly in u; the start cap enters at
// u = 0 and joins the middle at u = 1, the end cap mirrors it. Across v the
// body is centred on v = 0.5 and the top and bottom rows are transparent.
// Throws vedute::Error for an unknown name.
StrokeSet proceduralStroke(const std::string& name);

// Loads a user stroke image (PNG or anything OpenImageIO reads; it must have
// an alpha channel) and resamples it to kStrokeTexWidth x kStrokeTexHeight
// with straight alpha. Grey+alpha images become grey RGB. Throws
// vedute::Error naming the file when it is missing or unreadable, has no
// alpha channel, or has a zero or absurd (> 8192 px a side) size.
StrokeImage loadStrokeImage(const std::string& path);

// A test texture: colour (r, g, b) everywhere, alpha 255 on the rows whose
// centre v lies in [v0, v1] and 0 elsewhere.
StrokeImage solidStroke(uint8_t r, uint8_t g, uint8_t b, float v0 = 0.0f, float v1 = 1.0f);

}  // namespace vedute::render
