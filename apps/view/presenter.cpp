#include "presenter.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"

namespace vedute::view {

Presenter::Presenter(vk::Context& ctx, VkSurfaceKHR surface, VkExtent2D framebuffer, VkPresentModeKHR mode, bool quiet)
    : ctx_(ctx), swapchain_(ctx, surface, framebuffer, mode, quiet), lastFramebuffer_(framebuffer) {
    VkDevice dev = ctx.device();
    VkCommandPoolCreateInfo cci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    cci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    cci.queueFamilyIndex = ctx.queueFamily();
    VkCommandPool cp;
    vk::check(vkCreateCommandPool(dev, &cci, nullptr, &cp), "vkCreateCommandPool");
    pool_ = vk::CommandPool(dev, cp);
    for (Slot& s : slots_) {
        VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cai.commandPool = cp;
        cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cai.commandBufferCount = 1;
        vk::check(vkAllocateCommandBuffers(dev, &cai, &s.cmd), "vkAllocateCommandBuffers");
        VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence f;
        vk::check(vkCreateFence(dev, &fci, nullptr, &f), "vkCreateFence");
        s.fence = vk::Fence(dev, f);
        VkSemaphoreCreateInfo sci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore sem;
        vk::check(vkCreateSemaphore(dev, &sci, nullptr, &sem), "vkCreateSemaphore");
        s.acquired = vk::Semaphore(dev, sem);
    }
}

Presenter::~Presenter() { ctx_.waitIdle(); }

bool Presenter::fit(VkExtent2D framebuffer) {
    lastFramebuffer_ = framebuffer;
    const VkExtent2D e = swapchain_.extent();
    if (!stale_ && e.width == framebuffer.width && e.height == framebuffer.height) return false;
    ctx_.waitIdle();  // no frame still uses the old images
    swapchain_.recreate(framebuffer);
    stale_ = false;
    return true;
}

bool Presenter::present(const render::OffscreenTarget& target) {
    const Slot& s = slots_[frame_ % slots_.size()];
    VkFence fence = s.fence.get();
    if (ctx_.waitForFence(fence, 60ull * 1000 * 1000 * 1000) == VK_TIMEOUT)
        throw Error("the Vulkan device did not present a frame within 60 s", kExitDeviceLost);
    uint32_t image = 0;
    const vk::Swapchain::Status acquired = swapchain_.acquire(s.acquired.get(), image);
    if (acquired == vk::Swapchain::Status::OutOfDate) {
        stale_ = true;
        fit(lastFramebuffer_);
        return false;
    }
    vk::check(vkResetFences(ctx_.device(), 1, &fence), "vkResetFences");
    record(s, target, image);
    submit(s, image);
    ++frame_;
    const vk::Swapchain::Status presented = swapchain_.present(image);
    stale_ = stale_ || acquired == vk::Swapchain::Status::Suboptimal || presented != vk::Swapchain::Status::Ok;
    return true;
}

void Presenter::record(const Slot& s, const render::OffscreenTarget& target, uint32_t image) const {
    vk::check(vkResetCommandBuffer(s.cmd, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vk::check(vkBeginCommandBuffer(s.cmd, &bi), "vkBeginCommandBuffer");
    VkImage dst = swapchain_.images()[image];
    // After the acquire semaphore's wait (at the blit stage): the image's old
    // contents are not needed.
    vk::imageBarrier(s.cmd, dst, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, 0,
                     VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkExtent2D e = swapchain_.extent();
    target.blitColorTo(s.cmd, dst, e.width, e.height);
    vk::imageBarrier(s.cmd, dst, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_NONE, 0);
    vk::check(vkEndCommandBuffer(s.cmd), "vkEndCommandBuffer");
}

void Presenter::submit(const Slot& s, uint32_t image) const {
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = s.acquired.get();
    wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = swapchain_.rendered(image);
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = s.cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.waitSemaphoreInfoCount = 1;
    si.pWaitSemaphoreInfos = &wait;
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    si.signalSemaphoreInfoCount = 1;
    si.pSignalSemaphoreInfos = &signal;
    ctx_.submit(si, s.fence.get());
}

}  // namespace vedute::view
