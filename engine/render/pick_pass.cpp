#include "render/pick_pass.hpp"

#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/wall_coordinates.hpp"
#include "vk/context.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/pipeline.hpp"

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <cstddef>
#include <cstring>

namespace vedute::render {

namespace {

// pick.vert's push constants: the scene's object records (height scaling)
// and the slot's window buffer (addresses: two values, not one per pick).
struct PushConstants {
    uint32_t objectAddressLo, objectAddressHi;
    uint32_t objectCount, pad;
    uint32_t windowAddressLo, windowAddressHi;
};

uint32_t packUnorm(glm::vec3 c) {
    const glm::uvec3 b(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
    return b.r | (b.g << 8) | (b.b << 16) | (255u << 24);
}

const glm::vec3 kDefaultHighlight{1.0f, 0.32f, 0.02f};  // linear: a strong orange
constexpr uint32_t kNothing = 0xffffffffu;  // the clear value: no face at the pixel

}  // namespace

Picker::Picker(Renderer& renderer) : channel_(std::make_shared<PickChannel>()) {
    channel_->highlight = packUnorm(kDefaultHighlight);
    renderer.addPass(std::make_unique<PickPass>(renderer.context(), renderer.frameLayout(), channel_));
}

Picker::~Picker() {
    // The pass stays in the renderer: it highlights and picks nothing more.
    channel_->request.reset();
    channel_->selected = SELECTED_NONE;
}

std::optional<PickHit> Picker::take() {
    std::optional<PickHit> out = std::move(channel_->answer);
    channel_->answer.reset();
    return out;
}

void Picker::select(std::optional<uint32_t> object) { channel_->selected = object.value_or(SELECTED_NONE); }

std::optional<uint32_t> Picker::selected() const {
    if (channel_->selected == SELECTED_NONE) return std::nullopt;
    return channel_->selected;
}

void Picker::setHighlight(glm::vec3 linearRgb) { channel_->highlight = packUnorm(linearRgb); }

PickPass::PickPass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, std::shared_ptr<PickChannel> channel)
    : channel_(std::move(channel)) {
    id_ = vk::Image(ctx, {1, 1, VK_FORMAT_R32_UINT,
                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
                    "pick object id");
    depth_ = vk::Image(ctx, {1, 1, VK_FORMAT_D32_SFLOAT,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
                       "pick depth");
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(PushConstants)};
    layout_ = vk::createPipelineLayout(ctx, {frameLayout}, {push});
    vk::GraphicsPipelineDesc d;
    d.layout = layout_.get();
    d.vertexShader = "pick.vert";
    d.fragmentShader = "pick.frag";
    d.bindings = {{0, sizeof(FaceVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FaceVertex, pos)},
                    {1, 0, VK_FORMAT_R32_UINT, offsetof(FaceVertex, material)}};
    d.cullMode = VK_CULL_MODE_BACK_BIT;  // as the tone pass: what it hides, the pick does not see
    d.colorFormat = VK_FORMAT_R32_UINT;
    d.depthFormat = VK_FORMAT_D32_SFLOAT;
    pipeline_ = vk::createGraphicsPipeline(ctx, d);
    for (Slot& s : slots_) {
        s.window = vk::Buffer(ctx, sizeof(glm::vec4),
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                              vk::MemoryUse::Upload, "pick window");
        s.readback = std::make_shared<vk::Buffer>(ctx, 2 * sizeof(uint32_t), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                  vk::MemoryUse::Readback, "pick read-back");
    }
}

void PickPass::prepare(FrameContext& f) {
    f.uniforms->selectedObject = channel_->selected;
    f.uniforms->selectionColor = channel_->highlight;
    Slot& s = slots_[f.slot];
    s.pixel.reset();
    if (!channel_->request) return;
    const glm::uvec2 p = *channel_->request;
    channel_->request.reset();
    const uint32_t w = f.target.width(), h = f.target.height();
    if (p.x >= w || p.y >= h) {  // outside the target: nothing there
        channel_->answer = PickHit{f.number, p, std::nullopt, 0.0};
        return;
    }
    s.pixel = p;
    // The pixel's centre in normalized device coordinates, and the stretch
    // that makes the pixel the whole 1 x 1 viewport.
    const glm::vec4 window(float(w), float(h), (2.0f * float(p.x) + 1.0f) / float(w) - 1.0f,
                           (2.0f * float(p.y) + 1.0f) / float(h) - 1.0f);
    std::memcpy(s.window.mapped(), &window, sizeof window);
    s.window.flush();
}

std::vector<ResourceUse> PickPass::uses(const FrameContext&) const {
    return {{FrameResource::Draws, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT}};
}

void PickPass::draw(FrameContext& f, const Slot& s) const {
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = id_.view();
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color.uint32[0] = kNothing;
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = depth_.view();
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;  // read back: the point under the cursor
    da.clearValue.depthStencil = {0.0f, 0};  // reversed Z: far
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {1, 1}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &ca;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(f.cmd, &ri);
    const VkViewport vp{0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f};
    const VkRect2D sc{{0, 0}, {1, 1}};
    vkCmdSetViewport(f.cmd, 0, 1, &vp);
    vkCmdSetScissor(f.cmd, 0, 1, &sc);
    const SceneBuffers& scene = f.scene;
    if (scene.indexCount() > 0) {
        vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
        vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &f.frameSet, 0, nullptr);
        const VkBuffer vb = scene.vertexBuffer();
        const VkDeviceSize off = 0;
        vkCmdBindVertexBuffers(f.cmd, 0, 1, &vb, &off);
        vkCmdBindIndexBuffer(f.cmd, scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
        const VkDeviceAddress objects = scene.objects().address(), window = s.window.address();
        const PushConstants pc{uint32_t(objects), uint32_t(objects >> 32), scene.objects().count(), 0u,
                               uint32_t(window),  uint32_t(window >> 32)};
        vkCmdPushConstants(f.cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof pc, &pc);
        // What the tone passes drew: the single (or early) phase, and the late one.
        if (f.faces.hasFaces()) f.faces.recordFaces(f.cmd);
        if (f.occlusion && f.lateFaces.hasFaces()) f.lateFaces.recordFaces(f.cmd);
    }
    vkCmdEndRendering(f.cmd);
}

void PickPass::record(FrameContext& f) {
    Slot& s = slots_[f.slot];
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    vk::imageBarrier(f.cmd, id_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    vk::imageBarrier(f.cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, tests | VK_PIPELINE_STAGE_2_COPY_BIT, 0, tests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    draw(f, s);
    vk::imageBarrier(f.cmd, id_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);
    vk::imageBarrier(f.cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {1, 1, 1};
    vkCmdCopyImageToBuffer(f.cmd, id_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.readback->get(), 1, &region);
    region.bufferOffset = sizeof(uint32_t);
    region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
    vkCmdCopyImageToBuffer(f.cmd, depth_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.readback->get(), 1, &region);
    vk::memoryBarrier(f.cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    // The pixel's centre in normalized device coordinates and the frame's
    // inverse view-projection (what pick.vert drew with), for the point.
    const glm::uvec2 pixel = *s.pixel;
    const glm::dvec2 ndc = (glm::dvec2(pixel) + 0.5) / glm::dvec2(f.target.width(), f.target.height()) * 2.0 - 1.0;
    const glm::dmat4 unproject = glm::inverse(glm::dmat4(f.uniforms->viewProj));
    f.onComplete.push_back([channel = channel_, buffer = s.readback, pixel, ndc, unproject,
                            count = f.scene.objects().count()](FrameStats& stats) {
        buffer->invalidate();
        uint32_t v = kNothing;
        float depth = 0.0f;
        std::memcpy(&v, buffer->mapped(), sizeof v);
        std::memcpy(&depth, static_cast<const uint8_t*>(buffer->mapped()) + sizeof v, sizeof depth);
        PickHit hit{stats.frame, pixel, v < count ? std::optional<uint32_t>(v) : std::nullopt, 0.0};
        hit.depth = depth;
        if (depth > 0.0f) {  // reversed Z: 0 is the clear value, nothing drawn
            const glm::dvec4 p = unproject * glm::dvec4(ndc, double(depth), 1.0);
            hit.point = glm::dvec3(p) / p.w;
        }
        for (const vk::PassTime& p : stats.passes)
            if (p.name == "pick") hit.gpuMs = p.ms;
        channel->answer = hit;
    });
}

}  // namespace vedute::render
