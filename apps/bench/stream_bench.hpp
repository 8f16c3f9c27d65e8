// vedute-bench --stream: a tileset streamed within its budgets along the
// workload's cameras (issue 15). Per frame: wall time (streaming update +
// render), the update's share, GPU bytes against the budget, tiles
// resident, placed and evicted, and whether the frame waited on the
// loader; in summary the time to the first complete frame (the first
// camera settled), tiles loaded per second and frames that waited.
#pragma once

#include "options.hpp"

#include <nlohmann/json.hpp>
#include <vulkan/vulkan.h>

namespace vedute::vk { class Context; }

namespace vedute::bench {

// The report's "stream" object.
nlohmann::json runStreamBench(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples);

}  // namespace vedute::bench
