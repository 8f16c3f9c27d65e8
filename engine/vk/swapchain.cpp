#include "vk/swapchain.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace vedute::vk {

const char* presentModeName(VkPresentModeKHR m) {
    switch (m) {
        case VK_PRESENT_MODE_FIFO_KHR: return "fifo";
        case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
        case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
        case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "fifo_relaxed";
        default: return "other";
    }
}

VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& offered, VkPresentModeKHR wanted,
                                   std::string* warning) {
    if (std::find(offered.begin(), offered.end(), wanted) != offered.end()) return wanted;
    if (warning)
        *warning = std::string("present mode ") + presentModeName(wanted) +
                   " is not offered by this surface; using fifo";
    return VK_PRESENT_MODE_FIFO_KHR;
}

VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& offered) {
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
        for (const auto& f : offered)
            if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    if (offered.empty()) throw Error("swapchain: the surface offers no formats");
    return offered.front();
}

VkExtent2D chooseExtent(const VkSurfaceCapabilitiesKHR& caps, VkExtent2D framebuffer) {
    if (caps.currentExtent.width != 0xFFFFFFFFu) return caps.currentExtent;
    return {std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width),
            std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
}

uint32_t chooseImageCount(const VkSurfaceCapabilitiesKHR& caps) {
    uint32_t n = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) n = std::min(n, caps.maxImageCount);
    return n;
}

Swapchain::Swapchain(Context& ctx, VkSurfaceKHR surface, VkExtent2D framebuffer, VkPresentModeKHR wanted, bool quiet)
    : ctx_(&ctx), surface_(surface), wanted_(wanted), quiet_(quiet) {
    VkBool32 supported = VK_FALSE;
    check(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice(), ctx.queueFamily(), surface, &supported),
          "vkGetPhysicalDeviceSurfaceSupportKHR");
    if (!supported) throw Error("swapchain: the device's queue cannot present to this window", kExitNoDevice);
    build(framebuffer, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() { destroy(); }

Swapchain::Swapchain(Swapchain&& o) noexcept { *this = std::move(o); }

Swapchain& Swapchain::operator=(Swapchain&& o) noexcept {
    if (this != &o) {
        destroy();
        ctx_ = o.ctx_;
        surface_ = o.surface_;
        swapchain_ = std::exchange(o.swapchain_, VK_NULL_HANDLE);
        format_ = o.format_;
        extent_ = o.extent_;
        wanted_ = o.wanted_;
        mode_ = o.mode_;
        quiet_ = o.quiet_;
        warned_ = o.warned_;
        images_ = std::move(o.images_);
        rendered_ = std::move(o.rendered_);
        generation_ = o.generation_;
    }
    return *this;
}

void Swapchain::destroy() {
    rendered_.clear();
    images_.clear();
    if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(ctx_->device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

void Swapchain::recreate(VkExtent2D framebuffer) {
    VkSwapchainKHR old = swapchain_;
    rendered_.clear();
    images_.clear();
    build(framebuffer, old);
    vkDestroySwapchainKHR(ctx_->device(), old, nullptr);
}

namespace {

template <class T, class F>
std::vector<T> enumerate(F&& get, const char* what) {
    uint32_t n = 0;
    check(get(&n, nullptr), what);
    std::vector<T> v(n);
    check(get(&n, v.data()), what);
    v.resize(n);
    return v;
}

VkCompositeAlphaFlagBitsKHR chooseAlpha(VkCompositeAlphaFlagsKHR supported) {
    for (auto a : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                   VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (supported & a) return a;
    return VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
}

}  // namespace

void Swapchain::build(VkExtent2D framebuffer, VkSwapchainKHR old) {
    VkPhysicalDevice pd = ctx_->physicalDevice();
    VkDevice dev = ctx_->device();
    VkSurfaceCapabilitiesKHR caps;
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface_, &caps), "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw Error("swapchain: the surface's images cannot be blitted into (no TRANSFER_DST usage)");
    format_ = chooseSurfaceFormat(enumerate<VkSurfaceFormatKHR>(
        [&](uint32_t* n, VkSurfaceFormatKHR* f) { return vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface_, n, f); },
        "vkGetPhysicalDeviceSurfaceFormatsKHR"));
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(pd, format_.format, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
        throw Error("swapchain: the surface's format cannot be blitted into");
    std::string warning;
    mode_ = choosePresentMode(
        enumerate<VkPresentModeKHR>(
            [&](uint32_t* n, VkPresentModeKHR* m) { return vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface_, n, m); },
            "vkGetPhysicalDeviceSurfacePresentModesKHR"),
        wanted_, &warning);
    if (!warning.empty() && !quiet_ && !warned_) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    warned_ = warned_ || !warning.empty();
    extent_ = chooseExtent(caps, framebuffer);
    if (extent_.width == 0 || extent_.height == 0) throw Error("swapchain: the window has no pixels (minimised)");

    VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    ci.surface = surface_;
    ci.minImageCount = chooseImageCount(caps);
    ci.imageFormat = format_.format;
    ci.imageColorSpace = format_.colorSpace;
    ci.imageExtent = extent_;
    ci.imageArrayLayers = 1;
    ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.preTransform = caps.currentTransform;
    ci.compositeAlpha = chooseAlpha(caps.supportedCompositeAlpha);
    ci.presentMode = mode_;
    ci.clipped = VK_TRUE;
    ci.oldSwapchain = old;
    check(vkCreateSwapchainKHR(dev, &ci, nullptr, &swapchain_), "vkCreateSwapchainKHR");
    images_ = enumerate<VkImage>(
        [&](uint32_t* n, VkImage* i) { return vkGetSwapchainImagesKHR(dev, swapchain_, n, i); },
        "vkGetSwapchainImagesKHR");
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (size_t i = 0; i < images_.size(); ++i) {
        VkSemaphore s;
        check(vkCreateSemaphore(dev, &si, nullptr, &s), "vkCreateSemaphore");
        rendered_.emplace_back(dev, s);
    }
    ++generation_;
}

Swapchain::Status Swapchain::acquire(VkSemaphore acquired, uint32_t& image) {
    const VkResult r = vkAcquireNextImageKHR(ctx_->device(), swapchain_, UINT64_MAX, acquired, VK_NULL_HANDLE, &image);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) return Status::OutOfDate;
    if (r == VK_SUBOPTIMAL_KHR) return Status::Suboptimal;
    check(r, "vkAcquireNextImageKHR");
    return Status::Ok;
}

Swapchain::Status Swapchain::present(uint32_t image) {
    VkSemaphore wait = rendered_[image].get();
    VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    pi.waitSemaphoreCount = 1;
    pi.pWaitSemaphores = &wait;
    pi.swapchainCount = 1;
    pi.pSwapchains = &swapchain_;
    pi.pImageIndices = &image;
    const VkResult r = ctx_->present(pi);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) return Status::OutOfDate;
    if (r == VK_SUBOPTIMAL_KHR) return Status::Suboptimal;
    check(r, "vkQueuePresentKHR");
    return Status::Ok;
}

}  // namespace vedute::vk
