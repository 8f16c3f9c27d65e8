// The frame's passes in order. The list prepares them, records the active
// ones with one memory barrier before each pass derived from what the
// earlier passes wrote and read (FramePass::uses), and wraps each in a
// timestamp pair and a pipeline-statistics query.
#pragma once

#include "render/frame_pass.hpp"

#include <memory>
#include <string_view>

namespace vedute::vk {
class GpuTimer;
class PipelineStats;
}  // namespace vedute::vk

namespace vedute::render {

class PassList {
public:
    void add(std::unique_ptr<FramePass> pass);
    // Swaps the pass of this name (a benchmark baseline); the old one is
    // handed back, for the caller to retire. Throws when there is none.
    std::unique_ptr<FramePass> replace(std::string_view name, std::unique_ptr<FramePass> pass);
    // Puts a pass just before the pass of this name. Throws when there is none.
    void insertBefore(std::string_view name, std::unique_ptr<FramePass> pass);
    bool drawsStrokes() const;  // some pass draws the edges as strokes

    void prepare(FrameContext& f) const;
    void record(FrameContext& f, vk::GpuTimer& timer, vk::PipelineStats& stats) const;

private:
    std::vector<std::unique_ptr<FramePass>> passes_;
};

}  // namespace vedute::render
