#include "render/cull_reference.hpp"

#include "render/tile_selection.hpp"

#include "render/camera.hpp"
#include "render/height_scale.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace vedute::render {

std::array<glm::vec4, 6> frustumPlanes(const glm::mat4& m) {
    auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    std::array<glm::vec4, 6> p = {row(3) + row(0), row(3) - row(0), row(3) + row(1),
                                  row(3) - row(1), row(2),          row(3) - row(2)};
    for (auto& q : p) q /= glm::length(glm::vec3(q));
    return p;
}

gpu::CullUniforms cullUniforms(const Camera& cam, uint32_t width, uint32_t height, const EdgeLodStyle& lod,
                               uint32_t objectCount, bool frustum, bool deterministic, float strokeReach,
                               float maxTilt, float strokeReachMetres) {
    gpu::CullUniforms u{};
    auto planes = frustumPlanes(cam.viewProjection(float(width) / float(height)));
    for (int i = 0; i < 6; ++i) u.planes[i] = planes[i];
    float scale = cam.orthographic ? float(height) / cam.orthoHeight
                                   : 0.5f * float(height) / std::tan(0.5f * glm::radians(cam.fovYDeg));
    u.eye = cam.eye;
    u.pixelsPerMetre = scale;
    u.lodFullPx = lod.fullPx;
    u.lodMiddlePx = lod.middlePx;
    u.lodFadePx = lod.fadePx;
    u.maxEdgeDistance = lod.maxDistance;
    u.generalizeDistance = lod.generalizeDistance;
    u.landmarkMargin = lod.landmarkMargin;
    u.strokeReachPx = strokeReach;
    u.sinMaxTilt = std::sin(glm::radians(std::min(maxTilt, 89.0f)));
    u.strokeReachM = strokeReachMetres;
    u.maxScreenSpaceError = kDefaultMaxScreenSpaceError;
    uint32_t flags = 0;
    if (frustum) flags |= CULL_FLAG_FRUSTUM;
    if (lod.enabled) flags |= CULL_FLAG_EDGE_LOD;
    if (lod.enabled && lod.tierByEdge) flags |= CULL_FLAG_EDGE_TIERS;
    if (cam.orthographic) flags |= CULL_FLAG_ORTHO;
    if (deterministic) flags |= CULL_FLAG_DETERMINISTIC;
    u.objectCount = objectCount;
    u.flags = flags;
    u.viewProj = cam.viewProjection(float(width) / float(height));
    return u;
}

void cropToWindow(gpu::CullUniforms& u, const Camera& cam, const ImageWindow& window) {
    if (window.whole()) return;
    u.viewProj = windowViewProjection(cam, window);
    auto planes = frustumPlanes(u.viewProj);
    for (int i = 0; i < 6; ++i) u.planes[i] = planes[i];
}

void setOcclusion(gpu::CullUniforms& u, const Camera& cam, uint32_t height, const EdgeStyle& e, uint32_t pyramidWidth,
                  uint32_t pyramidHeight, uint32_t pyramidLevels) {
    u.flags |= CULL_FLAG_OCCLUSION;
    u.viewDir = cam.forward();
    u.pyramidLevels = pyramidLevels;
    float fraction = 0.0f, metres = 0.0f;
    if (e.enabled) {
        // bias = depth_bias x distance + (half width px + 1) x pixel size x slope x slope_bias,
        // slope clamped to 4 (edge_expand.glsl); half width in metres for world-unit strokes.
        const float slope = 4.0f * e.slopeBias;
        float halfPx = 0.0f;
        for (const auto& k : e.classes) halfPx = std::max(halfPx, 0.5f * k.width * (1.0f + e.widthSpread));
        if (e.worldUnits) halfPx = 0.0f;
        const float halfM = strokeReachM(e);
        if (cam.orthographic) {
            const float pixel = cam.orthoHeight / float(height);
            metres = e.depthBias * cam.orthoHeight + ((halfPx + 1.0f) * pixel + halfM) * slope;
        } else {
            fraction = e.depthBias + (halfPx + 1.0f) * slope / u.pixelsPerMetre;
            metres = halfM * slope;
        }
    }
    // 1% more than the largest pull, for the float rounding of both sides.
    u.depthSlack = fraction * 1.01f + 1e-5f;
    u.depthSlackM = metres * 1.01f;
    u.pyramidSize = glm::vec2(float(pyramidWidth), float(pyramidHeight));
}

