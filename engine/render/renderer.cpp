#include "render/renderer.hpp"

#include "render/camera.hpp"
#include "render/compute_stroke_pass.hpp"
#include "render/cull_frame_pass.hpp"
#include "render/cull_pass.hpp"
#include "render/edge_pass.hpp"
#include "render/hiz_pass.hpp"
#include "render/offscreen_target.hpp"
#include "render/readback_pass.hpp"
#include "render/scene_buffers.hpp"
#include "render/shadow_map_pass.hpp"
#include "render/shadow_pass.hpp"
#include "render/style.hpp"
#include "render/tone_pass.hpp"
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
        ctx, {{FRAME_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT |  // + shadow map receivers
                   (ctx.features().geometryShader ? VkShaderStageFlags(VK_SHADER_STAGE_GEOMETRY_BIT) : 0u),  // the edge GS baseline
               nullptr},
              {FRAME_BINDING_SHADOW_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
               nullptr}});
    pool_ = vk::createPool(ctx, kFramesInFlight,
                           {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kFramesInFlight},
                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFramesInFlight}});

    VkCommandPoolCreateInfo cci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    cci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    cci.queueFamilyIndex = ctx.queueFamily();
    VkCommandPool cp;
    vk::check(vkCreateCommandPool(dev, &cci, nullptr, &cp), "vkCreateCommandPool");
    cmdPool_ = vk::CommandPool(dev, cp);

    for (Frame& f : frames_) {
        f.uniforms = vk::Buffer(ctx, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryUse::Upload, "frame uniforms");
        f.set = vk::allocateSet(ctx, pool_.get(), frameLayout_.get());
        vk::writeStorageBuffer(ctx, f.set, FRAME_BINDING_UNIFORMS, f.uniforms.get());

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
        f.timer = vk::GpuTimer(ctx, 16);
        f.pipeline = vk::PipelineStats(ctx, 16);
    }
    // The frame, in order. A new pass: its file, and a line here.
    const VkDescriptorSetLayout frame = frameLayout_.get();
    auto tone = std::make_unique<TonePass>(ctx, frame, formats);
    auto toneLate = std::make_unique<TonePass>(*tone, TonePass::Phase::Late);
    passes_.add(std::make_unique<CullFramePass>());
    auto shadowMap = std::make_unique<ShadowMapPass>(ctx, frame);
    auto shadowMapLate = std::make_unique<ShadowMapLatePass>(*shadowMap);
    passes_.add(std::move(shadowMap));
    passes_.add(std::move(tone));
    passes_.add(std::make_unique<HiZPass>());
    passes_.add(std::make_unique<LateCullFramePass>());
    passes_.add(std::move(shadowMapLate));
    passes_.add(std::move(toneLate));
    passes_.add(std::make_unique<ShadowPass>(ctx, frame, formats));
    passes_.add(std::make_unique<EdgePass>(ctx, frame, formats));
    passes_.add(std::make_unique<ComputeStrokePass>(ctx, frame));
    passes_.add(std::make_unique<ReadbackPass>());
}

void Renderer::replacePass(std::string_view name, std::unique_ptr<FramePass> pass) {
    deletions_.retire(frameNumber_, passes_.replace(name, std::move(pass)));
}

void Renderer::addPass(std::unique_ptr<FramePass> pass, std::string_view before) {
    passes_.insertBefore(before, std::move(pass));
}

Renderer::~Renderer() {
    ctx_.waitIdle();
    deletions_.flush();
}

Renderer::Frame& Renderer::beginFrame() {
    Frame& f = frames_[frameNumber_ % kFramesInFlight];
    waitFence(f.fence.get());
    if (f.pendingValid) keepNewest(collect(f));  // a pipelined frame nobody has asked about yet
    completedFrame_ = std::max(completedFrame_, f.number);
    deletions_.collect(completedFrame_);
    vk::check(vkResetCommandBuffer(f.cmd, 0), "vkResetCommandBuffer");
    f.number = ++frameNumber_;
    return f;
}

void Renderer::waitFence(VkFence fence) const {
    // A finite wait: a lost or hung device becomes a one-line error, not a hang.
    if (ctx_.waitForFence(fence, 60ull * 1000 * 1000 * 1000) == VK_TIMEOUT)
        throw Error("the Vulkan device did not finish a frame within 60 s: it hung or was lost; the run stopped "
                    "and wrote nothing more",
                    kExitDeviceLost);
}

FrameStats Renderer::renderOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                                     const Style& style) {
    return renderOffscreen(target, scene, cam, style, wholeImage(target.width(), target.height()));
}

