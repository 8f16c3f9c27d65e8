#include "render/cull_frame_pass.hpp"

#include "render/camera.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_pipelines.hpp"
#include "render/depth_pyramid.hpp"
#include "render/geometry_lod.hpp"
#include "render/height_scale.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_buffers.hpp"
#include "render/shadow_uniforms.hpp"
#include "render/style.hpp"
#include "vk/context.hpp"
#include "vk/deletion_queue.hpp"

#include <algorithm>
#include <cstring>

namespace vedute::render {

namespace {

// Compute reads and writes of the cull output, the fills and copies around the dispatches.
std::vector<ResourceUse> cullUses() {
    return {{FrameResource::Draws,
             VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
             VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                 VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT}};
}

// The cull pass's edge list and LOD words, and its counts once the frame completed.
void listEdges(FrameContext& f, const std::shared_ptr<CullPass>& cull) {
    f.edges.indirectEdges = cull->drawnEdges(f.slot);
    f.edges.objectLod = cull->objectLodAddress(f.slot);
    f.onComplete.push_back([cull, slot = f.slot](FrameStats& s) { s.cull = cull->counts(slot); });
}

}  // namespace

void DirectDraws::list(FrameContext& f) {
    const SceneBuffers& scene = f.scene;
    const uint32_t k = f.slot % kFramesInFlight;
    faces_[k] = {scene.directIndexCount(), 1, 0, 0, 0};
    f.faces.faces = {&faces_[k], 1};
    const uint32_t edges = std::min(scene.directEdgeCount(), scene.edges().count());
    edges_[k] = {edges * 6, 1, 0, 0};
    if (edges > 0) f.edges.edges = {&edges_[k], 1};
}

bool CullFramePass::Inputs::operator==(const Inputs& o) const {
    return scene == o.scene && target == o.target && hierarchical == o.hierarchical && tiles == o.tiles &&
           std::memcmp(&cull, &o.cull, sizeof cull) == 0;
}

bool CullFramePass::stillFrame(const FrameContext& f, const Inputs& now) const {
    return f.occlusion && f.settings.stillReuse && refined_ && cull_->hasHistory() && now == last_;
}

namespace {

// The cull uniforms of the frame, before the pyramid's (set once it exists).
gpu::CullUniforms frameCullUniforms(const FrameContext& f) {
    const Style& style = f.style;
    gpu::CullUniforms u =
        cullUniforms(f.cam, f.window.imageWidth, f.window.imageHeight, style.edges.lod, f.scene.objects().count(),
                     true, f.settings.deterministic, strokeReachPx(style.edges), maxTiltDeg(style.edges),
                     strokeReachM(style.edges));
    cropToWindow(u, f.cam, f.window);
    setHeightScale(u, style.heightScale);
    setGeometryLod(u, style.geometryLod);
    setShadowReach(u, style.shadows, lightDirection(style.light, f.cam));
    u.maxScreenSpaceError = f.settings.maxScreenSpaceError;
    return u;
}

}  // namespace

void CullFramePass::prepare(FrameContext& f) {
    const vk::EnabledFeatures& dev = f.ctx.features();
    f.gpuDriven = f.settings.culling && f.scene.objects().count() > 0 && dev.drawIndirectCount &&
                  dev.drawIndirectFirstInstance;
    if (!f.gpuDriven) {
        f.occlusion = false;
        return;
    }
    if (!cull_ || cull_->sceneId() != f.scene.id()) {
        f.retireUnused(std::move(cull_));
        if (!pipelines_) pipelines_ = std::make_shared<const CullPipelines>(f.ctx, true);
        cull_ = std::make_shared<CullPass>(f.ctx, f.scene, true, pipelines_);
    }
    f.cull = frameCullUniforms(f);
    const Inputs now{f.scene.id(), f.target.id(), f.settings.hierarchical, f.cull, f.scene.tileVersion()};
    still_ = stillFrame(f, now);
    f.occlusion = f.occlusion && cull_->hasHistory() && !still_;
    refined_ = f.occlusion || still_;
    last_ = now;
    f.stats.stillFrame = still_;
    f.gpuCull = cull_;
}

std::vector<ResourceUse> CullFramePass::uses(const FrameContext& f) const {
    return f.gpuDriven ? cullUses() : std::vector<ResourceUse>{};
}

void CullFramePass::record(FrameContext& f) {
    if (!f.gpuDriven) return everything_.list(f);
    cull_->setHierarchical(f.settings.hierarchical);
    cull_->setMerge(f.settings.mergeDraws);
    if (f.occlusion) {
        const DepthPyramid& p = *f.pyramid;
        setOcclusion(f.cull, f.cam, f.window.imageHeight, f.style.edges, p.width(), p.height(), p.levels());
        cull_->setPyramid(f.slot, p.view(), p.sampler());
    } else {
        cull_->setPyramid(f.slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
    }
    const uint32_t phase = f.occlusion ? CULL_PHASE_EARLY : still_ ? CULL_PHASE_STILL : CULL_PHASE_SINGLE;
    cull_->record(f.cmd, f.slot, f.cull, phase);
    // The ground is drawn directly, once a frame, before the objects.
    const SceneBuffers& scene = f.scene;
    if (scene.groundIndexCount() > 0) {
        VkDrawIndexedIndirectCommand& ground = ground_[f.slot % kFramesInFlight];
        ground = {scene.groundIndexCount(), 1, scene.groundFirstIndex(), 0, 0};
        f.faces.faces = {&ground, 1};
    }
    f.faces.indirectFaces = cull_->drawnFaces(f.slot, phase);
    if (!f.occlusion) listEdges(f, cull_);
}

std::vector<ResourceUse> LateCullFramePass::uses(const FrameContext&) const {
    std::vector<ResourceUse> u = cullUses();
    u.push_back({FrameResource::Pyramid, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    return u;
}

void LateCullFramePass::record(FrameContext& f) {
    f.gpuCull->record(f.cmd, f.slot, f.cull, CULL_PHASE_LATE);
    f.lateFaces.indirectFaces = f.gpuCull->drawnFaces(f.slot, CULL_PHASE_LATE);
    listEdges(f, f.gpuCull);
}

}  // namespace vedute::render
