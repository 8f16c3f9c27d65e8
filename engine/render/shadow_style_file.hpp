// The "shadows" section of a style file: ground shadows (paper section 7),
// their type, colour, opacity, softness and hatching.
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

namespace vedute::render {

void parseShadowStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::ShadowStyle& s);

}  // namespace vedute::render
