// VkResult checking: failures become vedute::Error with the call and result name.
#pragma once

#include <vulkan/vulkan.h>

namespace vedute::vk {

const char* resultName(VkResult r);
[[noreturn]] void throwResult(VkResult r, const char* what);
// The one-line error of a lost device (kExitDeviceLost); `what` is the call.
[[noreturn]] void throwDeviceLost(const char* what);

inline void check(VkResult r, const char* what) {
    if (r != VK_SUCCESS) throwResult(r, what);
}

}  // namespace vedute::vk