FrameStats Renderer::renderOffscreen(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                                     const Style& style, const ImageWindow& window) {
    if (window.width != target.width() || window.height != target.height() || window.imageWidth == 0 ||
        window.imageHeight == 0)
        throw Error("render: a window of " + std::to_string(window.width) + " x " + std::to_string(window.height) +
                    " px does not fit a target of " + std::to_string(target.width()) + " x " +
                    std::to_string(target.height()));
    Frame& f = recordFrame(target, scene, cam, style, window);
    waitFence(f.fence.get());
    FrameStats stats = collect(f);
    for (Frame& g : frames_)  // older pipelined frames are done too
        if (g.pendingValid && g.number < f.number) keepNewest(collect(g));
    completedFrame_ = std::max(completedFrame_, f.number);
    deletions_.collect(completedFrame_);
    return stats;
}

std::optional<FrameStats> Renderer::submitOffscreen(OffscreenTarget& target, const SceneBuffers& scene,
                                                    const Camera& cam, const Style& style) {
    recordFrame(target, scene, cam, style, wholeImage(target.width(), target.height()));
    // Whatever has completed by now, without waiting; the newest wins.
    for (Frame& g : frames_)
        if (g.pendingValid && vkGetFenceStatus(ctx_.device(), g.fence.get()) == VK_SUCCESS) keepNewest(collect(g));
    std::optional<FrameStats> out = std::move(latest_);
    latest_.reset();
    return out;
}

std::optional<FrameStats> Renderer::finish() {
    for (Frame& g : frames_) {
        if (!g.pendingValid) continue;
        waitFence(g.fence.get());
        keepNewest(collect(g));
        completedFrame_ = std::max(completedFrame_, g.number);
    }
    deletions_.collect(completedFrame_);
    std::optional<FrameStats> out = std::move(latest_);
    latest_.reset();
    return out;
}

void Renderer::keepNewest(FrameStats s) {
    if (!latest_ || s.frame > latest_->frame) latest_ = std::move(s);
}

FrameStats Renderer::collect(Frame& f) {
    FrameStats s = std::move(f.pending);
    f.pendingValid = false;
    s.wallMs = msSince(f.started);
    s.passes = f.timer.results();
    s.pipeline = f.pipeline.results();
    for (const auto& p : s.passes) s.gpuMs += p.ms;
    for (auto& read : f.onComplete) read(s);
    f.onComplete.clear();
    return s;
}

Renderer::Frame& Renderer::recordFrame(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                                       const Style& style, const ImageWindow& window) {
    auto t0 = std::chrono::steady_clock::now();
    Frame& f = beginFrame();
    const uint32_t slot = uint32_t(&f - frames_.data());  // its previous frame has completed
    gpu::FrameUniforms u = frameUniforms(style, cam, window);

    f.pending = FrameStats{};
    f.pending.frame = f.number;
    FrameContext fc{ctx_, f.cmd, slot, f.number, scene, cam, style, target, f.set, deletions_, settings_, f.pending};
    fc.window = window;
    fc.strokes = style.edges.enabled && scene.edges().count() > 0 && passes_.drawsStrokes();
    // The compute stroke path blends into the single-sample colour: quads otherwise.
    fc.computeStrokes = fc.strokes && settings_.strokes == StrokePath::Compute &&
                        target.formats().samples == VK_SAMPLE_COUNT_1_BIT && target.storageColor();
    // Occlusion culling, unless off or the style draws hidden edges (they
    // need the occluded objects); the cull pass may still run one phase.
    fc.occlusion = settings_.occlusion && style.edges.lod.occlusionCulling && !(fc.strokes && style.edges.hiddenEnabled);
    f.pending.trianglesSubmitted = scene.directIndexCount() / 3;
    f.pending.edgesSubmitted = fc.strokes ? scene.directEdgeCount() : 0;
    fc.uniforms = &u;
    passes_.prepare(fc);
    std::memcpy(f.uniforms.mapped(), &u, sizeof(u));  // as the passes amended them
    f.uniforms.flush();
    f.pending.gpuDriven = fc.gpuDriven;
    f.pending.occlusion = fc.occlusion;
    f.pending.computeStrokes = fc.computeStrokes;

    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vk::check(vkBeginCommandBuffer(f.cmd, &bi), "vkBeginCommandBuffer");
    f.timer.reset(f.cmd);
    f.pipeline.reset(f.cmd);
    // Frames in flight share the target (and the depth pyramid): order this
    // frame after the previous one's use of them.
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    passes_.record(fc, f.timer, f.pipeline);
    vk::check(vkEndCommandBuffer(f.cmd), "vkEndCommandBuffer");
    submit(f);
    f.started = t0;  // wall time counts recording too (as it always has)
    f.pending.cpuRecordMs = msSince(t0);
    f.onComplete = std::move(fc.onComplete);
    if (fc.gpuDriven) lastCull_ = fc.gpuCull;
    f.pendingValid = true;
    return f;
}

void Renderer::submit(Frame& f) {
    // Reset only now: if recording threw, the fence stays signalled and the
    // next use of this slot does not wait forever.
    VkFence fence = f.fence.get();
    vk::check(vkResetFences(ctx_.device(), 1, &fence), "vkResetFences");
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = f.cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    ctx_.submit(si, f.fence.get());
}

}  // namespace vedute::render
