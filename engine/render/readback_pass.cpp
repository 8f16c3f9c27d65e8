#include "render/readback_pass.hpp"

#include "render/offscreen_target.hpp"

namespace vedute::render {

std::vector<ResourceUse> ReadbackPass::uses(const FrameContext&) const {
    return {{FrameResource::Color, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}};
}

void ReadbackPass::record(FrameContext& f) { f.target.copyToReadback(f.cmd); }

}  // namespace vedute::render
