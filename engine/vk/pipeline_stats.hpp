// Pipeline-statistics queries per pass (input-assembly primitives, vertex,
// clipping, fragment and compute invocations), alongside GpuTimer. A query
// of this type cannot nest, so each pass gets its own query, begun and ended
// between passes (outside render pass instances); totals are sums. Without
// the device feature pipelineStatisticsQuery nothing is recorded and
// results() is empty.
#pragma once

#include "vk/handle.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vedute::vk {

class Context;

struct PipelineCounts {
    uint64_t inputAssemblyPrimitives = 0;
    uint64_t vertexInvocations = 0;
    uint64_t clippingInvocations = 0;  // primitives that reached the clipper
    uint64_t clippingPrimitives = 0;   // primitives it passed on to rasterization
    uint64_t fragmentInvocations = 0;
    uint64_t computeInvocations = 0;
    PipelineCounts& operator+=(const PipelineCounts& o);
};

struct PassPipelineCounts {
    std::string name;
    PipelineCounts counts;
};

// The sum over passes.
PipelineCounts total(const std::vector<PassPipelineCounts>& passes);
// The counts of the pass with this name (zeros when absent).
PipelineCounts passCounts(const std::vector<PassPipelineCounts>& passes, const std::string& name);

class PipelineStats {
public:
    PipelineStats() = default;
    PipelineStats(Context& ctx, uint32_t maxPasses);

    bool supported() const { return bool(pool_); }
    // Resets the queries; record outside any render pass, before begin().
    void reset(VkCommandBuffer cmd);
    // Between passes (outside render pass instances); one pass at a time.
    void begin(VkCommandBuffer cmd, const char* pass);
    void end(VkCommandBuffer cmd);
    // After the command buffer completed: the passes recorded since reset().
    std::vector<PassPipelineCounts> results() const;

private:
    Context* ctx_ = nullptr;
    QueryPool pool_;
    uint32_t maxPasses_ = 0;
    bool open_ = false;
    std::vector<std::string> names_;
};

}  // namespace vedute::vk
