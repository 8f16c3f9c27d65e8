// The "shadow_map" section of a style file (render::ShadowMapStyle).
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

namespace vedute::render {

void parseShadowMapStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::ShadowMapStyle& s);

}  // namespace vedute::render
