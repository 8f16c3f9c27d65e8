// Shows rendered frames in the window: each frame's colour (the offscreen
// target the renderer drew, read back as for a capture) blitted to the next
// swapchain image and presented. Two frames in flight, each with its command
// buffer, fence and "acquired" semaphore; each swapchain image has its
// "rendered" semaphore (vk::Swapchain). Resizes and out-of-date or
// suboptimal swapchains recreate the swapchain.
#pragma once

#include "render/offscreen_target.hpp"
#include "vk/handle.hpp"
#include "vk/swapchain.hpp"

#include <array>

namespace vedute::view {

class Presenter {
public:
    Presenter(vk::Context& ctx, VkSurfaceKHR surface, VkExtent2D framebuffer, VkPresentModeKHR mode, bool quiet);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // Presents the target's last frame, submitted after it on the same
    // queue. Returns false when the swapchain was out of date (recreated;
    // the frame is not shown).
    bool present(const render::OffscreenTarget& target);
    // Recreates the swapchain when the framebuffer's size is not its size,
    // or the last acquire or present said it should be. True when it did.
    bool fit(VkExtent2D framebuffer);

    const vk::Swapchain& swapchain() const { return swapchain_; }
    uint64_t recreations() const { return swapchain_.generation() - 1; }

private:
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        vk::Fence fence;
        vk::Semaphore acquired;
    };
    void record(const Slot& s, const render::OffscreenTarget& target, uint32_t image) const;
    void submit(const Slot& s, uint32_t image) const;

    vk::Context& ctx_;
    vk::Swapchain swapchain_;
    vk::CommandPool pool_;
    std::array<Slot, 2> slots_;
    uint64_t frame_ = 0;
    bool stale_ = false;  // acquire or present asked for a new swapchain
    VkExtent2D lastFramebuffer_{};
};

}  // namespace vedute::view
