// Style files (--style FILE): render::loadStyle on the input written as a
// .json file. Beyond not crashing: errors are one line naming the file, and
// a style that loads keeps what the renderer relies on.
#include "fuzz_common.hpp"

#include "render/camera.hpp"
#include "render/style_file.hpp"

#include <cmath>

namespace {

using namespace vedute;

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The invariants the reader promises (style_file.cpp, edge_style_file.cpp).
void checkStyle(const render::Style& s) {
    if (s.tone.levels != 2 && s.tone.levels != 3) fuzz::fail("tone levels " + std::to_string(s.tone.levels));
    if (!(s.tone.darkBelow <= s.tone.lightAbove)) fuzz::fail("tone thresholds out of order");
    if (!(s.fog.end > s.fog.start)) fuzz::fail("fog end not after its start");
    if (!(s.edges.lod.middlePx <= s.edges.lod.fullPx)) fuzz::fail("edge LOD middle_px above full_px");
    if (s.edges.seed > 16777215u) fuzz::fail("edge seed beyond 24 bits");
    if (!finite(s.sky) || !finite(s.fog.color)) fuzz::fail("sky or fog colour not finite");
    for (const auto& row : s.palette)
        for (const glm::vec3& c : row)
            if (!finite(c)) fuzz::fail("palette colour not finite");
    render::Camera level, down;  // a level view, and one straight down (light relative to the screen's up)
    down.eye = {0.0f, 0.0f, 100.0f};
    down.up = {0.0f, 1.0f, 0.0f};
    for (const render::Camera& cam : {level, down})
        if (!finite(render::lightDirection(s.light, cam))) fuzz::fail("light direction not finite");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > fuzz::kMaxInputBytes) return 0;
    const std::string file = fuzz::writeInput(data, size, ".json");
    try {
        checkStyle(render::loadStyle(file));
    } catch (const Error& e) {
        fuzz::checkMessage(e, file);
    }
    return 0;
}
