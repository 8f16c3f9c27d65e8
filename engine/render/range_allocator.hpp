// Ranges of one fixed-size pool (a streamed scene's vertex, index, edge and
// record buffers, issue 15): first fit over a free list kept sorted by
// offset, neighbours merged when freed, so tiles of any size come and go
// in one allocation per buffer.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

namespace vedute::render {

class RangeAllocator {
public:
    explicit RangeAllocator(uint64_t capacity = 0);

    // The lowest free offset with `count` units after it; nullopt when no
    // free range is that long (count 0 always succeeds, at offset 0, and
    // holds nothing).
    std::optional<uint64_t> allocate(uint64_t count);
    // Gives back a range allocate() returned. Throws vedute::Error for a
    // range that is not wholly in use (a double free, an overlap).
    void release(uint64_t offset, uint64_t count);

    uint64_t capacity() const { return capacity_; }
    uint64_t used() const { return used_; }
    uint64_t largestFree() const;  // the longest allocate() would now succeed with
    size_t freeRanges() const { return free_.size(); }

private:
    std::map<uint64_t, uint64_t> free_;  // offset -> count, disjoint, never adjacent
    uint64_t capacity_ = 0, used_ = 0;
};

}  // namespace vedute::render
