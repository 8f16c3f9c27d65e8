// The soak's growth check (apps/bench/growth_check.hpp) on sample series:
// steady memory, noise within the tolerance, a slow leak, growth during the
// warm-up only, styles that hold different amounts, and the warm-up's length.
#include "bench/growth_check.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

using namespace vedute::bench;

namespace {

constexpr uint64_t kMiB = 1024 * 1024;
const GrowthLimits kLimits{300, 300, 256 * 1024};  // warm-up, baseline window, host tolerance

// Samples every 100 frames, 0..frames, from per-frame functions of memory.
template <class Host, class Device>
std::vector<MemorySample> series(uint64_t frames, Host host, Device device) {
    std::vector<MemorySample> out;
    for (uint64_t k = 0; k <= frames; k += kSampleEvery) {
        MemorySample s;
        s.frame = k;
        s.hostAnonBytes = host(k);
        s.hostRssBytes = s.hostHwmBytes = s.hostAnonBytes + 50 * kMiB;  // libraries too
        s.deviceBytes = device(k);
        out.push_back(s);
    }
    return out;
}

uint64_t flatDevice(uint64_t) { return 40 * kMiB; }

// A deterministic jitter of +-amplitude bytes, different at every sample.
uint64_t jitter(uint64_t k, uint64_t amplitude) {
    const uint64_t h = (k * 2654435761u) % 1000;  // 0..999
    return amplitude * h / 500;                   // 0..2 x amplitude
}

}  // namespace

TEST(SoakGrowthCheck, SteadyMemoryPasses) {
    auto s = series(1000, [](uint64_t) { return 300 * kMiB; }, flatDevice);
    EXPECT_FALSE(findGrowth(s, kLimits).has_value());
}

TEST(SoakGrowthCheck, HostNoiseWithinTheTolerancePasses) {
    auto s = series(100000, [](uint64_t k) { return 300 * kMiB + jitter(k, 120 * 1024); }, flatDevice);
    EXPECT_FALSE(findGrowth(s, {20000, 300, kLimits.hostToleranceBytes}).has_value());
}

// Samples caught holding more (seen on lavapipe: +2.8 MiB at two samples in
// a row, once in 10,000 frames) are not growth; the same kept for 300 frames is.
TEST(SoakGrowthCheck, HighHostSamplesPassAStepKeptFails) {
    auto spike = [](uint64_t k) { return 300 * kMiB + (k == 600 || k == 700 ? 2816 * 1024 : 0); };
    EXPECT_FALSE(findGrowth(series(1000, spike, flatDevice), kLimits).has_value());
    auto first = [](uint64_t k) { return 300 * kMiB + (k == 400 ? 2816 * 1024 : 0); };  // the first one checked
    EXPECT_FALSE(findGrowth(series(1000, first, flatDevice), kLimits).has_value());
    auto shortRun = series(400, [](uint64_t k) { return 300 * kMiB + (k == 400 ? kMiB : 0); }, flatDevice);
    EXPECT_TRUE(findGrowth(shortRun, kLimits).has_value());  // one sample checked: that one
    auto step = series(1000, [](uint64_t k) { return 300 * kMiB + (k >= 700 ? 600 * 1024 : 0); }, flatDevice);
    auto g = findGrowth(step, kLimits);
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(g->from, 300 * kMiB);
    EXPECT_EQ(g->to, 300 * kMiB + 600 * 1024);
    EXPECT_EQ(g->fromFrame, 200u);  // the median of frames 100, 200, 300
    EXPECT_GE(g->toFrame, 700u);
}

// 1 KiB a frame over a 1,000-frame soak, with up to 200 KiB of noise, is
// caught: about 600 KiB between the baseline (frame 200, the median of the
// warm-up's last cycle) and the least of the last three samples.
TEST(SoakGrowthCheck, SlowSteadyHostLeakFails) {
    auto s = series(1000, [](uint64_t k) { return 300 * kMiB + 1024 * k + jitter(k, 100 * 1024); }, flatDevice);
    auto g = findGrowth(s, kLimits);
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(g->what, "host anonymous memory (RssAnon)");
    EXPECT_EQ(g->fromFrame, 200u);
    EXPECT_GE(g->toFrame, 800u);
    EXPECT_GT(g->to - g->from, 2 * kLimits.hostToleranceBytes);
    EXPECT_EQ(g->to, s[g->toFrame / kSampleEvery].hostAnonBytes);
}

