// The "windows" section of a style file: procedural windows on walls
// (render::WindowStyle; drawn by tone.frag).
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

namespace vedute::render {

void parseWindowStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::WindowStyle& w);

}  // namespace vedute::render
