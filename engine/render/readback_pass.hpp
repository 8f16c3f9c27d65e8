// The last step of an offscreen frame: the resolved colour copied to the
// target's host-visible read-back buffer.
#pragma once

#include "render/frame_pass.hpp"

namespace vedute::render {

class ReadbackPass final : public FramePass {
public:
    const char* name() const override { return "readback"; }
    bool pipelineStatistics() const override { return false; }  // a copy: nothing to count
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;
};

}  // namespace vedute::render
