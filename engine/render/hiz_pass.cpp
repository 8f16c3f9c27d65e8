#include "render/hiz_pass.hpp"

#include "render/depth_pyramid.hpp"
#include "render/offscreen_target.hpp"
#include "vk/deletion_queue.hpp"

namespace vedute::render {

HiZPass::HiZPass() = default;
HiZPass::~HiZPass() = default;

void HiZPass::prepare(FrameContext& f) {
    if (!f.occlusion) return;
    if (!pyramid_ || targetId_ != f.target.id()) {
        f.retireUnused(std::move(pyramid_));
        pyramid_ = std::make_unique<DepthPyramid>(f.ctx, f.target.depth());
        targetId_ = f.target.id();
    }
    f.pyramid = pyramid_.get();
}

std::vector<ResourceUse> HiZPass::uses(const FrameContext&) const {
    // The depth attachment becomes a sampled image inside the build (its
    // layout transitions there); the pyramid is written in compute.
    return {{FrameResource::Depth, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
            {FrameResource::Pyramid, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
             VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT}};
}

void HiZPass::record(FrameContext& f) { pyramid_->build(f.cmd); }

}  // namespace vedute::render
