#include "render/window_style_file.hpp"

#include <sstream>

namespace vedute::render {

using namespace json_checks;
using nlohmann::json;

void parseWindowStyle(const Ctx& c, const json& j, WindowStyle& w) {
    allowKeys(c, j, "/windows",
              {"enabled", "floor_height", "bay_width", "width", "height", "sill", "windows_px", "bands_px", "fade_px"});
    auto read = [&](const char* key, float& out, float lo, float hi) {
        if (j.contains(key)) out = number(c, j[key], std::string("/windows/") + key, lo, hi);
    };
    if (j.contains("enabled")) w.enabled = boolean(c, j["enabled"], "/windows/enabled");
    read("floor_height", w.floorHeight, 1.0f, 20.0f);
    read("bay_width", w.bayWidth, 0.5f, 50.0f);
    read("width", w.width, 0.05f, 0.95f);
    read("height", w.height, 0.05f, 0.95f);
    read("sill", w.sill, 0.0f, 0.9f);
    read("windows_px", w.windowsPx, 1.0f, 1000.0f);
    read("bands_px", w.bandsPx, 0.5f, 1000.0f);
    read("fade_px", w.fadePx, 0.0f, 100.0f);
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
