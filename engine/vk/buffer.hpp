// A VkBuffer with its own single memory allocation. Host-visible buffers
// stay mapped for their lifetime.
#pragma once

#include "vk/handle.hpp"
#include "vk/memory_tally.hpp"

#include <cstddef>
#include <string>

namespace vedute::vk {

class Context;

enum class MemoryUse {
    DeviceLocal,  // GPU-only data; filled through uploadBuffer()
    Upload,       // host writes, GPU reads (staging, per-frame uniforms)
    Readback,     // GPU writes, host reads (cached if possible)
};

class Buffer {
public:
    Buffer() = default;
    Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use, const char* what);

    VkBuffer get() const { return buffer_.get(); }
    VkDeviceSize size() const { return size_; }
    // GPU address (buffers created with VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT).
    VkDeviceAddress address() const { return address_; }
    // Non-null when the memory is host-visible (always for Upload/Readback;
    // also for DeviceLocal on unified-memory devices such as lavapipe).
    void* mapped() const { return mapped_; }
    // Makes host writes visible / device writes readable on non-coherent memory.
    void flush() const;
    void invalidate() const;
    explicit operator bool() const { return bool(buffer_); }

private:
    RawBuffer buffer_;
    Memory memory_;
    VkDevice device_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    VkDeviceAddress address_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
    TalliedAllocation tally_;  // counted in the Context's allocatedBytes()
};

// Copies `size` bytes into dst at `offset`: directly when dst is mapped,
// otherwise through a staging buffer and a one-shot copy, in chunks so a
// huge upload never needs a huge staging allocation.
void uploadBuffer(Context& ctx, Buffer& dst, const void* data, VkDeviceSize size, VkDeviceSize offset = 0);

}  // namespace vedute::vk
