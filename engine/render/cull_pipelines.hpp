// The cull pass's descriptor layout and compute pipelines, made once and
// shared by the CullPass of every scene (CullFramePass and the shadow map's
// cascades each keep one set). llvmpipe compiles a shader's variants per
// pipeline object, at its first dispatch: pipelines made anew for each scene
// compiled (or, with a warm shader cache, loaded) every cull shader again on
// that scene's first frames; shared ones are compiled once, by the first
// scene or the pipeline warm-up (pipeline_warmup.hpp).
#pragma once

#include "vk/handle.hpp"

#include <cstdint>

namespace vedute::vk { class Context; }

namespace vedute::render {

struct CullPipelines {
    // subgroupScatter: rank commands with subgroup arithmetic where the
    // device has it (false: the shared-memory fallback, for tests).
    CullPipelines(vk::Context& ctx, bool subgroupScatter);

    vk::DescriptorSetLayout layout;   // CULL_BINDING_*
    vk::PipelineLayout pipelineLayout;  // the set, and the phase as a push constant
    vk::Pipeline classify, scan, scatter;  // cull.comp, cull_scan.comp, cull_scatter*.comp
    vk::Pipeline clusters, clusterScan, clusterScatter;  // cull_cluster*.comp
    bool subgroupScatter;
    vk::Pipeline mergeCount, mergeScan, merge;  // cull_merge*.comp (merged draws)
    vk::Pipeline tiles;  // cull_tiles.comp (tileset level of detail)
};

}  // namespace vedute::render
