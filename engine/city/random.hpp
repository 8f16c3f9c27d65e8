// Deterministic pseudo-random numbers for the generator. The streams are the
// same on every platform and standard library: no std:: distributions, only
// integer arithmetic and exactly rounded float operations.
#pragma once

#include <cstdint>

namespace vedute::city {

// splitmix64: advances `state` and returns a well-mixed 64-bit value.
inline uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// A stateless 64-bit mix (one splitmix64 step from x).
inline uint64_t mix64(uint64_t x) { return splitmix64(x); }

// Order-dependent combination of a running hash with one more value; used
// to derive independent seeds (per patch, per node) from the city seed.
inline uint64_t hashCombine(uint64_t h, uint64_t v) {
    return mix64(h ^ (mix64(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)));
}

// PCG32 (XSH-RR variant), seeded through splitmix64 so that nearby seeds give
// unrelated streams.
class Rng {
public:
    explicit Rng(uint64_t seed) {
        uint64_t s = seed;
        inc_ = (splitmix64(s) << 1) | 1u;
        state_ = 0;
        next();
        state_ += splitmix64(s);
        next();
    }

    uint32_t next() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ull + inc_;
        const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }

    // Uniform in [0, 1) with 24 random bits (every value exactly representable).
    float uniform() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }

    // Uniform in [0, 1) with 53 random bits.
    double uniformDouble() {
        const uint64_t hi = next() >> 5, lo = next() >> 6;  // 27 + 26 bits
        return (static_cast<double>(hi) * 67108864.0 + static_cast<double>(lo)) *
               (1.0 / 9007199254740992.0);
    }

    // Uniform in [lo, hi).
    float range(float lo, float hi) { return lo + (hi - lo) * uniform(); }

    // Uniform integer in [lo, hi] (inclusive); unbiased (rejection sampling).
    int intRange(int lo, int hi) {
        if (hi <= lo) return lo;
        const uint32_t span = static_cast<uint32_t>(static_cast<int64_t>(hi) - lo) + 1u;
        const uint32_t limit = static_cast<uint32_t>(-span) % span;  // 2^32 mod span
        uint64_t m;
        do {
            m = static_cast<uint64_t>(next()) * span;
        } while (static_cast<uint32_t>(m) < limit);
        return static_cast<int>(static_cast<int64_t>(lo) + static_cast<int64_t>(m >> 32));
    }

    // True with probability p.
    bool chance(float p) { return uniform() < p; }

    // Approximately standard normal (Irwin-Hall sum of four uniforms, rescaled);
    // bounded to about +-3.5, which is what a jitter wants anyway.
    float normalish() {
        const float s = uniform() + uniform() + uniform() + uniform();
        return (s - 2.0f) * 1.7320508f;  // sqrt(3): the sum has variance 1/3
    }

private:
    uint64_t state_ = 0, inc_ = 1;
};

}  // namespace vedute::city
