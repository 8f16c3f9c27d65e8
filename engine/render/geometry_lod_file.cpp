#include "render/geometry_lod_file.hpp"
#include "render/style_limits.hpp"

namespace vedute::render {

using namespace json_checks;
namespace L = limits;

void parseGeometryLodStyle(const Ctx& c, const nlohmann::json& j, GeometryLodStyle& g) {
    allowKeys(c, j, "/geometry_lod", {"coarse_below_px", "generalize_below_px"});
    if (j.contains("coarse_below_px"))
        g.coarseBelowPx = number(c, j["coarse_below_px"], "/geometry_lod/coarse_below_px", L::kGeometryLodPx.lo,
                                 L::kGeometryLodPx.hi);
    if (j.contains("generalize_below_px"))
        g.generalizeBelowPx = number(c, j["generalize_below_px"], "/geometry_lod/generalize_below_px",
                                     L::kGeometryLodPx.lo, L::kGeometryLodPx.hi);
}

}  // namespace vedute::render
