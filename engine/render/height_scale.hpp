// Panoramic height scaling (paper section 2) on the CPU: the twin of
// shaders/height_scale.glsl, for the cull reference (and the host-culling
// baseline through it) and the tests. Bodies (ground to eave) are scaled by
// `body`, roofs (above the eave) by `roof`, about each object's ground.
#pragma once

#include "shared_types.h"

namespace vedute::render {

struct HeightScaleStyle;

float scaleHeight(float z, float ground, float eave, float body, float roof);
// o's box and sphere as drawn with the factors (loadObject in cull_common.glsl).
gpu::GpuObject heightScaledBounds(const gpu::GpuObject& o, float body, float roof);
// Sets CULL_FLAG_HEIGHT_SCALE and the factors when a factor is not 1.
void setHeightScale(gpu::CullUniforms& u, const HeightScaleStyle& h);
void setHeightScale(gpu::ShadowUniforms& u, const HeightScaleStyle& h);  // the ground shadows' casters
// True when the style scales heights at all (a factor other than 1).
bool heightScaled(const HeightScaleStyle& h);

}  // namespace vedute::render
