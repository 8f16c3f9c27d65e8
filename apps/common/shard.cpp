#include "common/shard.hpp"

#include "core/error.hpp"

#include <cstdlib>
#include <optional>

namespace vedute::cli {

namespace {

constexpr int64_t kMaxShards = 1000000;

// A whole number 0..kMaxShards written in plain digits (no sign, no spaces),
// or nothing.
std::optional<int64_t> wholeNumber(const std::string& s) {
    if (s.empty() || s.size() > 9) return std::nullopt;
    int64_t v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return std::nullopt;
        v = v * 10 + (c - '0');
    }
    if (v > kMaxShards) return std::nullopt;
    return v;
}

[[noreturn]] void fail(const std::string& what, const std::string& reason) {
    throw Error(what + ": " + reason, kExitUsage);
}

int64_t number(const std::string& what, const std::string& s) {
    const auto v = wholeNumber(s);
    if (!v) fail(what, "must be a whole number between 0 and " + std::to_string(kMaxShards) + " (got '" + s + "')");
    return *v;
}

int64_t count(const std::string& what, const std::string& s) {
    const int64_t n = number(what, s);
    if (n < 1) fail(what, "the shard count must be at least 1 (got " + s + ")");
    return n;
}

Shard checked(const std::string& what, int64_t index, int64_t n, const std::string& shown) {
    if (index >= n) fail(what, "the index must be below the count (got " + shown + ")");
    return {int(index), int(n)};
}

Shard fromOption(const std::string& option) {
    const auto slash = option.find('/');
    if (slash == std::string::npos) fail("--shard", "must be i/n, shard i (from 0) of n (got '" + option + "')");
    const int64_t i = number("--shard", option.substr(0, slash));
    const int64_t n = count("--shard", option.substr(slash + 1));
    return checked("--shard", i, n, option);
}

std::string envOr(const EnvLookup& env, const char* name, const std::string& fallback) {
    const char* v = env(name);
    return v ? std::string(v) : fallback;
}

Shard fromSlurm(const EnvLookup& env, const std::string& id) {
    const std::string countText = envOr(env, "SLURM_ARRAY_TASK_COUNT", "");
    if (countText.empty()) fail("SLURM_ARRAY_TASK_COUNT", "not set, but SLURM_ARRAY_TASK_ID is");
    const int64_t n = count("SLURM_ARRAY_TASK_COUNT", countText);
    const int64_t taskId = number("SLURM_ARRAY_TASK_ID", id);
    const int64_t minId = number("SLURM_ARRAY_TASK_MIN", envOr(env, "SLURM_ARRAY_TASK_MIN", "0"));
    const int64_t step = count("SLURM_ARRAY_TASK_STEP", envOr(env, "SLURM_ARRAY_TASK_STEP", "1"));
    const std::string shown = id + " (min " + std::to_string(minId) + ", step " + std::to_string(step) +
                              ", count " + countText + ")";
    if (taskId < minId || (taskId - minId) % step != 0)
        fail("SLURM_ARRAY_TASK_ID", "not one of the array's tasks (got " + shown + ")");
    return checked("SLURM_ARRAY_TASK_ID", (taskId - minId) / step, n, shown);
}

Shard fromIndexedJob(const std::string& index, const std::string& countOption) {
    if (countOption.empty())
        fail("JOB_COMPLETION_INDEX", "set, but --shard-count N (the Job's completions) was not given");
    const int64_t n = count("--shard-count", countOption);
    const int64_t i = number("JOB_COMPLETION_INDEX", index);
    return checked("JOB_COMPLETION_INDEX", i, n, index + " of --shard-count " + countOption);
}

}  // namespace

bool Shard::owns(int64_t item, int64_t total) const {
    return item >= 0 && item < total && item % count == index;
}

int64_t Shard::share(int64_t total) const {
    if (total <= index) return 0;
    return (total - index + count - 1) / count;
}

std::string Shard::name() const { return std::to_string(index) + "/" + std::to_string(count); }

const char* processEnv(const char* name) { return std::getenv(name); }

Shard shardFrom(const std::string& option, const std::string& countOption, const EnvLookup& env) {
    Shard s;
    const std::string slurmId = envOr(env, "SLURM_ARRAY_TASK_ID", "");
    const std::string k8sIndex = envOr(env, "JOB_COMPLETION_INDEX", "");
    if (!option.empty())
        s = fromOption(option);
    else if (!slurmId.empty())
        s = fromSlurm(env, slurmId);
    else if (!k8sIndex.empty())
        s = fromIndexedJob(k8sIndex, countOption);
    else if (!countOption.empty())
        fail("--shard-count", "given, but JOB_COMPLETION_INDEX is not set (outside an Indexed Job use --shard i/n)");
    if (!countOption.empty() && count("--shard-count", countOption) != s.count)
        fail("--shard-count", countOption + " disagrees with the shard count " + std::to_string(s.count) +
                                  " from " + (option.empty() ? "SLURM_ARRAY_TASK_COUNT" : "--shard"));
    return s;
}

}  // namespace vedute::cli
