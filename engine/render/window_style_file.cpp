#include "render/window_style_file.hpp"
#include "render/style_limits.hpp"

#include <sstream>

namespace vedute::render {

using namespace json_checks;
namespace L = limits;
using nlohmann::json;

void parseWindowStyle(const Ctx& c, const json& j, WindowStyle& w) {
    allowKeys(c, j, "/windows",
              {"enabled", "floor_height", "bay_width", "width", "height", "sill", "windows_px", "bands_px", "fade_px"});
    auto read = [&](const char* key, float& out, float lo, float hi) {
        if (j.contains(key)) out = number(c, j[key], std::string("/windows/") + key, lo, hi);
    };
    if (j.contains("enabled")) w.enabled = boolean(c, j["enabled"], "/windows/enabled");
    read("floor_height", w.floorHeight, L::kFloorHeight.lo, L::kFloorHeight.hi);
    read("bay_width", w.bayWidth, L::kBayWidth.lo, L::kBayWidth.hi);
    read("width", w.width, L::kWindowSize.lo, L::kWindowSize.hi);
    read("height", w.height, L::kWindowSize.lo, L::kWindowSize.hi);
    read("sill", w.sill, L::kWindowSill.lo, L::kWindowSill.hi);
    read("windows_px", w.windowsPx, L::kWindowsPx.lo, L::kWindowsPx.hi);
    read("bands_px", w.bandsPx, L::kBandsPx.lo, L::kBandsPx.hi);
    read("fade_px", w.fadePx, L::kWindowFadePx.lo, L::kWindowFadePx.hi);
    if (w.sill + w.height > 1.0f) {
        std::ostringstream s;
        s << "sill + height must not exceed 1, a window within its floor (got " << w.sill << " + " << w.height << ")";
        c.fail("/windows/height", s.str());
    }
    // Floor bands are fully in before single windows start to replace them.
    if (w.windowsPx < w.bandsPx + w.fadePx) {
        std::ostringstream s;
        s << "must be at least bands_px + fade_px (got " << w.windowsPx << " < " << w.bandsPx << " + " << w.fadePx
          << ")";
        c.fail("/windows/windows_px", s.str());
    }
}

}  // namespace vedute::render
