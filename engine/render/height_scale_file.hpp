// The "height_scale" section of a style file: panoramic height scaling
// (render::HeightScaleStyle; applied by shaders/height_scale.glsl).
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

namespace vedute::render {

void parseHeightScaleStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::HeightScaleStyle& h);

}  // namespace vedute::render
