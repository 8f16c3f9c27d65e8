// Buffer uploads: the direct (mapped) path and the staging path that
// discrete GPUs take, checked by reading the buffer back.
#include "test_support.hpp"

#include "core/error.hpp"
#include "vk/buffer.hpp"

#include <numeric>
#include <vector>

using namespace vedute;

namespace {

std::vector<uint32_t> readBack(vk::Context& ctx, const vk::Buffer& src) {
    vk::Buffer rb(ctx, src.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "test read-back");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, src.size()};
        vkCmdCopyBuffer(cmd, src.get(), rb.get(), 1, &region);
    });
    rb.invalidate();
    const auto* p = static_cast<const uint32_t*>(rb.mapped());
    return std::vector<uint32_t>(p, p + src.size() / 4);
}

void roundTrip(vk::Context& ctx, bool expectMapped) {
    std::vector<uint32_t> data(100000);
    std::iota(data.begin(), data.end(), 7u);
    vk::Buffer buf(ctx, data.size() * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   vk::MemoryUse::DeviceLocal, "test buffer");
    EXPECT_EQ(buf.mapped() != nullptr, expectMapped);
    vk::uploadBuffer(ctx, buf, data.data(), 40000 * 4);                                // first part
    vk::uploadBuffer(ctx, buf, data.data() + 40000, (data.size() - 40000) * 4, 40000 * 4);  // at an offset
    EXPECT_EQ(readBack(ctx, buf), data);
    EXPECT_THROW(vk::uploadBuffer(ctx, buf, data.data(), 8, buf.size() - 4), Error);  // past the end
}

class Upload : public test::GpuTest {};

TEST_F(Upload, StagingPathCopiesExactly) {
    vk::ContextOptions o;
    o.validate = true;
    o.forceStaging = true;
    vk::Context ctx(o);
    roundTrip(ctx, false);
    EXPECT_EQ(ctx.validationErrors(), 0u);
}

TEST_F(Upload, DirectPathOnUnifiedMemory) {
    vk::Context& ctx = test::gpu();
    bool unified = false;
    const auto& mp = ctx.memoryProperties();
    for (uint32_t i = 0; i < mp.memoryTypeCount; ++i) {
        auto f = mp.memoryTypes[i].propertyFlags;
        unified |= (f & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) && (f & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    }
    if (!unified) GTEST_SKIP() << "device has no host-visible device-local memory";
    roundTrip(ctx, ctx.properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
}

}  // namespace
