#include "baselines/screen_edge_pass.hpp"

#include "city/mesh.hpp"
#include "core/error.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/style.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include <glm/trigonometric.hpp>

#include <cmath>

namespace vedute::baselines {

using namespace render;

namespace {

struct Push {  // matches screen_edges.glsl
    glm::vec4 proj;
    glm::vec4 scale;
    glm::vec4 silhouette;
    glm::vec4 crease;
    glm::uvec4 size;
};
static_assert(sizeof(Push) <= 128);

constexpr VkFormat kEdgeFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

glm::vec4 classColor(const EdgeStyle& e, city::EdgeClass c) {
    const EdgeClassStyle& k = e.classes[size_t(c)];
    const bool on = e.enabled && k.enabled && k.alpha > 0.0f;
    return glm::vec4(k.color * k.brightness, on ? std::min(k.alpha, 1.0f) : 0.0f);
}

}  // namespace

ScreenEdgeParams screenEdgeParams(const EdgeStyle& e) {
    ScreenEdgeParams p;
    p.silhouette = classColor(e, city::EdgeClass::Boundary);
    p.crease = classColor(e, city::EdgeClass::Crease);
    p.creaseCos = std::cos(glm::radians(e.creaseAngleDeg));
    return p;
}

struct ScreenEdgePass::PerTarget {
    uint64_t targetId = 0;
    uint32_t width = 0, height = 0;
    vk::Image edges;
    vk::DescriptorPool pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    bool initialized = false;  // the edge image has left UNDEFINED
};

ScreenEdgePass::ScreenEdgePass(vk::Context& ctx, const TargetFormats& formats) : ctx_(ctx), formats_(formats) {
    layout_ = vk::createSetLayout(
        ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
              {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
               nullptr}});
    detectLayout_ = vk::createPipelineLayout(ctx, {layout_.get()}, {{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Push)}});
    compositeLayout_ = vk::createPipelineLayout(ctx, {layout_.get()});
    const bool ms = formats.samples != VK_SAMPLE_COUNT_1_BIT;
    detect_ = vk::createComputePipeline(ctx, detectLayout_.get(), ms ? "screen_edges_ms.comp" : "screen_edges.comp");
    vk::GraphicsPipelineDesc d;
    d.layout = compositeLayout_.get();
    d.vertexShader = "screen_edges.vert";
    d.fragmentShader = "screen_edges.frag";
    d.cullMode = VK_CULL_MODE_NONE;
    d.depthTest = false;
    d.depthWrite = false;
    d.blend = true;
    d.colorFormat = formats.color;
    d.depthFormat = formats.depth;
    d.samples = formats.samples;
    composite_ = vk::createGraphicsPipeline(ctx, d);

    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler s;
    vk::check(vkCreateSampler(ctx.device(), &sci, nullptr, &s), "vkCreateSampler");
    sampler_ = vk::Sampler(ctx.device(), s);
}

ScreenEdgePass::~ScreenEdgePass() = default;

void ScreenEdgePass::detect(VkCommandBuffer cmd, const OffscreenTarget& target, const Camera& cam,
                            const ScreenEdgeParams& p, vk::DeletionQueue& deletions, uint64_t lastUse) {
    if (target.formats().samples != formats_.samples)
        throw Error("screen-space edges: the target's sample count differs from the pass's");
    if (!target_ || target_->targetId != target.id()) {
        deletions.retire(lastUse, std::move(target_));
        auto t = std::make_shared<PerTarget>();
        t->targetId = target.id();
        t->width = target.width();
        t->height = target.height();
        t->edges = vk::Image(ctx_, {t->width, t->height, kEdgeFormat, VK_IMAGE_USAGE_STORAGE_BIT}, "screen-space edges");
        t->pool = vk::createPool(ctx_, 1, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}});
        t->set = vk::allocateSet(ctx_, t->pool.get(), layout_.get());
        vk::writeSampledImage(ctx_, t->set, 0, sampler_.get(), target.depth().view());
        VkDescriptorImageInfo ii{VK_NULL_HANDLE, t->edges.view(), VK_IMAGE_LAYOUT_GENERAL};
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = t->set;
        w.dstBinding = 1;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        w.pImageInfo = &ii;
        vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
        target_ = std::move(t);
    }
    PerTarget& t = *target_;

    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags2 depthAccess =
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    const VkPipelineStageFlags2 cs = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    // Depth writes before the compute reads; last frame's composite read of
    // the edge image before this frame's writes.
    vk::imageBarrier(cmd, target.depth().get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, cs, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    vk::imageBarrier(cmd, t.edges.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     t.initialized ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE, cs,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    t.initialized = true;

    Push pc{};
    const float aspect = float(t.width) / float(t.height);
    if (cam.orthographic) {
        pc.proj = glm::vec4(cam.nearPlane, cam.farPlane, 1.0f, 0.0f);
        pc.scale = glm::vec4(0.5f * cam.orthoHeight * aspect, 0.5f * cam.orthoHeight, 0.0f, 0.0f);
    } else {
        const float ty = std::tan(0.5f * glm::radians(cam.fovYDeg));
        pc.proj = glm::vec4(cam.nearPlane, cam.farPlane, 0.0f, 0.0f);
        pc.scale = glm::vec4(ty * aspect, ty, 0.0f, 0.0f);
    }
    pc.scale.z = p.depthThreshold;
    pc.scale.w = p.creaseCos;
    pc.silhouette = p.silhouette;
    pc.crease = p.crease;
    pc.size = glm::uvec4(t.width, t.height, 0u, 0u);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, detect_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, detectLayout_.get(), 0, 1, &t.set, 0, nullptr);
    vkCmdPushConstants(cmd, detectLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
    vkCmdDispatch(cmd, (t.width + 7) / 8, (t.height + 7) / 8, 1);

    // Back to the attachment layout for the next pass; the edge image to the composite.
    vk::imageBarrier(cmd, target.depth().get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, cs, VK_ACCESS_2_NONE, depthStages, depthAccess);
    vk::imageBarrier(cmd, t.edges.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, cs,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

void ScreenEdgePass::composite(VkCommandBuffer cmd) const {
    if (!target_) throw Error("screen-space edges: composite() before detect()");
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, composite_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, compositeLayout_.get(), 0, 1, &target_->set, 0,
                            nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

bool ScreenEdgePass::active(const FrameContext& f) const { return f.style.edges.enabled; }

std::vector<ResourceUse> ScreenEdgePass::uses(const FrameContext&) const {
    return {{FrameResource::Depth, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
            {FrameResource::Color, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
             VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}};
}

void ScreenEdgePass::record(FrameContext& f) {
    detect(f.cmd, f.target, f.cam, screenEdgeParams(f.style.edges), f.deletions, f.number);
    f.beginRendering();
    composite(f.cmd);
    f.endRendering();
}

}  // namespace vedute::baselines
