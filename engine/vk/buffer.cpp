#include "vk/buffer.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <cstring>

namespace vedute::vk {

Buffer::Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use, const char* what)
    : device_(ctx.device()), size_(size) {
    if (size == 0) throw Error(std::string(what) + ": cannot create an empty buffer");
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = size;
    bci.usage = usage;
    bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer b;
    check(vkCreateBuffer(device_, &bci, nullptr, &b), "vkCreateBuffer");
    buffer_ = RawBuffer(device_, b);

    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, b, &req);
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (use) {
        case MemoryUse::DeviceLocal:
            // Unified-memory devices offer device-local + host-visible: map it
            // and skip staging.
            required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            break;
        case MemoryUse::Upload:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            break;
        case MemoryUse::Readback:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    uint32_t type;
    try {
        type = ctx.memoryType(req.memoryTypeBits, required, preferred);
    } catch (const Error&) {
        type = ctx.memoryType(req.memoryTypeBits, 0, 0);  // any memory will do for device-local
    }
    if (use == MemoryUse::DeviceLocal) {
        // On discrete GPUs a small host-visible device-local heap (BAR) exists;
        // don't spend it on big static buffers: prefer plain device-local there.
        const auto& mp = ctx.memoryProperties();
        uint32_t heap = mp.memoryTypes[type].heapIndex;
        if ((mp.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) &&
            mp.memoryHeaps[heap].size < (VkDeviceSize(1) << 30) && ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
            type = ctx.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        }
    }
    VkMemoryAllocateFlagsInfo flagsInfo{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flagsInfo.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    const bool wantAddress = (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) != 0;
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, wantAddress ? &flagsInfo : nullptr};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = type;
    VkDeviceMemory m = ctx.allocateMemory(ai, what);
    memory_ = Memory(device_, m);
    tally_ = TalliedAllocation(ctx.memoryTally(), req.size);
    // lavapipe allocates lazily: a buffer too large for the device fails here.
    const VkResult bound = vkBindBufferMemory(device_, b, m, 0);
    if (bound == VK_ERROR_OUT_OF_DEVICE_MEMORY || bound == VK_ERROR_OUT_OF_HOST_MEMORY) {
        tally_ = {};  // it did not fit: not counted as used
        ctx.outOfMemory(what, req.size, type);
    }
    check(bound, "vkBindBufferMemory");
    if (wantAddress) {
        VkBufferDeviceAddressInfo info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
        info.buffer = b;
        address_ = vkGetBufferDeviceAddress(device_, &info);
    }

    VkMemoryPropertyFlags flags = ctx.memoryProperties().memoryTypes[type].propertyFlags;
    coherent_ = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    bool mapIt = (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) && !(use == MemoryUse::DeviceLocal && ctx.forceStaging());
    if (mapIt)
        check(vkMapMemory(device_, m, 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory");
}

void Buffer::flush() const {
    if (!mapped_ || coherent_) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_.get(), 0, VK_WHOLE_SIZE};
    vkFlushMappedMemoryRanges(device_, 1, &range);
}

void Buffer::invalidate() const {
    if (!mapped_ || coherent_) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_.get(), 0, VK_WHOLE_SIZE};
    vkInvalidateMappedMemoryRanges(device_, 1, &range);
}

void uploadGenerated(Context& ctx, Buffer& dst, size_t count, size_t elemSize, ElementFill fill, const void* user,
                     VkDeviceSize offset) {
    const VkDeviceSize size = VkDeviceSize(count) * elemSize;
    if (size == 0) return;
    if (offset + size > dst.size()) throw Error("uploadBuffer: write past the end of the buffer");
    if (dst.mapped()) {
        fill(user, 0, count, static_cast<char*>(dst.mapped()) + offset);
        dst.flush();
        return;
    }
    // Whole elements per chunk, about 64 MiB each.
    const size_t perChunk = std::max<size_t>(1, (size_t(64) << 20) / elemSize);
    Buffer staging(ctx, VkDeviceSize(std::min(count, perChunk)) * elemSize, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   MemoryUse::Upload, "staging buffer");
    for (size_t first = 0; first < count; first += perChunk) {
        const size_t n = std::min(perChunk, count - first);
        fill(user, first, n, staging.mapped());
        staging.flush();
        ctx.submitAndWait([&](VkCommandBuffer cmd) {
            VkBufferCopy region{0, offset + VkDeviceSize(first) * elemSize, VkDeviceSize(n) * elemSize};
            vkCmdCopyBuffer(cmd, staging.get(), dst.get(), 1, &region);
        });
    }
}

void uploadBuffer(Context& ctx, Buffer& dst, const void* data, VkDeviceSize size, VkDeviceSize offset) {
    uploadGenerated(ctx, dst, size_t(size), 1, [&](size_t first, size_t n, void* out) {
        std::memcpy(out, static_cast<const char*>(data) + first, n);
    }, offset);
}

}  // namespace vedute::vk
