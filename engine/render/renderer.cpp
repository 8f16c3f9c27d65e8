#include "render/renderer.hpp"

#include "render/camera.hpp"
#include "render/depth_pyramid.hpp"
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
        ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT |
                   (ctx.features().geometryShader ? VkShaderStageFlags(VK_SHADER_STAGE_GEOMETRY_BIT) : 0u),  // the edge GS baseline
               nullptr}});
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
        f.timer = vk::GpuTimer(ctx, 12);
        f.pipeline = vk::PipelineStats(ctx, 12);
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
    if (f.pendingValid) {  // a pipelined frame nobody has asked about yet
        FrameStats s = collect(f);
        if (!latest_ || s.frame > latest_->frame) latest_ = std::move(s);
    }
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
    Frame& f = recordFrame(target, scene, cam, style);
    waitFence(f.fence.get());
    FrameStats stats = collect(f);  // before deletions: it reads the frame's cull pass
    for (Frame& g : frames_)         // older pipelined frames are done too: read them before their passes go
        if (g.pendingValid && g.number < f.number) {
            FrameStats s = collect(g);
            if (!latest_ || s.frame > latest_->frame) latest_ = std::move(s);
        }
    completedFrame_ = std::max(completedFrame_, f.number);
    deletions_.collect(completedFrame_);
    return stats;
}

std::optional<FrameStats> Renderer::submitOffscreen(OffscreenTarget& target, const SceneBuffers& scene,
                                                    const Camera& cam, const Style& style) {
    recordFrame(target, scene, cam, style);
    // Whatever has completed by now, without waiting; the newest wins.
    for (Frame& g : frames_)
        if (g.pendingValid && vkGetFenceStatus(ctx_.device(), g.fence.get()) == VK_SUCCESS) {
            FrameStats s = collect(g);
            if (!latest_ || s.frame > latest_->frame) latest_ = std::move(s);
        }
    std::optional<FrameStats> out = std::move(latest_);
    latest_.reset();
    return out;
}

std::optional<FrameStats> Renderer::finish() {
    for (Frame& g : frames_) {
        if (!g.pendingValid) continue;
        waitFence(g.fence.get());
        FrameStats s = collect(g);
        if (!latest_ || s.frame > latest_->frame) latest_ = std::move(s);
        completedFrame_ = std::max(completedFrame_, g.number);
    }
    deletions_.collect(completedFrame_);
    std::optional<FrameStats> out = std::move(latest_);
    latest_.reset();
    return out;
}

FrameStats Renderer::collect(Frame& f) {
    FrameStats s = std::move(f.pending);
    f.pendingValid = false;
    s.wallMs = msSince(f.started);
    s.passes = f.timer.results();
    s.pipeline = f.pipeline.results();
    for (const auto& p : s.passes) s.gpuMs += p.ms;
    if (s.gpuDriven && f.cull) s.cull = f.cull->counts(uint32_t(&f - frames_.data()));
    return s;
}

