#include "render/cull_pipelines.hpp"

#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

#include "shared_types.h"

namespace vedute::render {

CullPipelines::CullPipelines(vk::Context& ctx, bool subgroup) : subgroupScatter(subgroup) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    layout = vk::createSetLayout(ctx, {{CULL_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_FACE_COMMANDS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_EDGE_COMMANDS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_OBJECT_LOD, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_GROUPS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_PYRAMID, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, cs, nullptr},
                                       {CULL_BINDING_VISIBILITY, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_CLUSTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_CLUSTER_WORK, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_RECEIVERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_DRAW_RANGES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_TILES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
                                       {CULL_BINDING_TILE_SELECTION, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr}});
    pipelineLayout = vk::createPipelineLayout(ctx, {layout.get()}, {{cs, 0, sizeof(uint32_t)}});
    const VkPipelineLayout pl = pipelineLayout.get();
    classify = vk::createComputePipeline(ctx, pl, "cull.comp");
    scan = vk::createComputePipeline(ctx, pl, "cull_scan.comp");
    scatter = vk::createComputePipeline(
        ctx, pl, subgroup && ctx.features().subgroupArithmetic ? "cull_scatter_subgroup.comp" : "cull_scatter.comp");
    clusters = vk::createComputePipeline(ctx, pl, "cull_clusters.comp");
    clusterScan = vk::createComputePipeline(ctx, pl, "cull_cluster_scan.comp");
    clusterScatter = vk::createComputePipeline(ctx, pl, "cull_cluster_scatter.comp");
    mergeCount = vk::createComputePipeline(ctx, pl, "cull_merge_count.comp");
    mergeScan = vk::createComputePipeline(ctx, pl, "cull_merge_scan.comp");
    merge = vk::createComputePipeline(ctx, pl, "cull_merge.comp");
    tiles = vk::createComputePipeline(ctx, pl, "cull_tiles.comp");
}

}  // namespace vedute::render
