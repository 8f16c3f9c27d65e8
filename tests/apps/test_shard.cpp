// Shards (apps/common/shard.hpp): --shard i/n, the Slurm and Kubernetes
// indices from the environment, one-line errors for bad values, and items
// dealt out so that every item has exactly one shard.
#include "common/shard.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace {

using vedute::cli::Shard;
using vedute::cli::shardFrom;

struct FakeEnv {
    std::map<std::string, std::string> vars;
    const char* operator()(const char* name) const {
        const auto it = vars.find(name);
        return it == vars.end() ? nullptr : it->second.c_str();
    }
};

Shard shardWith(const std::string& option, const std::string& count, const FakeEnv& env) {
    return shardFrom(option, count, [&](const char* n) { return env(n); });
}

// The error's message, or "" when none was thrown.
std::string errorOf(const std::string& option, const std::string& count, const FakeEnv& env = {}) {
    try {
        (void)shardWith(option, count, env);
    } catch (const vedute::Error& e) {
        EXPECT_EQ(e.exitCode(), vedute::kExitUsage);
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        return e.what();
    }
    return "";
}

TEST(Shard, OptionGivesIndexAndCount) {
    const Shard s = shardWith("2/5", "", {});
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 5);
    EXPECT_EQ(s.name(), "2/5");
    const Shard whole = shardWith("", "", {});
    EXPECT_EQ(whole.index, 0);
    EXPECT_EQ(whole.count, 1);
}

TEST(Shard, BadOptionsAreOneLineErrorsNamingTheOption) {
    EXPECT_EQ(errorOf("3/2", ""), "--shard: the index must be below the count (got 3/2)");
    EXPECT_EQ(errorOf("1/0", ""), "--shard: the shard count must be at least 1 (got 0)");
    EXPECT_EQ(errorOf("2/2", ""), "--shard: the index must be below the count (got 2/2)");
    for (const char* bad : {"-1/2", "a/2", "1/b", "1", "1/2/3", "/2", "1/", " 1/2", "1.0/2", "99999999999/2"})
        EXPECT_EQ(errorOf(bad, "").rfind("--shard: ", 0), 0u) << bad;
}

TEST(Shard, SlurmArrayIndexIsOffsetByItsMinimumAndStep) {
    FakeEnv env{{{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}};
    Shard s = shardWith("", "", env);
    EXPECT_EQ(s.index, 3);
    EXPECT_EQ(s.count, 4);
    env.vars["SLURM_ARRAY_TASK_ID"] = "7";  // --array=5-8
    env.vars["SLURM_ARRAY_TASK_MIN"] = "5";
    s = shardWith("", "", env);
    EXPECT_EQ(s.index, 2);
    env.vars["SLURM_ARRAY_TASK_ID"] = "9";  // --array=1-10:4: tasks 1, 5, 9
    env.vars["SLURM_ARRAY_TASK_MIN"] = "1";
    env.vars["SLURM_ARRAY_TASK_STEP"] = "4";
    env.vars["SLURM_ARRAY_TASK_COUNT"] = "3";
    s = shardWith("", "", env);
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 3);
    // --shard wins over the environment.
    s = shardWith("0/2", "", env);
    EXPECT_EQ(s.index, 0);
    EXPECT_EQ(s.count, 2);
}

