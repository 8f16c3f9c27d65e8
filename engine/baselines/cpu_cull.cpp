#include "baselines/cpu_cull.hpp"

#include "render/camera.hpp"
#include "render/cull_reference.hpp"
#include "render/geometry_lod.hpp"
#include "render/height_scale.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_buffers.hpp"
#include "render/shadow_uniforms.hpp"
#include "render/style.hpp"
#include "vk/deletion_queue.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>

namespace vedute::baselines {

using render::ObjectBuffer;
using render::cullRecord;

namespace {

std::vector<gpu::GpuObject> readObjects(vk::Context& ctx, const ObjectBuffer& objects) {
    std::vector<gpu::GpuObject> out(objects.count());
    if (out.empty()) return out;
    const VkDeviceSize bytes = out.size() * sizeof(gpu::GpuObject);
    vk::Buffer rb(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "object read-back");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, objects.get(), rb.get(), 1, &region);
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    rb.invalidate();
    std::memcpy(out.data(), rb.mapped(), bytes);
    return out;
}

// cull.comp's generalization rule: the object gives way to (or is) a prism,
// or is a group of trees too small to see.
bool generalizedAway(const gpu::GpuObject& o, const gpu::CullUniforms& u) {
    const bool prism = (o.flags & OBJECT_FLAG_GENERALIZED) != 0;
    if (render::treesTooSmall(o, u)) return true;
    if ((u.generalizeDistance > 0.0f || u.generalizeBelowPx > 0.0f) && (o.flags & OBJECT_FLAG_IN_PATCH)) {
        const bool far = render::patchFar(o, u);
        return prism ? !far : (far && !(o.flags & OBJECT_FLAG_LANDMARK));
    }
    return prism;
}

}  // namespace

uint32_t cpuObjectLod(const gpu::GpuObject& o, const gpu::GpuObject& whole, const gpu::CullUniforms& u,
                      const CullResult& r) {
    if (!r.visible) return TIER_CULLED;
    const bool faces = o.indexCount > 0;
    uint32_t tier = TIER_CULLED;
    float fade = 0.0f;
    if (o.edgeCount > 0) {
        tier = r.tier;
        fade = 1.0f;
        const uint32_t flags = u.flags;
        if ((flags & CULL_FLAG_EDGE_LOD) && !(o.flags & OBJECT_FLAG_LANDMARK)) {
            const float px = render::lodPixels(whole, u);  // a part is measured as its object
            fade = glm::clamp((px - u.lodMiddlePx) / std::max(u.lodFadePx, 1e-3f), 0.0f, 1.0f);
        }
    }
    return tier | (r.perEdge ? OBJECT_LOD_PER_EDGE : 0u) | (faces ? OBJECT_LOD_FACES : 0u) |
           (uint32_t(fade * 65535.0f) << OBJECT_LOD_FADE_SHIFT);
}

CpuCuller::CpuCuller(vk::Context& ctx, const SceneBuffers& scene)
    : sceneId_(scene.id()), objects_(readObjects(ctx, scene.objects())) {
    allocate(ctx);
}

CpuCuller::CpuCuller(vk::Context& ctx, uint64_t sceneId, std::vector<gpu::GpuObject> objects)
    : sceneId_(sceneId), objects_(std::move(objects)) {
    allocate(ctx);
}

void CpuCuller::allocate(vk::Context& ctx) {
    const VkDeviceSize bytes = VkDeviceSize(std::max<size_t>(objects_.size(), 1)) * 4;
    for (Slot& s : slots_) {
        s.lod = vk::Buffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                           vk::MemoryUse::Upload, "host-culled object LOD");
        s.list.objectLod = s.lod.address();
    }
}

