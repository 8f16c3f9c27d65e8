// The Vulkan instance, the chosen physical device, the logical device and
// its one graphics+compute queue. Headless: no surface is needed.
#pragma once

#include "vk/handle.hpp"
#include "vk/memory_tally.hpp"

#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace vedute::vk {

struct ContextOptions {
    bool validate = false;           // Khronos validation layer + debug messenger
    std::string device;              // "" = best; else an index or a name substring
    std::vector<const char*> instanceExtensions;  // e.g. WSI extensions for a viewer
    std::vector<const char*> deviceExtensions;
    bool quiet = false;              // don't echo validation messages to stderr
    // With validate: also the layer's synchronization validation (hazards
    // between commands are errors). Slower; for tests.
    bool syncValidation = false;
    // Never map device-local buffers, so uploads take the staging path that
    // discrete GPUs need even on unified-memory devices (for tests).
    bool forceStaging = false;
    // Device memory the allocations may take, in bytes (0: what the heaps
    // hold). Smaller budgets make allocations fail early (tests, --device-memory).
    uint64_t memoryBudget = 0;
    // The device reads as lost from this fence wait on (1: the first; 0:
    // never): how tests reach the VK_ERROR_DEVICE_LOST path on a device
    // that never loses itself. Apps: $VEDUTE_SIMULATE_DEVICE_LOST.
    uint32_t loseDeviceAtWait = 0;
};

struct DeviceInfo {
    uint32_t index;
    std::string name;
    VkPhysicalDeviceType type;
    uint32_t apiVersion;
    bool usable;          // Vulkan 1.3 with the features Vedute needs
    std::string whyNot;   // when not usable
};

const char* deviceTypeName(VkPhysicalDeviceType t);

// Optional device features that were available and enabled.
struct EnabledFeatures {
    bool geometryShader = false;
    bool pipelineStatistics = false;
    bool drawIndirectCount = false;
    bool multiDrawIndirect = false;
    bool drawIndirectFirstInstance = false;
    bool fillModeNonSolid = false;
    bool wideLines = false;
    bool samplerAnisotropy = false;
    bool subgroupArithmetic = false;  // in compute shaders (a property, nothing to enable)
};

class Context {
public:
    explicit Context(const ContextOptions& opts = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Every device the loader sees (no logical device is created).
    static std::vector<DeviceInfo> listDevices();

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return props_; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memProps_; }
    const EnabledFeatures& features() const { return features_; }
    std::string deviceName() const { return props_.deviceName; }
    std::string driverName() const { return driverName_; }    // e.g. "llvmpipe"
    std::string driverInfo() const { return driverInfo_; }    // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    // "llvmpipe (LLVM 15.0.6, 256 bits), CPU, Mesa 22.3.6 (LLVM 15.0.6)"
    std::string describe() const;
    bool validationEnabled() const { return validate_; }
    bool forceStaging() const { return forceStaging_; }

    // Memory type with all `required` flags (and `preferred` if possible);
    // throws when none fits.
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred = 0) const;

    // vkAllocateMemory within the budget; out of memory, or over the budget,
    // throws outOfMemory. `what` names the resource in the message.
    VkDeviceMemory allocateMemory(const VkMemoryAllocateInfo& info, const char* what);
    // A one-line error (kExitDeviceMemory): what did not fit, how much it
    // needed and how much was left, and what to do about it.
    [[noreturn]] void outOfMemory(const char* what, uint64_t bytes, uint32_t memoryType) const;

    // Validation messages of ERROR severity seen so far (tests assert 0).
    uint32_t validationErrors() const { return validationErrors_.load(); }
    std::vector<std::string> validationMessages() const;

    // Records a one-shot command buffer, submits it and waits. For uploads
    // and read-backs outside the frame loop, never inside a frame. Safe on
    // any thread (the viewer uploads a scene on its loading thread while the
    // main thread draws): the one-shot pool and the queue are locked.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

    // The queue's work, from any thread: Vulkan wants every use of a queue
    // externally synchronized, so every submit, present and device wait of
    // the engine and the apps goes through these.
    void submit(const VkSubmitInfo2& info, VkFence fence);
    VkResult present(const VkPresentInfoKHR& info);
    void waitIdle() const;

    // vkWaitForFences on one fence: VK_SUCCESS, or VK_TIMEOUT after
    // `timeoutNs`; a lost device (real or simulated) throws the one-line
    // device-lost error.
    VkResult waitForFence(VkFence fence, uint64_t timeoutNs);

    // Device memory allocated through vk::Buffer and vk::Image, in bytes:
    // now, and the most at any time since resetPeakAllocated().
    uint64_t allocatedBytes() const { return memoryTally_.current(); }
    uint64_t peakAllocatedBytes() const { return memoryTally_.peak(); }
    void resetPeakAllocated() { memoryTally_.resetPeak(); }
    MemoryTally& memoryTally() { return memoryTally_; }

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(
        VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
    void createInstance(const ContextOptions& opts);
    void pickDevice(const std::string& want);
    void createDevice(const ContextOptions& opts);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkPhysicalDeviceProperties props_{};
    VkPhysicalDeviceMemoryProperties memProps_{};
    EnabledFeatures features_;
    bool subgroupArithmetic_ = false;
    std::string driverName_, driverInfo_;
    bool validate_ = false;
    bool quiet_ = false;
    bool forceStaging_ = false;
    uint32_t loseDeviceAtWait_ = 0;
    std::atomic<uint32_t> fenceWaits_{0};
    CommandPool oneShotPool_;
    std::mutex oneShotMutex_;        // guards oneShotPool_ (held through a submitAndWait)
    mutable std::mutex queueMutex_;  // guards queue_ (submit, present, device waits)
    std::atomic<uint32_t> validationErrors_{0};
    mutable std::mutex messagesMutex_;
    std::vector<std::string> messages_;
    MemoryTally memoryTally_;
    uint64_t memoryBudget_ = 0;
};

}  // namespace vedute::vk
