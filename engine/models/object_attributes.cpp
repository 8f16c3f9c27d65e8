#include "models/object_attributes.hpp"

#include <functional>
#include <string>

namespace vedute::models {

uint32_t ObjectAttributes::Pool::intern(std::string_view s) {
    const uint64_t h = std::hash<std::string_view>{}(s);
    auto [first, last] = lookup.equal_range(h);
    for (auto it = first; it != last; ++it)
        if (get(it->second) == s) return it->second;
    const auto k = static_cast<uint32_t>(end.size());
    text.append(s);
    end.push_back(text.size());
    lookup.emplace(h, k);
    return k;
}

std::string_view ObjectAttributes::Pool::get(uint32_t k) const {
    const uint64_t start = k == 0 ? 0 : end[k - 1];
    return std::string_view(text).substr(start, end[k] - start);
}

size_t ObjectAttributes::Pool::bytes() const {
    // A multimap node: the pair, the next pointer and the cached hash; one bucket pointer each.
    const size_t node = sizeof(std::pair<const uint64_t, uint32_t>) + 2 * sizeof(void*);
    return text.capacity() + end.capacity() * sizeof(uint64_t) + lookup.size() * node +
           lookup.bucket_count() * sizeof(void*);
}

void ObjectAttributes::Pool::shrink() {
    lookup = {};
    text.shrink_to_fit();
    end.shrink_to_fit();
}

void ObjectAttributes::beginObject() {
    if (objectStart_.empty()) objectStart_.push_back(0);
    objectStart_.push_back(entries_.size());
}

void ObjectAttributes::add(std::string_view key, std::string_view value) {
    if (objectStart_.empty()) beginObject();
    std::string cut;
    if (value.size() > kMaxValueBytes) {
        size_t n = kMaxValueBytes;
        while (n > 0 && (static_cast<unsigned char>(value[n]) & 0xC0) == 0x80) --n;  // not inside a UTF-8 character
        cut = std::string(value.substr(0, n)) + "...";
        value = cut;
    }
    entries_.push_back({keys_.intern(key), values_.intern(value)});
    objectStart_.back() = entries_.size();
}

std::vector<ObjectAttributes::Entry> ObjectAttributes::of(size_t object) const {
    std::vector<Entry> out;
    if (object >= objects()) return out;
    for (uint64_t e = objectStart_[object]; e < objectStart_[object + 1]; ++e)
        out.push_back({keys_.get(entries_[e].key), values_.get(entries_[e].value)});
    return out;
}

std::string_view ObjectAttributes::find(size_t object, std::string_view key) const {
    for (const Entry& e : of(object))
        if (e.key == key) return e.value;
    return {};
}

size_t ObjectAttributes::bytes() const {
    return keys_.bytes() + values_.bytes() + entries_.capacity() * sizeof(Item) +
           objectStart_.capacity() * sizeof(uint64_t);
}

void ObjectAttributes::shrink() {
    keys_.shrink();
    values_.shrink();
    entries_.shrink_to_fit();
    objectStart_.shrink_to_fit();
}

}  // namespace vedute::models