float strokeReachPx(const EdgeStyle& e) {
    if (!e.enabled) return 0.0f;
    float width = 0.0f;
    for (const auto& k : e.classes) width = std::max(width, k.width * (1.0f + e.widthSpread));
    if (e.worldUnits) width = 0.0f;  // in metres: strokeReachM
    float over = e.relativeLength ? 0.0f : std::max(0.0f, e.overshoot.mean + e.overshoot.spread);
    return 0.5f * width + over + 2.0f;
}

float strokeReachM(const EdgeStyle& e) {
    if (!e.enabled || !e.worldUnits) return 0.0f;
    float width = 0.0f;
    for (const auto& k : e.classes) width = std::max(width, k.width * (1.0f + e.widthSpread));
    return 0.5f * width;
}

float maxTiltDeg(const EdgeStyle& e) {
    if (!e.enabled) return 0.0f;
    // The reach is radius x sin(tilt). A relative overshoot o reaches o x the
    // edge length <= o x 2 radius: fold it in as the tilt with sin = 2o.
    float s = std::sin(glm::radians(std::min(std::abs(e.tiltDeg.mean) + e.tiltDeg.spread, 89.0f)));
    if (e.relativeLength) s += 2.0f * std::max(0.0f, e.overshoot.mean + e.overshoot.spread);
    return glm::degrees(std::asin(std::min(s, 0.999f)));
}

float lodPixels(const gpu::GpuObject& o, const gpu::CullUniforms& u) {
    const bool ortho = (u.flags & CULL_FLAG_ORTHO) != 0;
    const float dist = ortho ? 1.0f : std::max(glm::length(glm::vec3(o.sphere) - u.eye), 1e-3f);
    if (o.flags & OBJECT_FLAG_TREES)
        return float(TREE_LOD_SIZE) * u.pixelsPerMetre / (ortho ? 1.0f : std::max(dist - o.sphere.w, 1.0f));
    return 2.0f * o.sphere.w * u.pixelsPerMetre / dist;
}

bool treesTooSmall(const gpu::GpuObject& o, const gpu::CullUniforms& u) {
    return (o.flags & OBJECT_FLAG_TREES) != 0 && (u.flags & CULL_FLAG_EDGE_LOD) != 0 &&
           lodPixels(o, u) < float(TREE_MIN_PX);
}

bool patchFar(const gpu::GpuObject& o, const gpu::CullUniforms& u, bool* borderline) {
    auto near = [&](float a, float b) {
        if (borderline && std::abs(a - b) < 1e-3f * std::max(b, 1e-3f)) *borderline = true;
    };
    const float d = glm::length(o.patchCentre - u.eye);
    bool far = false;
    if (u.generalizeDistance > 0.0f) {
        near(d, u.generalizeDistance);
        far = d > u.generalizeDistance;
    }
    if (u.generalizeBelowPx > 0.0f) {
        const bool ortho = (u.flags & CULL_FLAG_ORTHO) != 0;
        const float px = 2.0f * o.patchRadius * u.pixelsPerMetre / (ortho ? 1.0f : std::max(d, 1e-3f));
        near(px, u.generalizeBelowPx);
        far = far || px < u.generalizeBelowPx;
    }
    return far;
}

