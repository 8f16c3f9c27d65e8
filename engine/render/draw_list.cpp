#include "render/draw_list.hpp"

namespace vedute::render {

void DrawList::recordFaces(VkCommandBuffer cmd) const {
    for (const VkDrawIndexedIndirectCommand& c : faces)
        vkCmdDrawIndexed(cmd, c.indexCount, c.instanceCount, c.firstIndex, c.vertexOffset, c.firstInstance);
    if (indirectFaces)
        vkCmdDrawIndexedIndirectCount(cmd, indirectFaces.commands, indirectFaces.offset, indirectFaces.count,
                                      indirectFaces.countOffset, indirectFaces.maxDraws,
                                      sizeof(VkDrawIndexedIndirectCommand));
}

void DrawList::recordEdges(VkCommandBuffer cmd) const {
    for (const VkDrawIndirectCommand& c : edges)
        vkCmdDraw(cmd, c.vertexCount, c.instanceCount, c.firstVertex, c.firstInstance);
    if (indirectEdges)
        vkCmdDrawIndirectCount(cmd, indirectEdges.commands, indirectEdges.offset, indirectEdges.count,
                               indirectEdges.countOffset, indirectEdges.maxDraws, sizeof(VkDrawIndirectCommand));
}

}  // namespace vedute::render
