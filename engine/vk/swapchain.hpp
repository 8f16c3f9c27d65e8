// A swapchain on a window's surface (the viewer; headless apps never make
// one): images a frame is blitted into (TRANSFER_DST usage), an sRGB format
// when the surface has one, the present mode asked for or FIFO, and one
// "rendered" semaphore per image (a present waits on its image's). Move-only;
// recreate() builds the next one from the old (resize, VK_ERROR_OUT_OF_DATE_KHR,
// VK_SUBOPTIMAL_KHR). The surface and the window stay the caller's.
#pragma once

#include "vk/handle.hpp"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace vedute::vk {

class Context;

// What the surface offers, chosen (pure functions, tested without a window).
// The mode asked for when offered, else FIFO (always offered); `warning`
// says so in one line.
VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& offered, VkPresentModeKHR wanted,
                                   std::string* warning);
// B8G8R8A8_SRGB or R8G8B8A8_SRGB (sRGB non-linear) when offered, else the first.
VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& offered);
// The surface's current extent when it fixes one, else the framebuffer's
// size clamped to what it allows (HiDPI: the size in pixels, not in screen units).
VkExtent2D chooseExtent(const VkSurfaceCapabilitiesKHR& caps, VkExtent2D framebuffer);
// One more image than the minimum (a frame recorded while one is shown), within the maximum.
uint32_t chooseImageCount(const VkSurfaceCapabilitiesKHR& caps);
const char* presentModeName(VkPresentModeKHR m);  // "fifo", "mailbox", "immediate", "fifo_relaxed"

class Swapchain {
public:
    enum class Status { Ok, Suboptimal, OutOfDate };

    Swapchain() = default;
    // Throws vedute::Error when the surface cannot take blits or the queue
    // cannot present to it; a warning (present-mode fallback) goes to stderr
    // once unless quiet.
    Swapchain(Context& ctx, VkSurfaceKHR surface, VkExtent2D framebuffer, VkPresentModeKHR wanted, bool quiet = false);
    ~Swapchain();
    Swapchain(Swapchain&& o) noexcept;
    Swapchain& operator=(Swapchain&& o) noexcept;
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // A new swapchain for this size built from this one (which it replaces).
    // The caller has waited until no submitted work uses the old images.
    void recreate(VkExtent2D framebuffer);

    // vkAcquireNextImageKHR, signalling `acquired`; OutOfDate: no image was
    // acquired (recreate, then try again).
    Status acquire(VkSemaphore acquired, uint32_t& image);
    // vkQueuePresentKHR of `image` after its rendered() semaphore.
    Status present(uint32_t image);

    VkSwapchainKHR get() const { return swapchain_; }
    VkFormat format() const { return format_.format; }
    VkExtent2D extent() const { return extent_; }
    VkPresentModeKHR presentMode() const { return mode_; }
    const std::vector<VkImage>& images() const { return images_; }
    VkSemaphore rendered(uint32_t image) const { return rendered_[image].get(); }
    uint64_t generation() const { return generation_; }  // 1 for the first, +1 for each recreate()

private:
    void build(VkExtent2D framebuffer, VkSwapchainKHR old);
    void destroy();

    Context* ctx_ = nullptr;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format_{};
    VkExtent2D extent_{};
    VkPresentModeKHR wanted_ = VK_PRESENT_MODE_FIFO_KHR, mode_ = VK_PRESENT_MODE_FIFO_KHR;
    bool quiet_ = false, warned_ = false;
    std::vector<VkImage> images_;
    std::vector<Semaphore> rendered_;
    uint64_t generation_ = 0;
};

}  // namespace vedute::vk
