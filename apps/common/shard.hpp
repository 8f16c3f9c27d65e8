// Sharing a job's items (a sequence's frames, a poster's tiles) among
// processes that an existing scheduler starts: --shard i/n, or a Slurm job
// array's or a Kubernetes Indexed Job's index from the environment.
//
// Items are dealt out interleaved (item k belongs to shard k mod n), not in
// contiguous runs: neighbouring frames and tiles cost about the same, so
// the costly stretch of a fly-through (over downtown) or the busy middle of
// a poster is split among all shards instead of landing on one, and every
// shard's share differs from the others' by at most one item.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace vedute::cli {

struct Shard {
    int index = 0;  // 0-based, < count
    int count = 1;
    // Whether this shard renders `item` of `total` (0 <= item < total).
    bool owns(int64_t item, int64_t total) const;
    // How many of `total` items this shard owns.
    int64_t share(int64_t total) const;
    std::string name() const;  // "2/4"
};

// Looks up an environment variable (nullptr: unset); tests pass their own.
using EnvLookup = std::function<const char*(const char*)>;
const char* processEnv(const char* name);  // std::getenv

// The shard of this process. `option` is --shard's value ("i/n", "" when not
// given), `countOption` --shard-count's ("" when not given). In order:
//   --shard i/n;
//   SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN, divided by
//     SLURM_ARRAY_TASK_STEP where set) of SLURM_ARRAY_TASK_COUNT;
//   JOB_COMPLETION_INDEX (Kubernetes Indexed Jobs) of --shard-count N;
//   else 0/1, the whole job.
// A --shard-count that disagrees with the count chosen is an error, as is
// --shard-count without an index to go with it. Bad values throw
// vedute::Error (kExitUsage) with one line naming the option or variable:
// "--shard: the index must be below the count (got 3/2)".
Shard shardFrom(const std::string& option, const std::string& countOption,
                const EnvLookup& env = processEnv);

}  // namespace vedute::cli
