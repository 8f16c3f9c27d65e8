// Ground shadows' numbers on the host (paper section 7): where a point's
// shadow falls for the style's light, the shadow pass's uniforms, and how
// far the cull pass grows each object's bounds so culling keeps a shadow
// whose caster is out of view. One place, so the pass, the culling and the
// tests agree.
#pragma once

#include "render/style.hpp"
#include "shared_types.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vedute::render {

struct Camera;

// Lights lower than this cast shadows as if at this elevation: shadows stay
// finite (at most 11.4 m per metre of height).
inline constexpr float kMinShadowElevationDeg = 5.0f;

// Where on the ground a point h metres above its object's base casts its
// shadow: its foot plus h x this (the ground part of -L / L.z, with the
// elevation clamped as above). towardLight: the unit vector toward the light.
glm::vec2 shadowOffsetPerMetre(glm::vec3 towardLight);
// Soft shadows: the penumbra's width per metre of height of the casting
// point (the distance along the light ray times the light's angular
// diameter); 0 for the other types.
float shadowPenumbraPerMetre(const ShadowStyle& s, glm::vec3 towardLight);

// The shadow pass's constants for a frame; source: what its draws' vertices
// and instances are (SHADOW_SOURCE_*).
gpu::ShadowUniforms shadowUniforms(const ShadowStyle& s, glm::vec3 towardLight, const Camera& cam, uint32_t source);

// Grows the cull bounds by each object's shadow when the style draws shadows
// (CullUniforms' shadow row); leaves u as it is otherwise.
void setShadowReach(gpu::CullUniforms& u, const ShadowStyle& s, glm::vec3 towardLight);

}  // namespace vedute::render
