// A small deterministic generator for the tests that sample cameras or
// scenes at random: the same seed, the same sequence on every platform.
#pragma once

#include <cstdint>

namespace vedute::test {

struct Rng {
    uint64_t s;
    float next() {  // in [0, 1)
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return float((s >> 40) & 0xffffff) / 16777216.0f;
    }
    float range(float a, float b) { return a + (b - a) * next(); }
};

}  // namespace vedute::test
