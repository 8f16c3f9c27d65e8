#include "baselines/edge_sources.hpp"

#include "core/error.hpp"
#include "render/edge_buffer.hpp"
#include "vk/context.hpp"

#include <cstddef>

namespace vedute::baselines {

namespace {

render::EdgeShaders expandedShaders() {
    render::EdgeShaders s;
    s.vertexShader = "edge_expanded.vert";
    s.bindings = {{0, sizeof(gpu::GpuEdge), VK_VERTEX_INPUT_RATE_VERTEX}};
    s.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::GpuEdge, p0)},
                    {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::GpuEdge, p1)},
                    {2, 0, VK_FORMAT_R32G32B32A32_UINT, offsetof(gpu::GpuEdge, n0)}};
    return s;
}

render::EdgeShaders geometryShaders(const vk::Context& ctx) {
    if (!ctx.features().geometryShader)
        throw Error("the geometry-shader edge baseline needs the geometryShader feature, which " + ctx.deviceName() +
                    " does not support");
    // Same commands as the pulled path: 6 vertices per edge make one
    // 6-vertex primitive (see edge_gs.vert), one GS invocation per edge.
    render::EdgeShaders s;
    s.vertexShader = "edge_gs.vert";
    s.geometryShader = "edge.geom";
    s.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY;
    return s;
}

}  // namespace

ExpandedEdgePass::ExpandedEdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout,
                                   const render::TargetFormats& formats)
    : EdgePass(ctx, frameLayout, formats, expandedShaders()) {}

void ExpandedEdgePass::bindSource(VkCommandBuffer cmd, const render::EdgeBuffer& edges) const {
    VkBuffer vb = edges.expandedVertices();
    if (!vb) throw Error("edge pass: the pre-expanded edge buffer was not built for this scene");
    VkDeviceSize off = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &off);
}

GeometryEdgePass::GeometryEdgePass(vk::Context& ctx, VkDescriptorSetLayout frameLayout,
                                   const render::TargetFormats& formats)
    : EdgePass(ctx, frameLayout, formats, geometryShaders(ctx)) {}

}  // namespace vedute::baselines
