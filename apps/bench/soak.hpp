// vedute-bench --soak N: N pipelined frames of one scene while the camera
// orbits and climbs and the style changes every 50 frames (every preset of
// styles/, the --style given first), with host and device memory sampled
// every 100 frames; the run fails when what the process holds grew after
// the warm-up (growth_check.hpp).
#pragma once

#include "growth_check.hpp"
#include "options.hpp"

#include <nlohmann/json.hpp>
#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::vk { class Context; }

namespace vedute::bench {

// The exit status of a soak whose memory grew (after the outputs are written).
inline constexpr int kExitSoakGrowth = 8;
// Frames drawn in each style before the next.
inline constexpr uint64_t kStyleEvery = 50;
// Host RssAnon may rise this much above the baseline (see soak.cpp for why).
inline constexpr uint64_t kHostToleranceBytes = 1024 * 1024;

struct SoakReport {
    uint64_t frames = 0, objects = 0;
    std::vector<std::string> styles;  // in the order drawn
    GrowthLimits limits;
    std::vector<MemorySample> samples;
    double seconds = 0;  // the frames, from the first submit to the last finished
    bool memoryBudgetExt = false;     // the device reports heap usage (VK_EXT_memory_budget)
    std::optional<Growth> growth;
};

// Before any thread starts (the Vulkan context's): one malloc arena, so
// that RssAnon follows what is held, not how each thread's arena keeps
// what it freed (see soak.cpp).
void useOneMallocArena();

SoakReport runSoak(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples);

// The report's "soak" object, and one CSV row per sample.
nlohmann::json soakJson(const SoakReport& r);
void writeSoakCsv(const std::string& path, const SoakReport& r);

}  // namespace vedute::bench
