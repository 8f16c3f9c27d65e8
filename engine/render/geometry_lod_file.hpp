// The "geometry_lod" section of a style file: coarse meshes and
// generalization by projected size (render::GeometryLodStyle).
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

namespace vedute::render {

void parseGeometryLodStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::GeometryLodStyle& g);

}  // namespace vedute::render