Renderer::Frame& Renderer::recordFrame(OffscreenTarget& target, const SceneBuffers& scene, const Camera& cam,
                                       const Style& style) {
    auto t0 = std::chrono::steady_clock::now();
    const bool screenEdges = style.edges.enabled && edgeMethod_ == EdgeMethod::ScreenSpace;
    const bool strokes = !screenEdges && style.edges.enabled && scene.edges().count() > 0;
    const bool edges = strokes || screenEdges;  // an edge pass follows the faces
    if (strokes) {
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
    // Occlusion culling needs the GPU-driven path; hidden edges need the
    // occluded objects, so a style that draws them turns it off.
    const bool occlusion = gpuDriven && occlusion_ && style.edges.lod.occlusionCulling &&
                           !(strokes && style.edges.hiddenEnabled);
    if (occlusion && (!pyramid_ || pyramidTarget_ != target.id())) {
        if (pyramid_) {
            std::shared_ptr<DepthPyramid> old(pyramid_.release());
            deletions_.push(frameNumber_, [old]() mutable { old.reset(); });
        }
        pyramid_ = std::make_unique<DepthPyramid>(ctx_, target.depth());
        pyramidTarget_ = target.id();
    }
    const bool cpuCulled = cpuCulling_ && scene.objects().count() > 0;
    if (cpuCulled && (!cpuCuller_ || cpuCuller_->sceneId() != scene.id())) {
        if (cpuCuller_) {
            std::shared_ptr<CpuCuller> old(cpuCuller_.release());
            deletions_.push(frameNumber_, [old]() mutable { old.reset(); });
        }
        cpuCuller_ = std::make_unique<CpuCuller>(ctx_, scene);  // reads the bounds back once
    }
    Frame& f = beginFrame();
    const uint32_t slot = uint32_t(&f - frames_.data());  // its previous frame has completed
    if (strokes) edgePass_->prepare(slot, style.edges);
    gpu::FrameUniforms u = frameUniforms(style, cam, target.width(), target.height());
    std::memcpy(f.uniforms.mapped(), &u, sizeof(u));
    f.uniforms.flush();

    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vk::check(vkBeginCommandBuffer(f.cmd, &bi), "vkBeginCommandBuffer");
    f.timer.reset(f.cmd);
    f.pipeline.reset(f.cmd);
    // Frames in flight share the target (and the depth pyramid): order this
    // frame after the previous one's use of them.
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    const float clear[4] = {style.sky.r, style.sky.g, style.sky.b, 1.0f};
    // One timestamp pair and one pipeline-statistics query around each pass.
    auto pass = [&](const char* name, auto&& body) {
        f.timer.begin(f.cmd, name);
        f.pipeline.begin(f.cmd, name);
        body();
        f.pipeline.end(f.cmd);
        f.timer.end(f.cmd);
    };
    CullOutput cullOut;
    gpu::CullUniforms cu{};
    if (gpuDriven) {
        cu = cullUniforms(cam, target.width(), target.height(), style.edges.lod, scene.objects().count(), true,
                          deterministic_, strokeReachPx(style.edges), maxTiltDeg(style.edges), strokeReachM(style.edges));
        cullPass_->setHierarchical(hierarchical_);
        if (occlusion) {
            setOcclusion(cu, cam, target.height(), style.edges, pyramid_->width(), pyramid_->height(),
                         pyramid_->levels());
            cullPass_->setPyramid(slot, pyramid_->view(), pyramid_->sampler());
        } else {
            cullPass_->setPyramid(slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
        }
        pass("cull", [&] { cullPass_->record(f.cmd, slot, cu, occlusion ? CULL_PHASE_EARLY : CULL_PHASE_SINGLE); });
        cullOut = cullPass_->output(slot);
    }
    const CpuDrawList* cpuDraws = nullptr;
    if (cpuCulled)  // host culling and recording: inside cpuRecordMs
        cpuDraws = &cpuCuller_->cull(slot, cullUniforms(cam, target.width(), target.height(), style.edges.lod,
                                                        scene.objects().count(), true, true, strokeReachPx(style.edges),
                                                        maxTiltDeg(style.edges), strokeReachM(style.edges)));
    pass("tone", [&] {
        target.beginPass(f.cmd, true, !edges && !occlusion, clear);
        if (gpuDriven) tonePass_->recordIndirect(f.cmd, f.set, scene, cullOut);
        else if (cpuDraws) tonePass_->recordPerObject(f.cmd, f.set, scene, *cpuDraws);
        else tonePass_->record(f.cmd, f.set, scene);
        target.endPass(f.cmd);
    });
    if (occlusion) {
        // Two-phase occlusion: the pyramid of what the early phase drew
        // (last frame's visible objects), then every object tested against
        // it; the newly visible are drawn now, in the same frame.
        pass("hiz", [&] { pyramid_->build(f.cmd); });
        pass("cull_late", [&] { cullPass_->record(f.cmd, slot, cu, CULL_PHASE_LATE); });
        pass("tone_late", [&] {
            target.beginPass(f.cmd, false, !edges, clear);
            tonePass_->recordIndirect(f.cmd, f.set, scene, cullPass_->output(slot, CULL_PHASE_LATE), false);
            target.endPass(f.cmd);
        });
    }
    if (strokes) {
        pass("edges", [&] {
            target.beginPass(f.cmd, false, true, clear);
            if (cpuDraws)
                edgePass_->recordPerObject(f.cmd, slot, f.set, scene.edges(), style.edges.hiddenEnabled, edgeSource_,
                                           *cpuDraws);
            else
                edgePass_->record(f.cmd, slot, f.set, scene.edges(), scene.directEdgeCount(),
                                  style.edges.hiddenEnabled, edgeSource_, gpuDriven ? &cullOut : nullptr);
            target.endPass(f.cmd);
        });
    } else if (screenEdges) {
        pass("screen_edges", [&] {
            if (!screenEdges_) screenEdges_ = std::make_unique<ScreenEdgePass>(ctx_, formats_);
            screenEdges_->detect(f.cmd, target, cam, screenEdgeParams(style.edges), deletions_, frameNumber_);
            target.beginPass(f.cmd, false, true, clear);
            screenEdges_->composite(f.cmd);
            target.endPass(f.cmd);
        });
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
    f.started = t0;  // wall time counts recording too (as it always has)
    FrameStats& stats = f.pending;
    stats = FrameStats{};
    stats.frame = f.number;
    stats.cpuRecordMs = msSince(t0);
    stats.trianglesSubmitted = scene.directIndexCount() / 3;
    stats.edgesSubmitted = strokes ? scene.directEdgeCount() : 0;
    stats.gpuDriven = gpuDriven;
    f.cull = gpuDriven ? cullPass_.get() : nullptr;
    stats.cpuCulled = cpuDraws != nullptr;
    if (cpuDraws) {
        stats.cull = cpuDraws->counts;
        stats.edgesSubmitted = strokes ? cpuDraws->counts.edgesDrawn : 0;
    }
    f.pendingValid = true;
    return f;
}

}  // namespace vedute::render
