#include "vk/check.hpp"

#include "core/error.hpp"

#include <string>

namespace vedute::vk {

const char* resultName(VkResult r) {
    switch (r) {
#define CASE(x) case x: return #x
        CASE(VK_SUCCESS);
        CASE(VK_NOT_READY);
        CASE(VK_TIMEOUT);
        CASE(VK_INCOMPLETE);
        CASE(VK_ERROR_OUT_OF_HOST_MEMORY);
        CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY);
        CASE(VK_ERROR_INITIALIZATION_FAILED);
        CASE(VK_ERROR_DEVICE_LOST);
        CASE(VK_ERROR_MEMORY_MAP_FAILED);
        CASE(VK_ERROR_LAYER_NOT_PRESENT);
        CASE(VK_ERROR_EXTENSION_NOT_PRESENT);
        CASE(VK_ERROR_FEATURE_NOT_PRESENT);
        CASE(VK_ERROR_INCOMPATIBLE_DRIVER);
        CASE(VK_ERROR_TOO_MANY_OBJECTS);
        CASE(VK_ERROR_FORMAT_NOT_SUPPORTED);
        CASE(VK_ERROR_OUT_OF_DATE_KHR);
        CASE(VK_ERROR_SURFACE_LOST_KHR);
        CASE(VK_SUBOPTIMAL_KHR);
#undef CASE
        default: return "VkResult(unknown)";
    }
}

void throwResult(VkResult r, const char* what) {
    if (r == VK_ERROR_DEVICE_LOST) throwDeviceLost(what);
    int code = r == VK_ERROR_INITIALIZATION_FAILED ? kExitNoDevice : 1;
    throw Error(std::string(what) + " failed: " + resultName(r), code);
}

void throwDeviceLost(const char* what) {
    // Nothing after this can use the device: the run ends here, with a code
    // of its own so that a scheduler can tell it from bad input and retry.
    throw Error(std::string("the Vulkan device was lost (VK_ERROR_DEVICE_LOST in ") + what +
                    "): the driver reset it or it stopped responding; the run stopped and wrote nothing more. "
                    "Look in the system log (dmesg) for the driver's reason, then run again",
                kExitDeviceLost);
}

}  // namespace vedute::vk
