// The soak's verdict (vedute-bench --soak): memory samples taken every 100
// frames, and whether what the process holds grew after the warm-up. A
// pure function of the samples, so that its rules are unit-tested on series
// (no growth, noise, a slow leak, growth during warm-up only).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::bench {

// Samples are taken every this many frames.
inline constexpr uint64_t kSampleEvery = 100;

struct MemorySample {
    uint64_t frame = 0;                              // frames submitted before the sample was taken
    uint64_t hostRssBytes = 0, hostHwmBytes = 0;     // VmRSS, VmHWM (0 where unknown)
    // RssAnon: the resident memory not backed by files, what a leak grows
    // (VmRSS also counts the pages of mapped libraries, which the kernel may
    // drop and read back). Checked.
    uint64_t hostAnonBytes = 0;
    // vk::MemoryTally: the most held between frames since the previous
    // sample, and the peak at any time (inside frames too) since then.
    uint64_t deviceBytes = 0, devicePeakBytes = 0;
    std::optional<uint64_t> heapUsageBytes;          // VK_EXT_memory_budget, where the device has it
    double seconds = 0;                              // since the first frame (reported, not checked)
};

struct GrowthLimits {
    uint64_t warmupFrames = 0;  // samples after this frame are checked
    // The baseline comes from the samples in (warmupFrames - baselineFrames,
    // warmupFrames]: the warm-up's last style cycle, since styles may hold
    // different resources.
    uint64_t baselineFrames = kSampleEvery;
    uint64_t hostToleranceBytes = 0;  // allowed RssAnon rise (allocator and driver noise)
};

// What grew: from the baseline to the sample that exceeded it by the most.
struct Growth {
    std::string what;  // "device memory held", "host anonymous memory (RssAnon)"
    uint64_t from = 0, to = 0, fromFrame = 0, toFrame = 0;
    uint64_t tolerance = 0;
};

// Device memory, exact, may not grow at all: no sample after the warm-up
// above the most of the baseline window. Host RssAnon is noisy: the median
// of the baseline window against the least of every three consecutive
// samples after the warm-up (of all of them when fewer), which may exceed it
// by the tolerance; memory caught mid-allocation at a sample or two does not
// fail, memory kept for 300 frames does. Device growth is reported when both grew;
// nullopt when nothing did or no sample falls in the baseline window.
std::optional<Growth> findGrowth(const std::vector<MemorySample>& samples, const GrowthLimits& limits);

// One line: "device memory held grew from 12.00 MiB (frame 300) to 12.06 MiB
// (frame 900), +65536 bytes (tolerance 0)".
std::string describe(const Growth& g);

// The soak's warm-up for a run of `frames` whose styles repeat every
// `cycleFrames`: the most of 20 % of the frames, 200 frames and one whole
// style cycle (each style's resources allocated once), rounded up to the
// sample grid so that the baseline ends on a sample.
uint64_t soakWarmupFrames(uint64_t frames, uint64_t cycleFrames);

}  // namespace vedute::bench
