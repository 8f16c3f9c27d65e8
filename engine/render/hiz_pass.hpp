// The depth pyramid of the early faces (two-phase occlusion culling), built
// between the early and late phases; one pyramid per target size, replaced
// (and the old one retired) when the target changes.
#pragma once

#include "render/frame_pass.hpp"

#include <memory>

namespace vedute::render {

class HiZPass final : public FramePass {
public:
    HiZPass();
    ~HiZPass() override;
    const char* name() const override { return "hiz"; }
    void prepare(FrameContext& f) override;
    bool active(const FrameContext& f) const override { return f.occlusion; }
    std::vector<ResourceUse> uses(const FrameContext& f) const override;
    void record(FrameContext& f) override;

private:
    std::unique_ptr<DepthPyramid> pyramid_;
    uint64_t targetId_ = 0;
};

}  // namespace vedute::render
