#include "growth_check.hpp"

#include <algorithm>
#include <cstdio>

namespace vedute::bench {

namespace {

using Value = uint64_t (*)(const MemorySample&);

std::vector<const MemorySample*> baselineWindow(const std::vector<MemorySample>& samples, const GrowthLimits& limits) {
    const uint64_t start = limits.warmupFrames - std::min(limits.warmupFrames, limits.baselineFrames);
    std::vector<const MemorySample*> out;
    for (const MemorySample& s : samples)
        if (s.frame > start && s.frame <= limits.warmupFrames) out.push_back(&s);
    return out;
}

// The sample holding the median value (the lower middle of an even count).
const MemorySample* median(std::vector<const MemorySample*> v, Value value) {
    std::stable_sort(v.begin(), v.end(), [&](auto* a, auto* b) { return value(*a) < value(*b); });
    return v[(v.size() - 1) / 2];
}

// Exact: the most held in the baseline window, and every later sample.
std::optional<Growth> deviceGrowth(const std::vector<MemorySample>& samples, const GrowthLimits& limits) {
    const Value value = [](const MemorySample& s) { return s.deviceBytes; };
    const MemorySample* base = nullptr;
    for (const MemorySample* s : baselineWindow(samples, limits))
        if (!base || value(*s) >= value(*base)) base = s;  // the latest of equals
    if (!base) return std::nullopt;
    std::optional<Growth> worst;
    for (const MemorySample& s : samples)
        if (s.frame > limits.warmupFrames && value(s) > value(*base) && (!worst || value(s) > worst->to))
            worst = Growth{"device memory held", value(*base), value(s), base->frame, s.frame, 0};
    return worst;
}

// Noisy: the median of the baseline window against the least of every
// three consecutive later samples, so that memory caught mid-allocation (a
// sample or two, then freed) is not growth but memory kept for 300 frames is.
std::optional<Growth> hostGrowth(const std::vector<MemorySample>& samples, const GrowthLimits& limits) {
    const Value value = [](const MemorySample& s) { return s.hostAnonBytes; };
    const std::vector<const MemorySample*> window = baselineWindow(samples, limits);
    if (window.empty()) return std::nullopt;
    const MemorySample* base = median(window, value);
    std::vector<const MemorySample*> later;
    for (const MemorySample& s : samples)
        if (s.frame > limits.warmupFrames) later.push_back(&s);
    std::optional<Growth> worst;
    // Every three consecutive samples (all of them when fewer).
    for (size_t end = std::min<size_t>(3, later.size()); end <= later.size() && end > 0; ++end) {
        const MemorySample* kept = later[end - 1];
        for (size_t j = end >= 3 ? end - 3 : 0; j < end; ++j)
            if (value(*later[j]) < value(*kept)) kept = later[j];
        if (value(*kept) <= value(*base) + limits.hostToleranceBytes || (worst && value(*kept) <= worst->to)) continue;
        worst = Growth{"host anonymous memory (RssAnon)", value(*base), value(*kept), base->frame, kept->frame,
                       limits.hostToleranceBytes};
    }
    return worst;
}

std::string mib(uint64_t bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f MiB", double(bytes) / 1048576.0);
    return buf;
}

}  // namespace

std::optional<Growth> findGrowth(const std::vector<MemorySample>& samples, const GrowthLimits& limits) {
    if (auto g = deviceGrowth(samples, limits)) return g;
    return hostGrowth(samples, limits);
}

std::string describe(const Growth& g) {
    return g.what + " grew from " + mib(g.from) + " (frame " + std::to_string(g.fromFrame) + ") to " + mib(g.to) +
           " (frame " + std::to_string(g.toFrame) + "), +" + std::to_string(g.to - g.from) + " bytes (tolerance " +
           std::to_string(g.tolerance) + ")";
}

uint64_t soakWarmupFrames(uint64_t frames, uint64_t cycleFrames) {
    const uint64_t most = std::max({(frames + 4) / 5, uint64_t(200), cycleFrames});
    return (most + kSampleEvery - 1) / kSampleEvery * kSampleEvery;
}

}  // namespace vedute::bench