bool coarseFaces(const gpu::GpuObject& o, const gpu::GpuObject& whole, const gpu::CullUniforms& u, bool* borderline) {
    if (u.coarseBelowPx <= 0.0f || (o.flags & OBJECT_FLAG_LANDMARK)) return false;
    // Coarse forms leave out faces looking down at the object's ground: not from below it.
    const bool ortho = (u.flags & CULL_FLAG_ORTHO) != 0;
    if (borderline && !ortho && std::abs(u.eye.z - whole.ground) < 1e-3f) *borderline = true;
    if (!ortho && u.eye.z <= whole.ground) return false;
    const float px = lodPixels(whole, u);
    if (borderline && std::abs(px - u.coarseBelowPx) < 1e-3f * u.coarseBelowPx) *borderline = true;
    return px < u.coarseBelowPx;
}

namespace {

// cull.comp's test of `stored`, whose edge LOD and shadow base are those of
// `storedWhole` (its object's record for a part, else itself).
CullResult cullWithObject(const gpu::GpuObject& stored, const gpu::GpuObject& storedWhole, const gpu::CullUniforms& u) {
    const bool scaled = (u.flags & CULL_FLAG_HEIGHT_SCALE) != 0;
    const gpu::GpuObject o = scaled ? heightScaledBounds(stored, u.bodyScale, u.roofScale) : stored;
    const gpu::GpuObject w = scaled ? heightScaledBounds(storedWhole, u.bodyScale, u.roofScale) : storedWhole;
    CullResult r;
    if (o.flags & OBJECT_FLAG_SPLIT) return r;
    const uint32_t flags = u.flags;
    const bool landmark = (o.flags & OBJECT_FLAG_LANDMARK) != 0;
    const glm::vec3 c(o.sphere);
    const float eps = 1e-3f * std::max(1.0f, o.sphere.w);
    const bool prism = (o.flags & OBJECT_FLAG_GENERALIZED) != 0;
    if ((u.generalizeDistance > 0.0f || u.generalizeBelowPx > 0.0f) && (o.flags & OBJECT_FLAG_IN_PATCH)) {
        bool far = patchFar(o, u, &r.borderline);
        if (prism ? !far : (far && !landmark)) return r;
    } else if (prism) {
        return r;
    }
    if ((o.flags & OBJECT_FLAG_TREES) && (u.flags & CULL_FLAG_EDGE_LOD)) {
        if (std::abs(lodPixels(o, u) - float(TREE_MIN_PX)) < 1e-3f * float(TREE_MIN_PX)) r.borderline = true;
        if (treesTooSmall(o, u)) return r;
    }
    if (flags & CULL_FLAG_FRUSTUM) {
        const float dist0 = (flags & CULL_FLAG_ORTHO) ? 1.0f : std::max(glm::length(c - u.eye), 1e-3f);
        const float reach = u.strokeReachPx * dist0 / u.pixelsPerMetre + o.sphere.w * u.sinMaxTilt + u.strokeReachM;
        // Ground shadows: the bounds and their sphere hold the object's shadow (cull_common.glsl).
        glm::vec3 lo = o.boxMin, hi = o.boxMax;
        glm::vec4 sphere = o.sphere;
        if (u.shadows == CULL_SHADOWS_ON) {
            const float h = std::max(hi.z - std::min(w.boxMin.z, lo.z), 0.0f);
            const glm::vec2 d = u.shadowOffsetPerMetre * h;
            const float p = u.shadowPenumbraPerMetre * h;
            lo = glm::vec3(glm::vec2(lo) + glm::min(d, glm::vec2(0.0f)) - glm::vec2(p), lo.z);
            hi = glm::vec3(glm::vec2(hi) + glm::max(d, glm::vec2(0.0f)) + glm::vec2(p), hi.z);
            const glm::vec3 centre = 0.5f * (lo + hi);
            sphere = glm::vec4(centre, glm::length(hi - centre));
        }
        lo -= glm::vec3(reach);
        hi += glm::vec3(reach);
        const glm::vec3 sc(sphere);
        const float radius = sphere.w + reach + (landmark ? u.landmarkMargin : 0.0f);
        bool inside = true;
        for (int i = 0; i < 6; ++i) {
            float d = glm::dot(glm::vec3(u.planes[i]), sc) + u.planes[i].w + radius;
            if (std::abs(d) < eps) r.borderline = true;
            if (d < 0.0f) inside = false;
        }
        if (!landmark) {
            for (int i = 0; i < 6; ++i) {
                glm::vec3 n(u.planes[i]);
                glm::vec3 p(n.x >= 0 ? hi.x : lo.x, n.y >= 0 ? hi.y : lo.y, n.z >= 0 ? hi.z : lo.z);
                float d = glm::dot(n, p) + u.planes[i].w;
                if (std::abs(d) < eps) r.borderline = true;
                if (d < 0.0f) inside = false;
            }
        }
        if (!inside) return r;
    }
    r.visible = true;
    r.tier = TIER_FULL;
    if ((flags & CULL_FLAG_EDGE_LOD) && !landmark) {
        const bool ortho = (flags & CULL_FLAG_ORTHO) != 0;
        const bool perEdge = (flags & CULL_FLAG_EDGE_TIERS) != 0;  // the bound any edge can reach (cull_common.glsl)
        // Per-object tiers measure a part as its object; per-edge ones by its own sphere.
        const gpu::GpuObject& m = perEdge ? o : w;
        float dist = ortho ? 1.0f : std::max(glm::length(glm::vec3(m.sphere) - u.eye), 1e-3f);
        float px = perEdge ? edgePixelsBound(m, u) : lodPixels(m, u);
        if (perEdge && !ortho) dist = std::max(dist - m.sphere.w, 1e-3f);
        auto near = [&](float a, float b) { return std::abs(a - b) < 1e-3f * std::max(1.0f, b); };
        if (near(px, u.lodFullPx) || near(px, u.lodMiddlePx) ||
            (u.maxEdgeDistance > 0 && near(dist, u.maxEdgeDistance)))
            r.borderline = true;
        if (u.maxEdgeDistance > 0.0f && !ortho && dist > u.maxEdgeDistance) r.tier = TIER_CULLED;
        else if (px >= u.lodFullPx) r.tier = TIER_FULL;
        else if (px >= u.lodMiddlePx) r.tier = TIER_MIDDLE;
        else r.tier = TIER_CULLED;
        r.perEdge = perEdge && r.tier != TIER_CULLED;
    }
    r.coarse = coarseFaces(o, w, u, &r.borderline);
    return r;
}

}  // namespace

