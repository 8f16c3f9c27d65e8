// A running total of the device memory a Context has handed out through
// vk::Buffer and vk::Image (the benchmark's "GPU memory allocated"), and
// the move-only record each allocation keeps so that freeing it, however it
// happens, takes it off the total again.
#pragma once

#include <atomic>
#include <cstdint>
#include <utility>

namespace vedute::vk {

class MemoryTally {
public:
    uint64_t current() const { return current_.load(); }
    uint64_t peak() const { return peak_.load(); }
    // The peak starts again from what is allocated now.
    void resetPeak() { peak_.store(current_.load()); }

    void add(uint64_t bytes) {
        uint64_t now = current_.fetch_add(bytes) + bytes;
        uint64_t p = peak_.load();
        while (now > p && !peak_.compare_exchange_weak(p, now)) {
        }
    }
    void remove(uint64_t bytes) { current_.fetch_sub(bytes); }

private:
    std::atomic<uint64_t> current_{0}, peak_{0};
};

// Counts `bytes` in a tally for as long as it lives.
class TalliedAllocation {
public:
    TalliedAllocation() = default;
    TalliedAllocation(MemoryTally& tally, uint64_t bytes) : tally_(&tally), bytes_(bytes) { tally.add(bytes); }
    ~TalliedAllocation() { release(); }
    TalliedAllocation(const TalliedAllocation&) = delete;
    TalliedAllocation& operator=(const TalliedAllocation&) = delete;
    TalliedAllocation(TalliedAllocation&& o) noexcept
        : tally_(std::exchange(o.tally_, nullptr)), bytes_(std::exchange(o.bytes_, 0)) {}
    TalliedAllocation& operator=(TalliedAllocation&& o) noexcept {
        if (this != &o) {
            release();
            tally_ = std::exchange(o.tally_, nullptr);
            bytes_ = std::exchange(o.bytes_, 0);
        }
        return *this;
    }
    uint64_t bytes() const { return bytes_; }

private:
    void release() {
        if (tally_) tally_->remove(bytes_);
        tally_ = nullptr;
        bytes_ = 0;
    }
    MemoryTally* tally_ = nullptr;
    uint64_t bytes_ = 0;
};

}  // namespace vedute::vk
