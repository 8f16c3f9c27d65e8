// What a model's file says of each object, as key/value text, for the
// viewer's selection window: CityJSON attributes, glTF feature properties
// and extras, OSM tags. A model may have a million objects, so the text is
// stored compactly: each distinct key and each distinct value once
// (interned: most values repeat, "Building", "bestaand", "yes"), all text
// in two string pools, 8 bytes an entry (key and value index) and 8 bytes
// an object (where its entries start).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace vedute::models {

class ObjectAttributes {
public:
    // Values longer than this are cut (and end in "...").
    static constexpr size_t kMaxValueBytes = 4096;

    struct Entry {
        std::string_view key, value;
    };

    // Starts the entries of the next object; objects are added in order.
    void beginObject();
    // An entry of the object begun last (one is begun when none is).
    void add(std::string_view key, std::string_view value);
    // Objects begun so far.
    size_t objects() const { return objectStart_.empty() ? 0 : objectStart_.size() - 1; }
    // Entries of `object` in the order they were added; none when out of range.
    std::vector<Entry> of(size_t object) const;
    // The value of `key` of `object`; empty when it has none.
    std::string_view find(size_t object, std::string_view key) const;
    // Heap bytes held (capacity, not size: what the process pays).
    size_t bytes() const;
    // Done adding: frees the look-up tables of interning and the vectors'
    // slack. Entries added later are kept too, their values no longer shared
    // with earlier ones.
    void shrink();

private:
    // Text interned: each distinct string once in one pool.
    struct Pool {
        std::string text;
        std::vector<uint64_t> end;  // end of string k in text
        std::unordered_multimap<uint64_t, uint32_t> lookup;  // hash -> string (while adding)
        uint32_t intern(std::string_view s);
        std::string_view get(uint32_t k) const;
        size_t bytes() const;
        void shrink();
    };
    struct Item {
        uint32_t key, value;
    };
    Pool keys_, values_;
    std::vector<Item> entries_;
    std::vector<uint64_t> objectStart_;  // per object: its first entry; one past the last at the end
};

}  // namespace vedute::models
