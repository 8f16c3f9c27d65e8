// Per-frame deferred deletion: resources the GPU may still read are handed
// here with the frame number that last used them, and destroyed once that
// frame's fence has signalled.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>

namespace vedute::vk {

class DeletionQueue {
public:
    DeletionQueue() = default;
    ~DeletionQueue() { flush(); }
    DeletionQueue(const DeletionQueue&) = delete;
    DeletionQueue& operator=(const DeletionQueue&) = delete;

    // Destroy `fn` once frame `lastUse` is complete.
    void push(uint64_t lastUse, std::function<void()> fn) { items_.push_back({lastUse, std::move(fn)}); }
    // Takes ownership of an object the GPU may still use until frame
    // `lastUse`, and destroys it then.
    // A shared object: this queue's reference goes then (others may keep it longer).
    template <class T>
    void retire(uint64_t lastUse, std::shared_ptr<T> object) {
        if (object) push(lastUse, [owned = std::move(object)]() mutable { owned.reset(); });
    }
    template <class T>
    void retire(uint64_t lastUse, std::unique_ptr<T> object) {
        retire(lastUse, std::shared_ptr<T>(std::move(object)));  // std::function needs a copyable closure
    }
    // Runs every deleter whose frame is <= completedFrame, oldest first.
    void collect(uint64_t completedFrame) {
        while (!items_.empty() && items_.front().frame <= completedFrame) {
            auto fn = std::move(items_.front().fn);
            items_.pop_front();
            fn();
        }
    }
    // Runs all (after vkDeviceWaitIdle).
    void flush() {
        while (!items_.empty()) {
            auto fn = std::move(items_.front().fn);
            items_.pop_front();
            fn();
        }
    }
    size_t pending() const { return items_.size(); }

private:
    struct Item {
        uint64_t frame;
        std::function<void()> fn;
    };
    std::deque<Item> items_;
};

}  // namespace vedute::vk
