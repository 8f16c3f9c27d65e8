// --calibrate: this device's rates for the three kinds of work a frame is
// made of, and each frame's floor from them. Measured with the renderer's
// own passes and per-pass GPU timestamps at the benchmark's resolution,
// samples and style:
//   fill      `layers` screen-covering quads drawn front-most last, tone pass:
//             pixels/s = fragment invocations / tone time;
//   triangles a grid of `boxes` small flat-roofed boxes (12 triangles each),
//             tone pass: triangles/s = its input-assembly primitives / (tone
//             time - its fragments / fill rate);
//   quads     the same grid's 12 edges a box as strokes (the style's strokes,
//             or panorama's when it has none; edge LOD and generalization
//             off, hidden edges off), edge pass: quads/s = strokes drawn /
//             (edge time - its fragments / fill rate).
// The rates are net of their own fill (at least 10% of the pass time is
// kept), so a frame's cost model is linear: floor = triangles / tri rate +
// quads / quad rate + pixels / fill rate. Without pipeline statistics the
// counts come from the meshes and the rates stay gross (net_of_fill false).
// The device probes (device_probes.hpp) measure the same three rates with
// the least possible shader instead of the engine's: every frame gets both
// floors, the engine's and the device's.
#pragma once

#include "device_probes.hpp"

#include "render/style.hpp"

#include <nlohmann/json.hpp>

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>

namespace vedute::vk { class Context; }

namespace vedute::bench {

struct CalibrationOptions {
    uint32_t width = 1280, height = 720;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    render::Style style;
    uint32_t boxes = 10000;
    uint32_t fillLayers = 8;
    int warmup = 1, frames = 3;
    // Called after every frame rendered (progress): done, total.
    std::function<void(int, int)> progress;
    int probeRepeats = 5;  // timed runs of each device probe (the best is kept)
};

struct Calibration {
    uint32_t boxes = 0, fillLayers = 0;
    int frames = 0;
    uint64_t triangles = 0, quads = 0, pixels = 0;  // per frame: the triangle, quad and fill scenes' work
    uint64_t toneFragments = 0, edgeFragments = 0;  // the grid's fragments, taken off its pass times
    double toneMs = 0, edgesMs = 0, fillMs = 0;     // medians
    double trianglesPerS = 0, quadsPerS = 0, pixelsPerS = 0;
    bool netOfFill = false;
    DeviceProbes device;  // the device's rates with minimal shaders
};

Calibration calibrate(vk::Context& ctx, const CalibrationOptions& o);

// The floor of a frame with this work, in milliseconds.
double floorMs(const Calibration& c, uint64_t triangles, uint64_t quads, uint64_t pixels);
// The same work at the device probes' rates.
double deviceFloorMs(const Calibration& c, uint64_t triangles, uint64_t quads, uint64_t pixels);

nlohmann::json calibrationJson(const Calibration& c);

}  // namespace vedute::bench
