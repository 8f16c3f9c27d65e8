// What the viewer's swapchain picks from what a surface offers (no window
// needed): the present mode asked for or FIFO with a warning, an sRGB
// format, the framebuffer's size in pixels within the surface's limits.
#include "vk/swapchain.hpp"

#include <gtest/gtest.h>

using namespace vedute;

namespace {

TEST(SwapchainChoices, PresentModeFallsBackToFifoWithAWarning) {
    std::string warning;
    const std::vector<VkPresentModeKHR> offered = {VK_PRESENT_MODE_FIFO_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR};
    EXPECT_EQ(vk::choosePresentMode(offered, VK_PRESENT_MODE_IMMEDIATE_KHR, &warning), VK_PRESENT_MODE_IMMEDIATE_KHR);
    EXPECT_TRUE(warning.empty());
    EXPECT_EQ(vk::choosePresentMode(offered, VK_PRESENT_MODE_MAILBOX_KHR, &warning), VK_PRESENT_MODE_FIFO_KHR);
    EXPECT_EQ(warning, "present mode mailbox is not offered by this surface; using fifo");
}

TEST(SwapchainChoices, PrefersAnSrgbFormat) {
    const std::vector<VkSurfaceFormatKHR> offered = {{VK_FORMAT_B8G8R8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR},
                                                     {VK_FORMAT_B8G8R8A8_SRGB, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR}};
    EXPECT_EQ(vk::chooseSurfaceFormat(offered).format, VK_FORMAT_B8G8R8A8_SRGB);
    EXPECT_EQ(vk::chooseSurfaceFormat({offered[0]}).format, VK_FORMAT_B8G8R8A8_UNORM);  // none: the first
}

TEST(SwapchainChoices, ExtentIsTheSurfacesOrTheFramebufferClamped) {
    VkSurfaceCapabilitiesKHR caps{};
    caps.minImageExtent = {1, 1};
    caps.maxImageExtent = {4096, 4096};
    caps.currentExtent = {800, 600};
    EXPECT_EQ(vk::chooseExtent(caps, {1600, 1200}).width, 800u);  // the surface fixes it
    caps.currentExtent = {0xFFFFFFFFu, 0xFFFFFFFFu};              // the surface follows the swapchain
    const VkExtent2D hidpi = vk::chooseExtent(caps, {2560, 1440});
    EXPECT_EQ(hidpi.width, 2560u);
    EXPECT_EQ(hidpi.height, 1440u);
    EXPECT_EQ(vk::chooseExtent(caps, {9000, 10}).width, 4096u);
}

TEST(SwapchainChoices, OneImageMoreThanTheMinimumWithinTheMaximum) {
    VkSurfaceCapabilitiesKHR caps{};
    caps.minImageCount = 2;
    caps.maxImageCount = 0;  // no maximum
    EXPECT_EQ(vk::chooseImageCount(caps), 3u);
    caps.maxImageCount = 2;
    EXPECT_EQ(vk::chooseImageCount(caps), 2u);
}

}  // namespace
