// The "light" section of a style file: a direction in the world or
// relative to the camera (azimuth, elevation), a named preset ("upper_left"
// of the image, for static maps), or the sun for a date, time and place.
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

namespace vedute::render {

void parseLightStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::LightStyle& l);

}  // namespace vedute::render
