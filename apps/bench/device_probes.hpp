// --calibrate's device probes: what the device does with the least possible
// shader, beside calibrate.hpp's rates (which go through the engine's own
// passes and shaders, so a frame's ratio to them cannot see shader cost).
// Benchmark code: each probe has its own pipeline and shaders
// (shaders/bench_probe_*), no engine pass is involved. On an offscreen
// target of the benchmark's size and samples:
//   fill       screen-covering triangles, one constant colour, no depth
//              test: pixels/s;
//   triangles  4 x 4 px squares (two triangles, four vertices of position
//              and normal, indexed), one matrix, one dot(N, L), depth test
//              and write, each layer nearer than the last; half of them face
//              away and are culled, as about half of a closed mesh's do (a
//              frame's drawn triangles count its back faces): triangles/s;
//   quads      3 x 30 px stroke quads pulled from a storage buffer (six
//              vertices each), expanded in screen space, one blended ink:
//              quads/s.
// Every probe lies on whole pixels, so its fragments are known exactly (each
// covered pixel once per layer); with pipeline statistics they are counted
// too, and the counts are what the rates use, as a frame's shaded pixels are
// counted (lavapipe counts whole 4 x 4 blocks: a 3 px stroke counts more
// than it covers). The triangle and quad rates are net of their own fill at
// the fill probe's rate (at least 10% of the time kept), as calibrate.hpp's
// are, so the device floor of a frame is triangles / rate + quads / rate +
// shaded pixels / rate. Each probe's rendering is timed alone with GPU timestamps (its clear
// is an untimed pass before it): once to warm up (lavapipe compiles on first
// use; this run is the counted one), then `repeats` times, keeping the best
// time: the device's capability, the least disturbed by other load on a
// shared machine (the median is reported too).
#pragma once

#include <nlohmann/json.hpp>

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>

namespace vedute::vk { class Context; }

namespace vedute::bench {

struct DeviceProbeOptions {
    uint32_t width = 1280, height = 720;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    int repeats = 5;
};

struct DeviceProbe {
    uint64_t work = 0;       // per run: pixels covered (fill), triangles or quads
    uint64_t layers = 0;     // times the probe's pattern covers the target
    uint64_t fragments = 0;  // per run, from the geometry (exact: whole pixels)
    std::optional<uint64_t> countedFragments;  // the warm-up run's, with pipeline statistics
    double bestMs = 0, medianMs = 0;
    // Per second of the best time: counted fragments (else work) for the
    // fill; work net of its fill for triangles and quads.
    double perS = 0;
};

struct DeviceProbes {
    int repeats = 0;
    DeviceProbe fill, triangles, quads;
};

DeviceProbes runDeviceProbes(vk::Context& ctx, const DeviceProbeOptions& o);

// The device floor of a frame with this work, in milliseconds.
double deviceFloorMs(const DeviceProbes& d, uint64_t triangles, uint64_t quads, uint64_t pixels);

nlohmann::json deviceProbesJson(const DeviceProbes& d);

}  // namespace vedute::bench
