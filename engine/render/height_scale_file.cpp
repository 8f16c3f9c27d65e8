#include "render/height_scale_file.hpp"
#include "render/style_limits.hpp"

namespace vedute::render {

using namespace json_checks;
namespace L = limits;

// Bodies keep some height (a factor of 0 would fold walls flat); roofs may
// be flattened to nothing.
void parseHeightScaleStyle(const Ctx& c, const nlohmann::json& j, HeightScaleStyle& h) {
    allowKeys(c, j, "/height_scale", {"body", "roof"});
    if (j.contains("body")) h.body = number(c, j["body"], "/height_scale/body", L::kBodyScale.lo, L::kBodyScale.hi);
    if (j.contains("roof")) h.roof = number(c, j["roof"], "/height_scale/roof", L::kRoofScale.lo, L::kRoofScale.hi);
}

}  // namespace vedute::render
