#include "render/height_scale.hpp"

#include "render/style.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

namespace vedute::render {

float scaleHeight(float z, float ground, float eave, float body, float roof) {
    const float e = std::max(eave, ground);
    return ground + (std::min(z, e) - ground) * body + std::max(z - e, 0.0f) * roof;
}

gpu::GpuObject heightScaledBounds(const gpu::GpuObject& in, float body, float roof) {
    gpu::GpuObject o = in;
    o.boxMin.z = scaleHeight(o.boxMin.z, o.ground, o.eave, body, roof);
    o.boxMax.z = scaleHeight(o.boxMax.z, o.ground, o.eave, body, roof);
    const glm::vec3 c = 0.5f * (o.boxMin + o.boxMax);
    o.sphere = glm::vec4(c, glm::length(o.boxMax - c));
    return o;
}

bool heightScaled(const HeightScaleStyle& h) { return h.body != 1.0f || h.roof != 1.0f; }

void setHeightScale(gpu::ShadowUniforms& u, const HeightScaleStyle& h) {
    if (!heightScaled(h)) return;
    u.heightScaled = 1u;
    u.bodyScale = h.body;
    u.roofScale = h.roof;
}

void setHeightScale(gpu::CullUniforms& u, const HeightScaleStyle& h) {
    if (!heightScaled(h)) return;
    u.flags |= CULL_FLAG_HEIGHT_SCALE;
    u.bodyScale = h.body;
    u.roofScale = h.roof;
}

}  // namespace vedute::render
