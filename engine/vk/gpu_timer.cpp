#include "vk/gpu_timer.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vedute::vk {

namespace {
constexpr uint32_t kQueriesPerPass = 3;
}

GpuTimer::GpuTimer(Context& ctx, uint32_t maxPasses) : ctx_(&ctx), maxPasses_(maxPasses) {
    const auto& props = ctx.properties();
    if (props.limits.timestampPeriod <= 0.0f || !props.limits.timestampComputeAndGraphics) return;
    periodNs_ = props.limits.timestampPeriod;
    VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    ci.queryCount = maxPasses * kQueriesPerPass;
    VkQueryPool p;
    check(vkCreateQueryPool(ctx.device(), &ci, nullptr, &p), "vkCreateQueryPool");
    pool_ = QueryPool(ctx.device(), p);
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    names_.clear();
    if (pool_) vkCmdResetQueryPool(cmd, pool_.get(), 0, maxPasses_ * kQueriesPerPass);
}

void GpuTimer::begin(VkCommandBuffer cmd, const char* pass) {
    if (!pool_) return;
    if (names_.size() >= maxPasses_) throw Error("GpuTimer: more passes than reserved");
    uint32_t q = uint32_t(names_.size()) * kQueriesPerPass;
    names_.emplace_back(pass);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_.get(), q + 0);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_.get(), q + 1);
}

void GpuTimer::end(VkCommandBuffer cmd) {
    if (!pool_ || names_.empty()) return;
    uint32_t q = uint32_t(names_.size() - 1) * kQueriesPerPass;
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_.get(), q + 2);
}

std::vector<PassTime> GpuTimer::results() const {
    std::vector<PassTime> out;
    if (!pool_ || names_.empty()) return out;
    std::vector<uint64_t> ts(names_.size() * kQueriesPerPass);
    VkResult r = vkGetQueryPoolResults(ctx_->device(), pool_.get(), 0, uint32_t(ts.size()),
                                       ts.size() * sizeof(uint64_t), ts.data(), sizeof(uint64_t),
                                       VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
    check(r, "vkGetQueryPoolResults");
    for (size_t i = 0; i < names_.size(); ++i) {
        uint64_t t0 = ts[i * kQueriesPerPass], t1 = ts[i * kQueriesPerPass + 2];
        out.push_back({names_[i], t1 > t0 ? double(t1 - t0) * periodNs_ * 1e-6 : 0.0});
    }
    return out;
}

}  // namespace vedute::vk