CullResult cullObject(const gpu::GpuObject& o, const gpu::CullUniforms& u) { return cullWithObject(o, o, u); }

CullResult cullRecord(std::span<const gpu::GpuObject> records, uint32_t i, const gpu::CullUniforms& u) {
    const gpu::GpuObject& o = records[i];
    const bool part = (o.flags & OBJECT_FLAG_PART) != 0 && o.identity < records.size();
    return cullWithObject(o, part ? records[o.identity] : o, u);
}

float edgePixelsBound(const gpu::GpuObject& o, const gpu::CullUniforms& u) {
    const float r = o.sphere.w;
    if (u.flags & CULL_FLAG_ORTHO) return 2.0f * r * u.pixelsPerMetre;
    const float z = (u.viewProj * glm::vec4(glm::vec3(o.sphere), 1.0f)).w;  // depth along the view axis
    const float l = glm::length(glm::vec3(o.sphere) - u.eye);
    if (z <= r * 1.001f + 1e-3f) return 1e30f;
    return 2.0f * u.pixelsPerMetre * r * std::sqrt(std::max(l * l - r * r, 0.0f)) / (z * z - r * r);
}

float projectedLength(glm::vec3 p0, glm::vec3 p1, const glm::mat4& viewProj, glm::vec2 viewport) {
    glm::vec4 c0 = viewProj * glm::vec4(p0, 1.0f), c1 = viewProj * glm::vec4(p1, 1.0f);
    const float d0 = c0.w - c0.z, d1 = c1.w - c1.z;  // reversed Z: visible where z <= w
    if (d0 < 0.0f && d1 < 0.0f) return 0.0f;
    if (d0 < 0.0f) c0 = glm::mix(c0, c1, d0 / (d0 - d1));
    if (d1 < 0.0f) c1 = glm::mix(c1, c0, d1 / (d1 - d0));
    if (c0.w <= 1e-6f || c1.w <= 1e-6f) return 0.0f;
    return glm::length((glm::vec2(c1) / c1.w - glm::vec2(c0) / c0.w) * 0.5f * viewport);
}

