#include "render/tone_pass.hpp"

#include "render/height_scale.hpp"
#include "render/scene_buffers.hpp"
#include "render/style.hpp"
#include "render/wall_coordinates.hpp"
#include "vk/pipeline.hpp"

#include <bit>
#include <cstddef>

namespace vedute::render {

namespace {
// tone.vert's push constants: the scene's colour hint table (SceneBuffers::hintAddress)
// and its object records (floor heights, height-scaling bounds).
struct PushConstants {
    uint32_t hintAddressLo, hintAddressHi;
    uint32_t objectAddressLo, objectAddressHi;
    uint32_t objectCount;
};
constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT;
}  // namespace

uint32_t toneFeaturesOf(const Style& style, const gpu::FrameUniforms& u) {
    uint32_t f = 0;
    if (style.shadowMap.enabled || u.shadowCascades > 0) f |= kToneShadowMap;
    if (style.windows.enabled || u.windowsEnabled != 0) f |= kToneWindows;
    // The style's switch, not the uniforms' strength: a plan view (no fog)
    // of a foggy style draws with the same variant as its perspective views.
    if (style.fog.enabled || u.fogStrength > 0.0f) f |= kToneFog;
    if (style.modelColors.strength > 0.0f || u.hintStrength > 0.0f) f |= kToneHints;
    if (heightScaled(style.heightScale) || u.heightScaled != 0) f |= kToneHeightScale;
    return f;
}

TonePass::TonePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const TargetFormats& formats)
    : phase_(Phase::Main), pipelines_(std::make_shared<Pipelines>()) {
    VkPushConstantRange push{kPushStages, 0, sizeof(PushConstants)};
    pipelines_->formats = formats;
    pipelines_->layout = vk::createPipelineLayout(ctx, {frameLayout}, {push});  // variants: at first use
}

VkPipeline TonePass::Pipelines::variant(vk::Context& ctx, uint32_t features) {
    vk::Pipeline& p = variants.at(features);
    if (p) return p.get();
    // One VkBool32 per feature bit, constant_id = the bit's index.
    std::array<VkBool32, std::popcount(uint32_t(kToneAllFeatures))> on{};
    std::array<VkSpecializationMapEntry, on.size()> entries{};
    for (uint32_t i = 0; i < on.size(); ++i) {
        on[i] = (features >> i) & 1u;
        entries[i] = {i, uint32_t(i * sizeof(VkBool32)), sizeof(VkBool32)};
    }
    const VkSpecializationInfo spec{uint32_t(entries.size()), entries.data(), sizeof on, on.data()};
    vk::GraphicsPipelineDesc d;
    d.layout = layout.get();
    d.vertexShader = "tone.vert";
    d.fragmentShader = "tone.frag";
    d.bindings = {{0, sizeof(FaceVertex), VK_VERTEX_INPUT_RATE_VERTEX},
                  {1, sizeof(WallVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FaceVertex, pos)},
        {1, 0, VK_FORMAT_R8G8B8A8_SNORM, offsetof(FaceVertex, normal)},
        {2, 0, VK_FORMAT_R32_UINT, offsetof(FaceVertex, material)},
        // The same four bytes as the normal, unsigned: w is the colour hint index.
        {3, 0, VK_FORMAT_R8G8B8A8_UINT, offsetof(FaceVertex, normal)},
        // Where the vertex lies along its wall, and the wall's width (procedural windows).
        {4, 1, VK_FORMAT_R16_UNORM, offsetof(WallVertex, along)},
        {5, 1, VK_FORMAT_R16_SFLOAT, offsetof(WallVertex, width)},
    };
    d.cullMode = VK_CULL_MODE_BACK_BIT;  // buildings are closed; ground faces up
    d.colorFormat = formats.color;
    d.depthFormat = formats.depth;
    d.samples = formats.samples;
    d.specialization = &spec;
    p = vk::createGraphicsPipeline(ctx, d);
    return p.get();
}

std::vector<ResourceUse> TonePass::uses(const FrameContext&) const {
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    return {{FrameResource::Draws, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT},
            {FrameResource::Color, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
             VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
            {FrameResource::Depth, tests,
             VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT}};
}

void TonePass::record(FrameContext& f) {
    f.beginRendering();
    const SceneBuffers& scene = f.scene;
    const DrawList& draws = phase_ == Phase::Late ? f.lateFaces : f.faces;
    if (scene.indexCount() > 0 && draws.hasFaces()) {
        const VkPipelineLayout layout = pipelines_->layout.get();
        const uint32_t features =
            f.settings.generalFaceShader || !f.uniforms ? kToneAllFeatures : toneFeaturesOf(f.style, *f.uniforms);
        vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_->variant(f.ctx, features));
        vkCmdBindDescriptorSets(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &f.frameSet, 0, nullptr);
        VkBuffer vbs[2] = {scene.vertexBuffer(), scene.wallBuffer()};
        VkDeviceSize offs[2] = {0, 0};
        vkCmdBindVertexBuffers(f.cmd, 0, 2, vbs, offs);
        vkCmdBindIndexBuffer(f.cmd, scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
        const VkDeviceAddress hints = scene.hintAddress();
        const VkDeviceAddress objects = scene.objects().address();
        PushConstants pc{uint32_t(hints), uint32_t(hints >> 32), uint32_t(objects), uint32_t(objects >> 32),
                         scene.objects().count()};
        vkCmdPushConstants(f.cmd, layout, kPushStages, 0, sizeof pc, &pc);
        draws.recordFaces(f.cmd);
    }
    f.endRendering();
}

}  // namespace vedute::render
