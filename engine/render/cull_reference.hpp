// The cull pass's math on the CPU: frustum planes from a view-projection
// matrix, the per-object test and the edge LOD tier. The GPU pass gets its
// uniforms from here, and tests compare its read-backs against it.
#pragma once

#include "render/style.hpp"
#include "shared_types.h"

#include <array>
#include <span>
#include <utility>
#include <vector>

namespace vedute::render {

struct Camera;
struct ImageWindow;

// Planes (xyz normal pointing inside, w offset) of a Vulkan clip volume
// (0 <= z <= w), normalized.
std::array<glm::vec4, 6> frustumPlanes(const glm::mat4& viewProj);

// cull_common.glsl's lodPixels(): the projected size an object's LOD is
// measured by (its sphere's diameter; for a group of trees one tree's size at
// the group's nearest point).
float lodPixels(const gpu::GpuObject& o, const gpu::CullUniforms& u);
// cull_common.glsl's patchFar(): whether o's patch is drawn as its prism
// (beyond generalizeDistance, or a projected diameter below
// generalizeBelowPx); borderline: within rounding of either threshold.
bool patchFar(const gpu::GpuObject& o, const gpu::CullUniforms& u, bool* borderline = nullptr);
// cull_common.glsl's faceRange() choice for a drawn record whose whole
// object (a part's: its object's) is `whole`.
bool coarseFaces(const gpu::GpuObject& o, const gpu::GpuObject& whole, const gpu::CullUniforms& u,
                 bool* borderline = nullptr);
// cull.comp's rule that leaves out a group of trees too small to see (with
// CULL_FLAG_EDGE_LOD: LOD on).
bool treesTooSmall(const gpu::GpuObject& o, const gpu::CullUniforms& u);

// strokeReachPx / maxTiltDeg: how far the style's strokes reach past an
// object's bounds on screen (see strokeReachPx()).
gpu::CullUniforms cullUniforms(const Camera& cam, uint32_t width, uint32_t height, const EdgeLodStyle& lod,
                               uint32_t objectCount, bool frustum, bool deterministic = true,
                               float strokeReachPx = 0.0f, float maxTiltDeg = 0.0f, float strokeReachM = 0.0f);
// For a window of a larger image (render/image_window.hpp; u made for the
// whole image): the window's frustum and view-projection. Pixel scale and LOD
// stay the whole image's. Nothing changes for the whole image.
void cropToWindow(gpu::CullUniforms& u, const Camera& cam, const ImageWindow& window);
// Pixels a stroke of this style can extend beyond its edge's endpoints and
// line: half its width plus the largest overshoot, plus one for rounding.
float strokeReachPx(const EdgeStyle& e);
float strokeReachM(const EdgeStyle& e);  // half the widest world-unit stroke
float maxTiltDeg(const EdgeStyle& e);

// Fills the occlusion fields of u (CULL_FLAG_OCCLUSION, view-projection
// slack, pyramid size). The slack is how far the edge pass pulls stroke
// endpoints toward the eye (see edge_pass.hpp), at its largest, so an
// object judged hidden never has a stroke that wins the depth test; the
// bounds it pulls are already grown by the strokes' reach (overshoot).
void setOcclusion(gpu::CullUniforms& u, const Camera& cam, uint32_t height, const EdgeStyle& e, uint32_t pyramidWidth,
                  uint32_t pyramidHeight, uint32_t pyramidLevels);

struct CullResult {
    bool visible = false;
    uint32_t tier = TIER_CULLED;  // edge tier when visible
    // True when a bound lies within `eps` of a plane or a tier threshold:
    // float rounding may put the GPU on the other side.
    bool borderline = false;
    // CULL_FLAG_EDGE_TIERS: the edge shader picks each edge's tier (edgeTier());
    // `tier` is the best one the object's edges can reach.
    bool perEdge = false;
    // Geometry LOD (CullUniforms::coarseBelowPx): it draws its coarse index
    // range (GpuObject::coarseFirstIndex / coarseIndexCount).
    bool coarse = false;
};
// An object's record on its own (not a part).
CullResult cullObject(const gpu::GpuObject& o, const gpu::CullUniforms& u);
// Record i of objectRecords(): a split object is never drawn; a part is
// tested by its own bounds and measured (edge LOD, shadow base) as its object.
CullResult cullRecord(std::span<const gpu::GpuObject> records, uint32_t i, const gpu::CullUniforms& u);

// cull_common.glsl's edgePixelsBound(): the longest projected length (px) an
// edge inside o's sphere can have (its projected ellipse's major axis).
float edgePixelsBound(const gpu::GpuObject& o, const gpu::CullUniforms& u);

// Per-edge LOD (edge_expand.glsl's edgeTier(), paper section 5): the tier
// and fade of edge e of object o from its projected length (height-scaled
// as drawn, both endpoints projected, clipped to the near plane) and its
// midpoint's distance, with u's thresholds, on a viewport of this size.
// Borderline: within eps of a threshold.
struct EdgeTierResult {
    uint32_t tier = TIER_CULLED;
    float fade = 0.0f;
    float px = 0.0f;  // its projected length
    bool borderline = false;
};
float projectedLength(glm::vec3 p0, glm::vec3 p1, const glm::mat4& viewProj, glm::vec2 viewport);
EdgeTierResult edgeTier(const gpu::GpuEdge& e, const gpu::GpuObject& o, const gpu::CullUniforms& u, glm::vec2 viewport);
// The tier edge e of o is drawn with, all told, given c = cullObject(o, u):
// none when its object is culled, the object's tier unless it is marked per
// edge, else edgeTier().
EdgeTierResult drawnEdgeTier(const gpu::GpuEdge& e, const gpu::GpuObject& o, const gpu::CullUniforms& u,
                             const CullResult& c, glm::vec2 viewport);

// Merged draws (cull_merge.glsl): a drawn record's range as its command
// emitted it (faces: firstIndex, indexCount; edges: firstVertex,
// vertexCount), its position in the phase's object dispatch (the object
// index; hierarchical: its place among the listed objects), and for edges
// CULL_MERGE_EDGE_KEY of its LOD word (faces: 0).
struct DrawnRange {
    uint32_t position = 0, first = 0, count = 0, key = 0;
};
// The (first, count) draws the merge step makes of `drawn` (in position
// order): a record joins the run before it when its range starts where the
// run's ends, its key is the run's, and both lie in one workgroup of
// CULL_GROUP_SIZE positions.
std::vector<std::pair<uint32_t, uint32_t>> mergedRuns(std::span<const DrawnRange> drawn);

}  // namespace vedute::render
