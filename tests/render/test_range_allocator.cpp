// The streamed scene's pools (issue 15): RangeAllocator against a bitmap
// of the same operations, and ScenePools placing and removing tiles.
#include "core/error.hpp"
#include "render/range_allocator.hpp"
#include "render/scene_pools.hpp"
#include "test_random.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace vedute;

TEST(RangeAllocator, FirstFitMergesNeighboursAndRefusesBadReleases) {
    render::RangeAllocator a(100);
    EXPECT_EQ(a.allocate(30), 0u);
    EXPECT_EQ(a.allocate(30), 30u);
    EXPECT_EQ(a.allocate(30), 60u);
    EXPECT_FALSE(a.allocate(11).has_value()) << "10 left";
    EXPECT_EQ(a.used(), 90u);
    a.release(30, 30);
    EXPECT_EQ(a.largestFree(), 30u);
    EXPECT_EQ(a.allocate(20), 30u) << "first fit: the hole";
    a.release(0, 30);
    a.release(30, 20);  // merges with [0, 30) and [50, 60)
    EXPECT_EQ(a.freeRanges(), 2u);
    EXPECT_EQ(a.largestFree(), 60u);
    EXPECT_THROW(a.release(10, 5), Error) << "already free";
    EXPECT_THROW(a.release(95, 10), Error) << "past the end";
    EXPECT_THROW(a.release(55, 10), Error) << "half free";
    a.release(60, 30);
    EXPECT_EQ(a.used(), 0u);
    EXPECT_EQ(a.freeRanges(), 1u);
    EXPECT_EQ(a.largestFree(), 100u);
    EXPECT_EQ(a.allocate(0), 0u) << "nothing, anywhere";
}

TEST(RangeAllocator, RandomAllocationsMatchABitmap) {
    constexpr uint64_t kCapacity = 4096;
    render::RangeAllocator a(kCapacity);
    std::vector<uint8_t> used(kCapacity, 0);
    std::vector<std::pair<uint64_t, uint64_t>> live;
    test::Rng rng{77};
    size_t refused = 0;
    for (int step = 0; step < 20000; ++step) {
        if (live.empty() || rng.next() < 0.55f) {
            const uint64_t n = 1 + uint64_t(rng.next() * 200.0f);
            // The bitmap's first fit.
            std::optional<uint64_t> expected;
            for (uint64_t s = 0, run = 0; s < kCapacity; ++s) {
                run = used[s] ? 0 : run + 1;
                if (run == n) {
                    expected = s + 1 - n;
                    break;
                }
            }
            const std::optional<uint64_t> got = a.allocate(n);
            ASSERT_EQ(got.has_value(), expected.has_value()) << "step " << step;
            if (!got) {
                ++refused;
                continue;
            }
            ASSERT_EQ(*got, *expected) << "step " << step;
            for (uint64_t s = *got; s < *got + n; ++s) used[s] = 1;
            live.emplace_back(*got, n);
        } else {
            const size_t k = size_t(rng.next() * float(live.size())) % live.size();
            a.release(live[k].first, live[k].second);
            for (uint64_t s = live[k].first; s < live[k].first + live[k].second; ++s) used[s] = 0;
            live.erase(live.begin() + ptrdiff_t(k));
        }
        uint64_t inUse = 0;
        for (uint8_t u : used) inUse += u;
        ASSERT_EQ(a.used(), inUse) << "step " << step;
    }
    EXPECT_GT(refused, 10u) << "the pool filled now and then";
}

TEST(ScenePools, ATileTakesRangesInEveryPoolOrNone) {
    render::PoolCapacity cap;
    cap.vertices = 100, cap.indices = 300, cap.edges = 50, cap.records = 10, cap.clusters = 4;
    render::ScenePools pools(cap);
    render::TileRanges small;
    small.vertexCount = 40, small.indexCount = 120, small.edgeCount = 20, small.recordCount = 4, small.clusterCount = 1;
    const auto a = pools.place(7, small);
    ASSERT_TRUE(a);
    const auto b = pools.place(8, small);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->firstVertex, 40u);
    EXPECT_EQ(b->firstRecord, 4u);
    EXPECT_THROW(pools.place(7, small), Error) << "placed twice";
    const uint64_t before = pools.usedBytes();
    EXPECT_FALSE(pools.place(9, small)) << "vertices: 20 left";
    EXPECT_EQ(pools.usedBytes(), before) << "nothing taken from the other pools";
    ASSERT_TRUE(pools.remove(7));
    EXPECT_FALSE(pools.remove(7));
    const auto c = pools.place(9, small);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->firstVertex, 0u) << "the freed ranges again";
    EXPECT_EQ(pools.tiles(), 2u);
}

TEST(ScenePools, TheBudgetSharedOutFitsInIt) {
    for (uint64_t mib : {1ull, 64ull, 1024ull}) {
        const render::PoolCapacity c = render::poolCapacityFor(mib << 20);
        EXPECT_LE(c.bytes(), mib << 20);
        EXPECT_GT(c.bytes(), (mib << 20) * 9 / 10) << "the budget used";
        EXPECT_EQ(c.indices % 3, 0u);
        EXPECT_GT(c.clusters, 0u);
    }
}
