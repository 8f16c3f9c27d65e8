// Device selection and the validation plumbing.
#include "test_support.hpp"

#include "core/error.hpp"

#include <cstdlib>

using namespace vedute;

namespace {

TEST(Context, ListsAtLeastOneUsableDevice) {
    auto devs = vk::Context::listDevices();
    ASSERT_FALSE(devs.empty());
    bool usable = false;
    for (const auto& d : devs) usable |= d.usable;
    EXPECT_TRUE(usable);
}

TEST(Context, SharedTestContextHasValidationAndTimestamps) {
    vk::Context& ctx = test::gpu();
    EXPECT_TRUE(ctx.validationEnabled());
    EXPECT_FALSE(ctx.deviceName().empty());
    EXPECT_GE(ctx.properties().apiVersion, VK_API_VERSION_1_3);
}

TEST(Context, DeviceByIndexAndByNameSubstring) {
    auto devs = vk::Context::listDevices();
    ASSERT_FALSE(devs.empty());
    vk::ContextOptions o;
    o.device = "0";
    vk::Context byIndex(o);
    EXPECT_EQ(byIndex.deviceName(), devs[0].name);
    o.device = devs[0].name.substr(0, 4);
    vk::Context byName(o);
    EXPECT_EQ(byName.deviceName(), devs[0].name);
}

TEST(Context, UnknownDeviceIsANoDeviceError) {
    vk::ContextOptions o;
    o.device = "no-such-gpu-xyz";
    try {
        vk::Context ctx(o);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.exitCode(), kExitNoDevice);
        EXPECT_NE(std::string(e.what()).find("no such Vulkan device"), std::string::npos) << e.what();
    }
    o.device = "999";
    EXPECT_THROW(vk::Context ctx(o), Error);
}

TEST(Context, VeduteDeviceEnvironmentVariableIsHonoured) {
    ::setenv("VEDUTE_DEVICE", "no-such-gpu-xyz", 1);
    EXPECT_THROW(vk::Context ctx{vk::ContextOptions{}}, Error);
    ::unsetenv("VEDUTE_DEVICE");
    EXPECT_NO_THROW(vk::Context ctx{vk::ContextOptions{}});
}

// The validation messenger really reports: an invalid call is counted.
TEST(Context, ValidationErrorsAreCounted) {
    vk::ContextOptions o;
    o.validate = true;
    o.quiet = true;
    vk::Context ctx(o);
    ASSERT_EQ(ctx.validationErrors(), 0u);
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = 0;  // invalid: size must be > 0
    bci.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer b = VK_NULL_HANDLE;
    VkResult r = vkCreateBuffer(ctx.device(), &bci, nullptr, &b);
    if (r == VK_SUCCESS && b) vkDestroyBuffer(ctx.device(), b, nullptr);
    EXPECT_GT(ctx.validationErrors(), 0u);
}

}  // namespace