TEST(Shard, BadSlurmValuesNameTheVariable) {
    FakeEnv env{{{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}};
    EXPECT_EQ(errorOf("", "", env).rfind("SLURM_ARRAY_TASK_ID: the index must be below the count", 0), 0u);
    env.vars["SLURM_ARRAY_TASK_ID"] = "x";
    EXPECT_EQ(errorOf("", "", env).rfind("SLURM_ARRAY_TASK_ID: must be a whole number", 0), 0u);
    env.vars["SLURM_ARRAY_TASK_ID"] = "1";
    env.vars["SLURM_ARRAY_TASK_COUNT"] = "0";
    EXPECT_EQ(errorOf("", "", env).rfind("SLURM_ARRAY_TASK_COUNT: the shard count must be at least 1", 0), 0u);
    env.vars.erase("SLURM_ARRAY_TASK_COUNT");
    EXPECT_EQ(errorOf("", "", env), "SLURM_ARRAY_TASK_COUNT: not set, but SLURM_ARRAY_TASK_ID is");
    env.vars["SLURM_ARRAY_TASK_COUNT"] = "4";
    env.vars["SLURM_ARRAY_TASK_MIN"] = "2";
    EXPECT_EQ(errorOf("", "", env).rfind("SLURM_ARRAY_TASK_ID: not one of the array's tasks", 0), 0u);
    env.vars["SLURM_ARRAY_TASK_MIN"] = "-1";
    EXPECT_EQ(errorOf("", "", env).rfind("SLURM_ARRAY_TASK_MIN: must be a whole number", 0), 0u);
}

TEST(Shard, IndexedJobNeedsTheShardCount) {
    FakeEnv env{{{"JOB_COMPLETION_INDEX", "1"}}};
    const Shard s = shardWith("", "3", env);
    EXPECT_EQ(s.index, 1);
    EXPECT_EQ(s.count, 3);
    EXPECT_EQ(errorOf("", "", env), "JOB_COMPLETION_INDEX: set, but --shard-count N (the Job's completions) was not given");
    EXPECT_EQ(errorOf("", "1", env).rfind("JOB_COMPLETION_INDEX: the index must be below the count", 0), 0u);
    EXPECT_EQ(errorOf("", "0", env).rfind("--shard-count: the shard count must be at least 1", 0), 0u);
    EXPECT_EQ(errorOf("", "two", env).rfind("--shard-count: must be a whole number", 0), 0u);
    env.vars["JOB_COMPLETION_INDEX"] = "-2";
    EXPECT_EQ(errorOf("", "3", env).rfind("JOB_COMPLETION_INDEX: must be a whole number", 0), 0u);
}

TEST(Shard, ShardCountMustAgreeAndNeedsAnIndex) {
    EXPECT_EQ(errorOf("", "4").rfind("--shard-count: given, but JOB_COMPLETION_INDEX is not set", 0), 0u);
    EXPECT_EQ(errorOf("1/2", "3").rfind("--shard-count: 3 disagrees with the shard count 2 from --shard", 0), 0u);
    EXPECT_EQ(errorOf("1/3", "3"), "");
    FakeEnv slurm{{{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}};
    EXPECT_EQ(errorOf("", "5", slurm).rfind("--shard-count: 5 disagrees", 0), 0u);
}

TEST(Shard, EveryItemHasExactlyOneShardAndSharesDifferByAtMostOne) {
    for (int count : {1, 2, 3, 4, 7}) {
        for (int64_t total : {0, 1, 5, 12, 13, 300}) {
            std::vector<int> owners(size_t(total), 0);
            int64_t minShare = total, maxShare = 0;
            for (int i = 0; i < count; ++i) {
                const Shard s{i, count};
                int64_t mine = 0;
                for (int64_t item = 0; item < total; ++item)
                    if (s.owns(item, total)) ++owners[size_t(item)], ++mine;
                EXPECT_EQ(mine, s.share(total)) << s.name() << " of " << total;
                minShare = std::min(minShare, mine);
                maxShare = std::max(maxShare, mine);
            }
            for (int64_t item = 0; item < total; ++item)
                EXPECT_EQ(owners[size_t(item)], 1) << "item " << item << " of " << total << ", " << count << " shards";
            if (total > 0) {
                EXPECT_LE(maxShare - minShare, 1);
            }
        }
    }
    EXPECT_FALSE((Shard{0, 2}.owns(-2, 10)));
    EXPECT_FALSE((Shard{0, 2}.owns(10, 10)));
}

}  // namespace