// VmRSS also counts mapped libraries' pages, which the kernel may drop and
// read back: only anonymous memory is checked.
TEST(SoakGrowthCheck, FileBackedResidentMemoryIsNotChecked) {
    auto s = series(1000, [](uint64_t) { return 300 * kMiB; }, flatDevice);
    for (auto& m : s) m.hostRssBytes += (m.frame / kSampleEvery % 2) * 4 * kMiB;
    EXPECT_FALSE(findGrowth(s, kLimits).has_value());
}

// Caches that fill while the first styles are drawn. Host memory must have
// settled by the baseline's median (frame 200 here); device memory, held
// exactly, may grow up to the warm-up's last sample.
TEST(SoakGrowthCheck, GrowthDuringTheWarmupOnlyPasses) {
    auto s = series(
        1000, [](uint64_t k) { return 200 * kMiB + std::min<uint64_t>(k, 200) * 64 * 1024; },
        [](uint64_t k) { return 10 * kMiB + std::min<uint64_t>(k, 300) * 4096; });
    EXPECT_FALSE(findGrowth(s, kLimits).has_value());
    // The same series checked after frame 100 has grown, both memories.
    auto g = findGrowth(s, {100, 100, kLimits.hostToleranceBytes});
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(g->what, "device memory held");
    for (auto& m : s) m.deviceBytes = 10 * kMiB;
    g = findGrowth(s, {100, 100, kLimits.hostToleranceBytes});
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(g->what, "host anonymous memory (RssAnon)");
}

TEST(SoakGrowthCheck, AnyDeviceGrowthFailsBeforeHostGrowth) {
    auto s = series(
        1000, [](uint64_t k) { return 300 * kMiB + 4096 * k; },
        [](uint64_t k) { return 40 * kMiB + (k >= 900 ? 256 : 0); });
    auto g = findGrowth(s, kLimits);
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(g->what, "device memory held");
    EXPECT_EQ(g->from, 40 * kMiB);
    EXPECT_EQ(g->to, 40 * kMiB + 256);
    EXPECT_EQ(g->fromFrame, 300u);
    EXPECT_EQ(g->toFrame, 900u);
    EXPECT_EQ(g->tolerance, 0u);
}

TEST(SoakGrowthCheck, MemoryThatFallsPasses) {
    auto s = series(
        1000, [](uint64_t k) { return k < 600 ? 300 * kMiB : 280 * kMiB; },
        [](uint64_t k) { return k < 600 ? 40 * kMiB : 39 * kMiB; });
    EXPECT_FALSE(findGrowth(s, kLimits).has_value());
}

// Styles may hold different resources: the baseline is the most over the
// warm-up's last style cycle, not its last sample.
TEST(SoakGrowthCheck, TheBaselineIsTheMostOverTheLastCycleOfTheWarmup) {
    auto byStyle = [](uint64_t k) { return 40 * kMiB + (k / kSampleEvery % 3) * kMiB; };  // 3 styles, each steady
    auto s = series(1200, [](uint64_t) { return 300 * kMiB; }, byStyle);
    EXPECT_FALSE(findGrowth(s, kLimits).has_value());
    s.back().deviceBytes = 42 * kMiB + 1;  // one byte above the most of frames 100..300
    auto g = findGrowth(s, kLimits);
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(g->from, 42 * kMiB);
    EXPECT_EQ(g->fromFrame, 200u);
    EXPECT_EQ(g->toFrame, 1200u);
}

TEST(SoakGrowthCheck, NothingToCheckBeforeTheWarmupEnds) {
    auto s = series(300, [](uint64_t k) { return 300 * kMiB + k * kMiB; }, [](uint64_t k) { return k * kMiB; });
    EXPECT_FALSE(findGrowth(s, kLimits).has_value());
    EXPECT_FALSE(findGrowth({}, kLimits).has_value());
}

TEST(SoakGrowthCheck, DescribeNamesWhatFromToAndFrames) {
    const Growth g{"device memory held", 12 * kMiB, 12 * kMiB + 65536, 300, 900, 0};
    EXPECT_EQ(describe(g), "device memory held grew from 12.00 MiB (frame 300) to 12.06 MiB (frame 900), +65536 bytes "
                           "(tolerance 0)");
}

TEST(SoakGrowthCheck, WarmupIsTheMostOfAFifth200FramesAndAStyleCycle) {
    EXPECT_EQ(soakWarmupFrames(1000, 300), 300u);
    EXPECT_EQ(soakWarmupFrames(1000, 100), 200u);
    EXPECT_EQ(soakWarmupFrames(100000, 300), 20000u);
    EXPECT_EQ(soakWarmupFrames(2345, 300), 500u);  // 469, on the sample grid
    EXPECT_EQ(soakWarmupFrames(1000, 350), 400u);
}
