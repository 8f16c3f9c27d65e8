// The edge shaders' push constants (shaders/edge_common.glsl), shared by the
// quad path (edge_pass.cpp) and the compute stroke path, which pushes them
// as the quad path does.
#pragma once

#include <cstdint>

namespace vedute::render {

struct EdgePushConstants {
    uint32_t addressLo, addressHi;  // the edge buffer
    uint32_t lodLo, lodHi;          // the cull pass's per-object LOD words
    uint32_t firstEdge;
    uint32_t hiddenPass;
    uint32_t useLod;
    uint32_t objectCount;
    uint32_t objectLo, objectHi;  // the scene's object records (height scaling)
};
static_assert(sizeof(EdgePushConstants) == 40);

}  // namespace vedute::render
