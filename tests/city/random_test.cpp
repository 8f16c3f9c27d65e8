#include "city/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace vedute::city;

TEST(CityRandom, SameSeedSameStream) {
    Rng a(42), b(42);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(CityRandom, NearbySeedsDiffer) {
    Rng a(1), b(2);
    int same = 0;
    for (int i = 0; i < 100; ++i) same += a.next() == b.next();
    EXPECT_LT(same, 3);
}

TEST(CityRandom, KnownFirstValuesArePortable) {
    // Pinned values: a change here changes every generated city.
    uint64_t s = 0;
    EXPECT_EQ(splitmix64(s), 0xe220a8397b1dcdafull);  // the published first splitmix64 output
    Rng r(1);
    EXPECT_EQ(r.next(), 0x63b34e67u);
    EXPECT_EQ(r.next(), 0x9578684cu);
    EXPECT_NE(hashCombine(1, 2), hashCombine(2, 1));
}

TEST(CityRandom, UniformStaysInRange) {
    Rng r(7);
    double sum = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const float u = r.uniform();
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        const double d = r.uniformDouble();
        ASSERT_GE(d, 0.0);
        ASSERT_LT(d, 1.0);
        sum += u;
    }
    EXPECT_NEAR(sum / 100000.0, 0.5, 0.01);
}

TEST(CityRandom, IntRangeIsInclusiveAndCoversAllValues) {
    Rng r(9);
    std::set<int> seen;
    for (int i = 0; i < 2000; ++i) {
        const int v = r.intRange(-3, 3);
        ASSERT_GE(v, -3);
        ASSERT_LE(v, 3);
        seen.insert(v);
    }
    EXPECT_EQ(seen.size(), 7u);
    EXPECT_EQ(r.intRange(5, 5), 5);
}

TEST(CityRandom, NormalishHasUnitVariance) {
    Rng r(11);
    double sum = 0.0, sq = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double x = r.normalish();
        sum += x;
        sq += x * x;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.02);
    EXPECT_NEAR(sq / n, 1.0, 0.03);
}
