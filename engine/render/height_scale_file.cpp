#include "render/height_scale_file.hpp"

namespace vedute::render {

using namespace json_checks;

// Bodies keep some height (a factor of 0 would fold walls flat); roofs may
// be flattened to nothing.
void parseHeightScaleStyle(const Ctx& c, const nlohmann::json& j, HeightScaleStyle& h) {
    allowKeys(c, j, "/height_scale", {"body", "roof"});
    if (j.contains("body")) h.body = number(c, j["body"], "/height_scale/body", 0.1f, 10.0f);
    if (j.contains("roof")) h.roof = number(c, j["roof"], "/height_scale/roof", 0.0f, 10.0f);
}

}  // namespace vedute::render
