// The style panel's cartographic cues: ground shadows, the shadow map,
// windows, panoramic height scaling.
#include "ui/style_panel.hpp"

#include <imgui.h>

namespace vedute::ui {

namespace L = render::limits;

bool StylePanel::shadows(render::ShadowStyle& s) {
    static const char* const kTypes[] = {"none", "hard", "soft", "hatched"};
    int type = int(s.type);
    bool c = false;
    if (widgets_.combo("type##shadows", type, kTypes, 4)) {
        s.type = render::ShadowType(type);
        c = true;
    }
    c |= widgets_.color("colour##shadows", s.color);
    c |= widgets_.slider("opacity##shadows", s.opacity, L::kUnit);
    c |= widgets_.slider("softness##shadows", s.softnessDeg, L::kShadowSoftness, "%.2f deg");
    c |= widgets_.slider("hatch angle##shadows", s.hatch.angleDeg, L::kHatchAngle, "%.1f deg");
    c |= widgets_.slider("hatch spacing##shadows", s.hatch.spacing, L::kHatchSpacing, "%.2f m", true);
    c |= widgets_.slider("hatch width##shadows", s.hatch.width, L::kHatchWidth, "%.2f m", true);
    c |= widgets_.checkbox("cross hatch##shadows", s.hatch.cross);
    return c;
}

bool StylePanel::shadowMap(render::ShadowMapStyle& m) {
    bool c = widgets_.checkbox("enabled##shadowmap", m.enabled);
    int res = int(m.resolution);
    if (widgets_.sliderInt("resolution##shadowmap", res, int(L::kShadowMapResolution.lo),
                           int(L::kShadowMapResolution.hi))) {
        m.resolution = uint32_t(res);
        c = true;
    }
    c |= widgets_.sliderInt("cascades##shadowmap", m.cascades, int(L::kShadowCascades.lo), int(L::kShadowCascades.hi));
    c |= widgets_.slider("distance##shadowmap", m.distance, L::kShadowMapDistance, "%.0f m", true);
    c |= widgets_.slider("bias##shadowmap", m.bias, L::kShadowMapBias, "%.3f m", true);
    return c;
}

bool StylePanel::windows(render::WindowStyle& w) {
    bool c = widgets_.checkbox("enabled##windows", w.enabled);
    c |= widgets_.slider("floor height##windows", w.floorHeight, L::kFloorHeight, "%.2f m");
    c |= widgets_.slider("bay width##windows", w.bayWidth, L::kBayWidth, "%.2f m", true);
    c |= widgets_.slider("width##windows", w.width, L::kWindowSize);
    c |= widgets_.slider("height##windows", w.height, L::kWindowSize);
    c |= widgets_.slider("sill##windows", w.sill, L::kWindowSill);
    c |= widgets_.slider("windows from##windows", w.windowsPx, L::kWindowsPx, "%.1f px", true);
    c |= widgets_.slider("bands from##windows", w.bandsPx, L::kBandsPx, "%.1f px", true);
    c |= widgets_.slider("fade##windows", w.fadePx, L::kWindowFadePx, "%.1f px");
    return c;
}

bool StylePanel::heightScale(render::HeightScaleStyle& h) {
    bool c = widgets_.slider("body##height", h.body, L::kBodyScale, "%.2f");
    c |= widgets_.slider("roof##height", h.roof, L::kRoofScale, "%.2f");
    return c;
}

}  // namespace vedute::ui
