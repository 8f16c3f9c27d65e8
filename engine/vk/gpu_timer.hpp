// GPU timestamps around passes. lavapipe samples timestamps lazily (see
// shared notes): writing BOTTOM, BOTTOM before a pass and BOTTOM after it,
// and taking the last minus the first, agrees with wall clock there and is
// exact on GPUs. Timestamps go between passes, never inside one.
#pragma once

#include "vk/handle.hpp"

#include <string>
#include <vector>

namespace vedute::vk {

class Context;

struct PassTime {
    std::string name;
    double ms = 0.0;
};

class GpuTimer {
public:
    GpuTimer() = default;
    GpuTimer(Context& ctx, uint32_t maxPasses);

    bool supported() const { return bool(pool_); }
    // Resets the queries; record before any begin().
    void reset(VkCommandBuffer cmd);
    void begin(VkCommandBuffer cmd, const char* pass);
    void end(VkCommandBuffer cmd);
    // After the command buffer completed: the passes recorded since reset().
    std::vector<PassTime> results() const;

private:
    Context* ctx_ = nullptr;
    QueryPool pool_;
    uint32_t maxPasses_ = 0;
    double periodNs_ = 1.0;
    std::vector<std::string> names_;
};

}  // namespace vedute::vk