EdgeTierResult edgeTier(const gpu::GpuEdge& e, const gpu::GpuObject& o, const gpu::CullUniforms& u, glm::vec2 viewport) {
    glm::vec3 p0 = e.p0, p1 = e.p1;
    if (u.flags & CULL_FLAG_HEIGHT_SCALE) {  // as scaleEdge() in edge_expand.glsl
        p0.z = scaleHeight(p0.z, o.ground, o.eave, u.bodyScale, u.roofScale);
        p1.z = scaleHeight(p1.z, o.ground, o.eave, u.bodyScale, u.roofScale);
    }
    auto near = [](float a, float b) { return std::abs(a - b) < 1e-3f * std::max(1.0f, b); };
    EdgeTierResult r;
    const bool ortho = (u.flags & CULL_FLAG_ORTHO) != 0;
    const float dist = std::max(glm::length(0.5f * (p0 + p1) - u.eye), 1e-3f);
    const float maxDist = u.maxEdgeDistance;
    if (maxDist > 0.0f && !ortho && near(dist, maxDist)) r.borderline = true;
    if (maxDist > 0.0f && !ortho && dist > maxDist) return r;
    r.px = projectedLength(p0, p1, u.viewProj, viewport);
    r.fade = glm::clamp((r.px - u.lodMiddlePx) / std::max(u.lodFadePx, 1e-3f), 0.0f, 1.0f);
    if (near(r.px, u.lodFullPx) || near(r.px, u.lodMiddlePx)) r.borderline = true;
    r.tier = r.px >= u.lodFullPx ? TIER_FULL : r.px >= u.lodMiddlePx ? TIER_MIDDLE : TIER_CULLED;
    return r;
}

EdgeTierResult drawnEdgeTier(const gpu::GpuEdge& e, const gpu::GpuObject& o, const gpu::CullUniforms& u,
                             const CullResult& c, glm::vec2 viewport) {
    EdgeTierResult r;
    r.borderline = c.borderline;
    if (!c.visible || o.edgeCount == 0 || c.tier == TIER_CULLED) return r;
    if (!c.perEdge) {
        r.tier = c.tier;
        return r;
    }
    const gpu::GpuObject drawn = (u.flags & CULL_FLAG_HEIGHT_SCALE) ? heightScaledBounds(o, u.bodyScale, u.roofScale) : o;
    r = edgeTier(e, drawn, u, viewport);
    r.borderline = r.borderline || c.borderline;
    return r;
}

std::vector<std::pair<uint32_t, uint32_t>> mergedRuns(std::span<const DrawnRange> drawn) {
    std::vector<std::pair<uint32_t, uint32_t>> runs;
    uint32_t group = 0, key = 0;
    for (const DrawnRange& d : drawn) {
        const uint32_t g = d.position / CULL_GROUP_SIZE;
        if (!runs.empty() && g == group && key == d.key && runs.back().first + runs.back().second == d.first)
            runs.back().second += d.count;
        else
            runs.emplace_back(d.first, d.count);
        group = g;
        key = d.key;
    }
    return runs;
}

}  // namespace vedute::render
