// The "light" section of a style file: a direction in the world or
// relative to the camera (azimuth, elevation), a named preset ("upper_left"
// of the image, for static maps), or the sun for a date, time and place.
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

#include <vector>

namespace vedute::render {

void parseLightStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::LightStyle& l);

// The named lights "preset" accepts, in order (the viewer's panel lists them).
struct NamedLight {
    const char* name;
    LightStyle light;
};
std::vector<NamedLight> lightPresets();

}  // namespace vedute::render
