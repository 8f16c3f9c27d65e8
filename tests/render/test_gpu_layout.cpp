// The structs of shared_types.h have one layout on both sides: a compute
// shader (layout_probe.comp) reads each struct as the passes do (std140
// per-frame blocks; std430 storage buffers and push constants) and writes every
// member back in declaration order; the words must equal the C++ struct's,
// one for one. A member that C++ and GLSL place differently shows here, not
// as silently wrong culling or shading.
#include "test_support.hpp"

#include "shared_types.h"
#include "vk/buffer.hpp"
#include "vk/descriptors.hpp"
#include "vk/image.hpp"
#include "vk/pipeline.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace vedute;

constexpr uint32_t kStride = 512;      // LAYOUT_PROBE_STRIDE in layout_probe.comp
constexpr uint32_t kMaxStructs = 9;    // Probe::count in layout_probe.comp
constexpr uint32_t kUniformBlocks = 3;  // bindings 0-2; then storage buffers; the output last

// Distinct words, each a normal float (1 <= x < 2) so no float path can
// flush or canonicalize it: word i of struct s.
uint32_t pattern(uint32_t s, uint32_t i) { return 0x3f800000u + (s << 16) + i + 1; }

// One struct the probe reads: its C++ words and the buffer it reads them from.
struct Input {
    const char* name;
    std::vector<uint32_t> words;
    vk::Buffer buffer;
};

// A struct whose every word (every member, every padding slot) is distinct,
// alone in a std140 block (first kUniformBlocks inputs) or as element 1 of a
// zeroed storage buffer of four (so a wrong array stride shows too, inside
// the buffer).
// block: a std140 block although s >= kUniformBlocks (a per-frame block added later).
template <class T>
Input input(vk::Context& ctx, const char* name, uint32_t s, bool block = false) {
    static_assert(sizeof(T) % 4 == 0 && sizeof(T) / 4 <= kStride);
    Input in{name, std::vector<uint32_t>(sizeof(T) / 4), {}};
    for (uint32_t i = 0; i < in.words.size(); ++i) in.words[i] = pattern(s, i);
    T t;
    std::memcpy(&t, in.words.data(), sizeof(T));
    const bool uniform = s < kUniformBlocks || block;
    const VkDeviceSize bytes = uniform ? sizeof(T) : 4 * sizeof(T);
    in.buffer = vk::Buffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                           vk::MemoryUse::Upload, "layout probe input");
    std::memset(in.buffer.mapped(), 0, bytes);
    std::memcpy(static_cast<char*>(in.buffer.mapped()) + (uniform ? 0 : sizeof(T)), &t, sizeof(T));
    in.buffer.flush();
    return in;
}

// Runs layout_probe.comp over the inputs (binding k: input k) and returns
// its output: kMaxStructs counts, then kStride words per struct.
std::vector<uint32_t> runProbe(vk::Context& ctx, const std::vector<Input>& inputs) {
    const uint32_t n = uint32_t(inputs.size());
    const VkDeviceSize outBytes = (kMaxStructs + n * kStride) * 4;
    vk::Buffer out(ctx, outBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Readback, "layout probe output");
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b <= n; ++b)
        bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                            1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    vk::DescriptorSetLayout layout = vk::createSetLayout(ctx, bindings);
    vk::DescriptorPool pool = vk::createPool(ctx, 1,
                                             {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, n + 1}});
    VkDescriptorSet set = vk::allocateSet(ctx, pool.get(), layout.get());
    for (uint32_t b = 0; b < n; ++b) vk::writeStorageBuffer(ctx, set, b, inputs[b].buffer.get());
    vk::writeStorageBuffer(ctx, set, n, out.get());
    vk::PipelineLayout pipelineLayout = vk::createPipelineLayout(ctx, {layout.get()});
    vk::Pipeline pipeline = vk::createComputePipeline(ctx, pipelineLayout.get(), "layout_probe.comp");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout.get(), 0, 1, &set, 0, nullptr);
        vkCmdDispatch(cmd, 1, 1, 1);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    out.invalidate();
    const auto* p = static_cast<const uint32_t*>(out.mapped());
    return std::vector<uint32_t>(p, p + outBytes / 4);
}

class GpuLayout : public test::GpuTest {};

TEST_F(GpuLayout, GlslReadsEveryMemberWhereCppWritesIt) {
    vk::Context& ctx = test::gpu();
    std::vector<Input> inputs;  // in layout_probe.comp's binding (and section) order
    inputs.push_back(input<gpu::CullUniforms>(ctx, "CullUniforms", 0));
    inputs.push_back(input<gpu::FrameUniforms>(ctx, "FrameUniforms", 1));
    inputs.push_back(input<gpu::EdgeUniforms>(ctx, "EdgeUniforms", 2));
    inputs.push_back(input<gpu::GpuObject>(ctx, "GpuObject", 3));
    inputs.push_back(input<gpu::GpuCluster>(ctx, "GpuCluster", 4));
    inputs.push_back(input<gpu::GpuEdge>(ctx, "GpuEdge", 5));
    inputs.push_back(input<gpu::PyramidPush>(ctx, "PyramidPush", 6));  // push constants are std430 too
    inputs.push_back(input<gpu::ShadowUniforms>(ctx, "ShadowUniforms", 7, /*block=*/true));
    inputs.push_back(input<gpu::GpuTile>(ctx, "GpuTile", 8));
    const std::vector<uint32_t> got = runProbe(ctx, inputs);
    for (uint32_t s = 0; s < inputs.size(); ++s) {
        const std::vector<uint32_t>& expected = inputs[s].words;
        // Every word is written back: a member missing from the probe shows as a short count.
        ASSERT_EQ(got[s], expected.size()) << inputs[s].name << ": words the probe wrote";
        for (uint32_t i = 0; i < expected.size(); ++i) {
            const uint32_t w = got[kMaxStructs + s * kStride + i];
            const uint32_t k = w - pattern(s, 0);  // which C++ word GLSL read, when it is one
            EXPECT_EQ(w, expected[i]) << inputs[s].name << ", member word " << i << ": GLSL reads "
                                      << (k < expected.size() ? "C++ word " + std::to_string(k) : "no word of it");
        }
    }
}

}  // namespace
