// Benchmark baselines (issue 6b) for where the stroke quads come from: the
// same quads from the same draw lists as the engine's vertex-pulled edge
// pass, fed two other ways. ExpandedEdgePass reads a pre-expanded vertex
// buffer (each edge stored six times; the scene must be built with
// SceneBuffers' expandedEdges); GeometryEdgePass expands each edge in a
// geometry shader (edge.geom, one invocation per edge emitting a 4-vertex
// strip; needs the geometryShader device feature). Both take the place of
// the frame's "edges" pass.
#pragma once

#include "render/edge_pass.hpp"

namespace vedute::baselines {

class ExpandedEdgePass final : public render::EdgePass {
public:
    ExpandedEdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const render::TargetFormats& formats);

protected:
    void bindSource(VkCommandBuffer cmd, const render::EdgeBuffer& edges) const override;
};

class GeometryEdgePass final : public render::EdgePass {
public:
    // Throws a one-line error on a device without geometry shaders.
    GeometryEdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout, const render::TargetFormats& formats);
};

}  // namespace vedute::baselines
