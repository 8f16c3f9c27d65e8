// The "edges" section of a style file (paper section 5's parameters: stroke
// textures, width, colour, brightness, transparency, tilt, length/overshoot,
// with per-edge jitter; which edge classes are drawn).
#pragma once

#include "core/json_checks.hpp"
#include "render/style.hpp"

namespace vedute::render {

// Edges off; the values a style's "edges" section starts from.
render::EdgeStyle defaultEdgeStyle();
// JSON keys of the edge classes, in city::EdgeClass order.
extern const std::array<const char*, 10> kEdgeClassKeys;
// Relative stroke image paths resolve against the style file's folder.
void parseEdgeStyle(const json_checks::Ctx& c, const nlohmann::json& j, render::EdgeStyle& e);

}  // namespace vedute::render
