#include "render/renderer.hpp"

#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_buffers.hpp"
#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"

#include <chrono>
#include <cstring>

namespace vedute::render {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Renderer::Renderer(vk::Context& ctx, const TargetFormats& formats) : ctx_(ctx), formats_(formats) {
    VkDevice dev = ctx.device();
    frameLayout_ = vk::createSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    pool_ = vk::createPool(ctx, kFramesInFlight, {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFramesInFlight}});

    VkCommandPoolCreateInfo cci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    cci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    cci.queueFamilyIndex = ctx.queueFamily();
    VkCommandPool cp;
    vk::check(vkCreateCommandPool(dev, &cci, nullptr, &cp), "vkCreateCommandPool");
    cmdPool_ = vk::CommandPool(dev, cp);

    for (Frame& f : frames_) {
        f.uniforms = vk::Buffer(ctx, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                vk::MemoryUse::Upload, "frame uniforms");
        f.set = vk::allocateSet(ctx, pool_.get(), frameLayout_.get());
        vk::writeUniformBuffer(ctx, f.set, 0, f.uniforms.get(), sizeof(gpu::FrameUniforms));

        VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cai.commandPool = cmdPool_.get();
        cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cai.commandBufferCount = 1;
        vk::check(vkAllocateCommandBuffers(dev, &cai, &f.cmd), "vkAllocateCommandBuffers");

        VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence fence;
        vk::check(vkCreateFence(dev, &fci, nullptr, &fence), "vkCreateFence");
        f.fence = vk::Fence(dev, fence);
        f.timer = vk::GpuTimer(ctx, 8);
    }
    tonePass_ = std::make_unique<TonePass>(ctx, frameLayout_.get(), formats);
    edgePass_ = std::make_unique<EdgePass>(ctx, frameLayout_.get(), formats);
}

Renderer::~Renderer() {
    ctx_.waitIdle();
    deletions_.flush();
}

Renderer::Frame& Renderer::beginFrame() {
    Frame& f = frames_[frameNumber_ % kFramesInFlight];
    waitFence(f.fence.get());
    completedFrame_ = std::max(completedFrame_, f.number);
    deletions_.collect(completedFrame_);
    vk::check(vkResetCommandBuffer(f.cmd, 0), "vkResetCommandBuffer");
    f.number = ++frameNumber_;
    return f;
}

void Renderer::waitFence(VkFence fence) const {
    // A finite wait: a lost or hung device becomes a one-line error, not a hang.
    VkResult r = vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, 60ull * 1000 * 1000 * 1000);
    if (r == VK_TIMEOUT) throw Error("the Vulkan device did not finish a frame within 60 s", kExitNoDevice);
    vk::check(r, "vkWaitForFences");
}

FrameStats Renderer::renderOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                                     const Style& style) {
    auto t0 = std::chrono::steady_clock::now();
    const bool edges = style.edges.enabled && scene.edges().count() > 0;
    if (edges) {
        const EdgeStyle& e = style.edges;
        std::string key = e.startImage.empty() ? "procedural:" + e.procedural
                                               : e.startImage + "|" + e.middleImage + "|" + e.endImage;
        if (key != strokeKey_) {
            // Frames up to the last submitted one may still sample the old strokes.
            edgePass_->setStrokes(strokeSetFor(e), deletions_, frameNumber_);
            strokeKey_ = key;
        }
    }
    const bool gpuDriven = culling_ && scene.objects().count() > 0 && ctx_.features().drawIndirectCount &&
                           ctx_.features().drawIndirectFirstInstance;
    if (gpuDriven && (!cullPass_ || cullPass_->sceneId() != scene.id())) {
        if (cullPass_) {
            std::shared_ptr<CullPass> old(cullPass_.release());
            deletions_.push(frameNumber_, [old]() mutable { old.reset(); });
        }
        cullPass_ = std::make_unique<CullPass>(ctx_, scene);
    }
    Frame& f = beginFrame();
    const uint32_t slot = uint32_t(&f - frames_.data());  // its previous frame has completed
    if (edges) edgePass_->prepare(slot, style.edges);
    gpu::FrameUniforms u = frameUniforms(style, cam, target.width(), target.height());
    std::memcpy(f.uniforms.mapped(), &u, sizeof(u));
    f.uniforms.flush();

    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vk::check(vkBeginCommandBuffer(f.cmd, &bi), "vkBeginCommandBuffer");
    f.timer.reset(f.cmd);
    const float clear[4] = {style.sky.r, style.sky.g, style.sky.b, 1.0f};
    CullOutput cullOut;
    if (gpuDriven) {
        f.timer.begin(f.cmd, "cull");
        cullPass_->record(f.cmd, slot,
                          cullUniforms(cam, target.width(), target.height(), style.edges.lod, scene.objects().count(), true,
                                       deterministic_, strokeReachPx(style.edges), maxTiltDeg(style.edges),
                                       strokeReachM(style.edges)));
        f.timer.end(f.cmd);
        cullOut = cullPass_->output(slot);
    }
    f.timer.begin(f.cmd, "tone");
    target.beginPass(f.cmd, true, !edges, clear);
    if (gpuDriven) tonePass_->recordIndirect(f.cmd, f.set, scene, cullOut);
    else tonePass_->record(f.cmd, f.set, scene);
    target.endPass(f.cmd);
    f.timer.end(f.cmd);
    if (edges) {
        f.timer.begin(f.cmd, "edges");
        target.beginPass(f.cmd, false, true, clear);
        edgePass_->record(f.cmd, slot, f.set, scene.edges(), scene.directEdgeCount(), style.edges.hiddenEnabled,
                          edgeSource_, gpuDriven ? &cullOut : nullptr);
        target.endPass(f.cmd);
        f.timer.end(f.cmd);
    }
    f.timer.begin(f.cmd, "readback");
    target.copyToReadback(f.cmd);
    f.timer.end(f.cmd);
    vk::check(vkEndCommandBuffer(f.cmd), "vkEndCommandBuffer");

    // Reset only now: if recording threw, the fence stays signalled and the
    // next use of this slot does not wait forever.
    VkFence fence = f.fence.get();
    vk::check(vkResetFences(ctx_.device(), 1, &fence), "vkResetFences");
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = f.cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    vk::check(vkQueueSubmit2(ctx_.queue(), 1, &si, f.fence.get()), "vkQueueSubmit2");
    FrameStats stats;
    stats.cpuRecordMs = msSince(t0);

    waitFence(fence);
    completedFrame_ = f.number;
    deletions_.collect(completedFrame_);
    stats.wallMs = msSince(t0);
    stats.passes = f.timer.results();
    for (const auto& p : stats.passes) stats.gpuMs += p.ms;
    stats.trianglesSubmitted = scene.directIndexCount() / 3;
    stats.edgesSubmitted = edges ? scene.directEdgeCount() : 0;
    stats.gpuDriven = gpuDriven;
    if (gpuDriven) stats.cull = cullPass_->counts(slot);
    return stats;
}

}  // namespace vedute::render