const CpuDrawList& CpuCuller::cull(uint32_t slot, const gpu::CullUniforms& u) {
    Slot& s = slots_[slot % kSlots];
    CpuDrawList& list = s.list;
    list.faces.clear();  // keeps the capacity: no allocation per frame
    list.edges.clear();
    list.casters.clear();
    list.counts = {};
    auto* lod = static_cast<uint32_t*>(s.lod.mapped());
    for (uint32_t i = 0; i < objects_.size(); ++i) {
        const gpu::GpuObject& o = objects_[i];
        if (o.flags & OBJECT_FLAG_SPLIT) continue;  // drawn by its parts
        const CullResult r = cullRecord(objects_, i, u);
        if (!r.visible) {
            (generalizedAway(o, u) ? list.counts.generalizedAway : list.counts.frustumCulled)++;
            continue;
        }
        if (o.flags & OBJECT_FLAG_GENERALIZED) ++list.counts.prismsDrawn;
        const uint32_t word = cpuObjectLod(o, objects_[o.identity < objects_.size() ? o.identity : i], u, r);
        lod[i] = word;  // only drawn objects' words are ever read
        if (o.indexCount > 0) {
            const bool coarse = render::coarseFaces(o, objects_[o.identity < objects_.size() ? o.identity : i], u);
            list.faces.push_back({coarse ? o.coarseIndexCount : o.indexCount, 1,
                                  coarse ? o.coarseFirstIndex : o.firstIndex, 0, i});
        }
        if (o.indexCount > 0 && o.edgeCount > 0)  // as the shadow pass's command step does for the GPU's faces
            list.casters.push_back({o.edgeCount * EDGE_QUAD_VERTICES, 1, o.firstEdge * EDGE_QUAD_VERTICES, i});
        if ((word & OBJECT_LOD_TIER_MASK) != TIER_CULLED) {
            list.edges.push_back({o.edgeCount * EDGE_QUAD_VERTICES, 1, o.firstEdge * EDGE_QUAD_VERTICES, i});
            ((word & OBJECT_LOD_TIER_MASK) == TIER_FULL ? list.counts.fullTier : list.counts.middleTier)++;
            list.counts.edgesDrawn += o.edgeCount;
            if ((word & OBJECT_LOD_TIER_MASK) == TIER_FULL) list.counts.edgesFull += o.edgeCount;
        }
    }
    s.lod.flush();
    list.counts.faceDraws = uint32_t(list.faces.size());
    list.counts.edgeDraws = uint32_t(list.edges.size());
    return list;
}

void HostCullPass::prepare(render::FrameContext& f) {
    f.gpuDriven = false;
    f.occlusion = false;
    if (f.scene.objects().count() == 0) return;
    if (!culler_ || culler_->sceneId() != f.scene.id()) {
        f.retireUnused(std::move(culler_));
        culler_ = std::make_unique<CpuCuller>(f.ctx, f.scene);  // reads the bounds back once
    }
}

void HostCullPass::record(render::FrameContext& f) {
    const SceneBuffers& scene = f.scene;
    if (scene.objects().count() == 0) return everything_.list(f);  // nothing to cull
    const render::EdgeStyle& e = f.style.edges;
    gpu::CullUniforms u = render::cullUniforms(f.cam, f.window.imageWidth, f.window.imageHeight, e.lod,
                                               scene.objects().count(), true, true, render::strokeReachPx(e),
                                               render::maxTiltDeg(e), render::strokeReachM(e));
    render::cropToWindow(u, f.cam, f.window);  // a poster's tile
    render::setHeightScale(u, f.style.heightScale);  // the bounds as drawn
    render::setGeometryLod(u, f.style.geometryLod);
    render::setShadowReach(u, f.style.shadows, render::lightDirection(f.style.light, f.cam));
    const CpuDrawList& list = culler_->cull(f.slot, u);
    std::vector<VkDrawIndexedIndirectCommand>& faces = faces_[f.slot % CpuCuller::kSlots];
    faces.clear();
    if (scene.groundIndexCount() > 0) faces.push_back({scene.groundIndexCount(), 1, scene.groundFirstIndex(), 0, 0});
    faces.insert(faces.end(), list.faces.begin(), list.faces.end());
    f.faces.faces = faces;
    f.faces.casters = list.casters;
    f.edges.edges = list.edges;
    f.edges.objectLod = list.objectLod;
    f.stats.cpuCulled = true;
    f.stats.cull = list.counts;
    f.stats.edgesSubmitted = f.strokes ? list.counts.edgesDrawn : 0;
}

}  // namespace vedute::baselines
