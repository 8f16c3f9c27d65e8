#include "render/range_allocator.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <string>

namespace vedute::render {

RangeAllocator::RangeAllocator(uint64_t capacity) : capacity_(capacity) {
    if (capacity > 0) free_.emplace(0, capacity);
}

std::optional<uint64_t> RangeAllocator::allocate(uint64_t count) {
    if (count == 0) return 0;
    for (auto it = free_.begin(); it != free_.end(); ++it) {
        if (it->second < count) continue;
        const uint64_t offset = it->first, left = it->second - count;
        free_.erase(it);
        if (left > 0) free_.emplace(offset + count, left);
        used_ += count;
        return offset;
    }
    return std::nullopt;
}

void RangeAllocator::release(uint64_t offset, uint64_t count) {
    if (count == 0) return;
    auto fail = [&] {
        throw Error("range allocator: [" + std::to_string(offset) + ", +" + std::to_string(count) +
                    ") is not a range in use");
    };
    if (offset + count > capacity_ || offset + count < offset) fail();
    auto next = free_.lower_bound(offset);
    if (next != free_.end() && next->first < offset + count) fail();  // overlaps a free range after
    auto prev = next == free_.begin() ? free_.end() : std::prev(next);
    if (prev != free_.end() && prev->first + prev->second > offset) fail();  // overlaps the one before
    used_ -= count;
    if (prev != free_.end() && prev->first + prev->second == offset) {  // joins the one before
        offset = prev->first;
        count += prev->second;
        free_.erase(prev);
    }
    if (next != free_.end() && next->first == offset + count) {  // and the one after
        count += next->second;
        free_.erase(next);
    }
    free_.emplace(offset, count);
}

uint64_t RangeAllocator::largestFree() const {
    uint64_t best = 0;
    for (const auto& [offset, count] : free_) best = std::max(best, count);
    return best;
}

}  // namespace vedute::render
