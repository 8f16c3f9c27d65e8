#include "render/shadow_style_file.hpp"
#include "render/style_limits.hpp"

namespace vedute::render {

using namespace json_checks;
namespace L = limits;
using nlohmann::json;

namespace {

render::ShadowType shadowType(const Ctx& c, const json& j) {
    const std::string t = string(c, j, "/shadows/type");
    if (t == "none") return render::ShadowType::None;
    if (t == "hard") return render::ShadowType::Hard;
    if (t == "soft") return render::ShadowType::Soft;
    if (t == "hatched") return render::ShadowType::Hatched;
    c.fail("/shadows/type", "must be \"none\", \"hard\", \"soft\" or \"hatched\" (got \"" + t + "\")");
}

void parseHatch(const Ctx& c, const json& j, render::HatchStyle& h) {
    allowKeys(c, j, "/shadows/hatch", {"angle", "spacing", "width", "cross"});
    if (j.contains("angle")) h.angleDeg = number(c, j["angle"], "/shadows/hatch/angle", L::kHatchAngle.lo, L::kHatchAngle.hi);
    if (j.contains("spacing")) h.spacing = number(c, j["spacing"], "/shadows/hatch/spacing", L::kHatchSpacing.lo, L::kHatchSpacing.hi);
    if (j.contains("width")) h.width = number(c, j["width"], "/shadows/hatch/width", L::kHatchWidth.lo, L::kHatchWidth.hi);
    if (j.contains("cross")) h.cross = boolean(c, j["cross"], "/shadows/hatch/cross");
    if (h.width > h.spacing) c.fail("/shadows/hatch/width", "must not exceed /shadows/hatch/spacing");
}

}  // namespace

void parseShadowStyle(const Ctx& c, const json& j, render::ShadowStyle& s) {
    allowKeys(c, j, "/shadows", {"type", "color", "opacity", "softness", "hatch"});
    if (j.contains("type")) s.type = shadowType(c, j["type"]);
    if (j.contains("color")) s.color = color(c, j["color"], "/shadows/color");
    if (j.contains("opacity")) s.opacity = number(c, j["opacity"], "/shadows/opacity", L::kUnit.lo, L::kUnit.hi);
    if (j.contains("softness")) s.softnessDeg = number(c, j["softness"], "/shadows/softness", L::kShadowSoftness.lo, L::kShadowSoftness.hi);
    if (j.contains("hatch")) parseHatch(c, j["hatch"], s.hatch);
}

}  // namespace vedute::render
