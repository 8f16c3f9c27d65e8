#include "render/shadow_map_style_file.hpp"
#include "render/style_limits.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace vedute::render {

using nlohmann::json;
using namespace json_checks;
namespace L = limits;

void parseShadowMapStyle(const Ctx& c, const json& j, render::ShadowMapStyle& s) {
    if (!j.is_object()) c.fail("/shadow_map", std::string("expected an object, got ") + typeName(j));
    allowKeys(c, j, "/shadow_map", {"enabled", "resolution", "distance", "bias", "cascades"});
    if (j.contains("enabled")) s.enabled = boolean(c, j["enabled"], "/shadow_map/enabled");
    if (j.contains("resolution")) {
        // Powers of two are not needed; the bounds keep the map between a
        // useful size and 256 MiB of depth.
        const float r = number(c, j["resolution"], "/shadow_map/resolution", L::kShadowMapResolution.lo, L::kShadowMapResolution.hi);
        if (r != std::floor(r)) c.fail("/shadow_map/resolution", "must be a whole number of texels");
        s.resolution = uint32_t(r);
    }
    if (j.contains("cascades")) {
        const float n = number(c, j["cascades"], "/shadow_map/cascades", L::kShadowCascades.lo, L::kShadowCascades.hi);
        if (n != std::floor(n)) c.fail("/shadow_map/cascades", "must be a whole number");
        s.cascades = int(n);
    }
    if (j.contains("distance")) s.distance = number(c, j["distance"], "/shadow_map/distance", L::kShadowMapDistance.lo, L::kShadowMapDistance.hi);
    if (j.contains("bias")) s.bias = number(c, j["bias"], "/shadow_map/bias", L::kShadowMapBias.lo, L::kShadowMapBias.hi);
}

}  // namespace vedute::render
