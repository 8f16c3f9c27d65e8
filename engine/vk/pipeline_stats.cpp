#include "vk/pipeline_stats.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vedute::vk {

namespace {
// Results come in the order of the flag bits.
constexpr VkQueryPipelineStatisticFlags kFlags =
    VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_PRIMITIVES_BIT | VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT | VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT |
    VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
constexpr uint32_t kValues = 6;
}  // namespace

PipelineCounts& PipelineCounts::operator+=(const PipelineCounts& o) {
    inputAssemblyPrimitives += o.inputAssemblyPrimitives;
    vertexInvocations += o.vertexInvocations;
    clippingInvocations += o.clippingInvocations;
    clippingPrimitives += o.clippingPrimitives;
    fragmentInvocations += o.fragmentInvocations;
    computeInvocations += o.computeInvocations;
    return *this;
}

PipelineCounts total(const std::vector<PassPipelineCounts>& passes) {
    PipelineCounts t;
    for (const auto& p : passes) t += p.counts;
    return t;
}

PipelineCounts passCounts(const std::vector<PassPipelineCounts>& passes, const std::string& name) {
    PipelineCounts t;
    for (const auto& p : passes)
        if (p.name == name) t += p.counts;
    return t;
}

PipelineStats::PipelineStats(Context& ctx, uint32_t maxPasses) : ctx_(&ctx), maxPasses_(maxPasses) {
    if (!ctx.features().pipelineStatistics || maxPasses == 0) return;
    VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    ci.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    ci.queryCount = maxPasses;
    ci.pipelineStatistics = kFlags;
    VkQueryPool p;
    check(vkCreateQueryPool(ctx.device(), &ci, nullptr, &p), "vkCreateQueryPool");
    pool_ = QueryPool(ctx.device(), p);
}

void PipelineStats::reset(VkCommandBuffer cmd) {
    names_.clear();
    open_ = false;
    if (pool_) vkCmdResetQueryPool(cmd, pool_.get(), 0, maxPasses_);
}

void PipelineStats::begin(VkCommandBuffer cmd, const char* pass) {
    if (!pool_) return;
    if (open_) throw Error("PipelineStats: begin() while a pass is open");
    if (names_.size() >= maxPasses_) throw Error("PipelineStats: more passes than reserved");
    vkCmdBeginQuery(cmd, pool_.get(), uint32_t(names_.size()), 0);
    names_.emplace_back(pass);
    open_ = true;
}

void PipelineStats::end(VkCommandBuffer cmd) {
    if (!pool_ || !open_) return;
    vkCmdEndQuery(cmd, pool_.get(), uint32_t(names_.size() - 1));
    open_ = false;
}

std::vector<PassPipelineCounts> PipelineStats::results() const {
    std::vector<PassPipelineCounts> out;
    if (!pool_ || names_.empty()) return out;
    std::vector<uint64_t> v(names_.size() * kValues);
    VkResult r = vkGetQueryPoolResults(ctx_->device(), pool_.get(), 0, uint32_t(names_.size()),
                                       v.size() * sizeof(uint64_t), v.data(), kValues * sizeof(uint64_t),
                                       VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
    check(r, "vkGetQueryPoolResults");
    for (size_t i = 0; i < names_.size(); ++i) {
        const uint64_t* q = &v[i * kValues];
        out.push_back({names_[i], {q[0], q[1], q[2], q[3], q[4], q[5]}});
    }
    return out;
}

}  // namespace vedute::vk
