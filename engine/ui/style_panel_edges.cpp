// The style panel's edge sections: strokes (textures per segment, look,
// length and tilt with their spreads), edge classes, hidden lines, LOD.
#include "ui/style_panel.hpp"

#include "render/edge_style_file.hpp"
#include "render/stroke_textures.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <exception>

namespace vedute::ui {

namespace L = render::limits;

bool StylePanel::strokes(render::EdgeStyle& e) {
    bool c = false;
    const std::vector<std::string> names = render::proceduralStrokeNames();
    std::vector<const char*> items;
    for (const std::string& n : names) items.push_back(n.c_str());
    items.push_back("image files");
    const bool images = !e.startImage.empty();
    int index = images ? int(names.size()) : 0;
    for (size_t i = 0; i < names.size(); ++i)
        if (!images && names[i] == e.procedural) index = int(i);
    if (widgets_.combo("stroke##edges", index, items.data(), int(items.size())) && index < int(names.size())) {
        e.procedural = names[size_t(index)];
        e.startImage.clear();
        e.middleImage.clear();
        e.endImage.clear();
        c = true;
    }
    if (images && strokeFiles_[0].empty()) {
        strokeFiles_[0] = e.startImage;
        strokeFiles_[1] = e.middleImage;
        strokeFiles_[2] = e.endImage;
    }
    // Image files take effect on Apply, once all three load (a half-typed
    // path must not reach the renderer, which would fail to load it).
    if (index == int(names.size())) {
        static const char* const kSegments[] = {"start image##edges", "middle image##edges", "end image##edges"};
        for (int i = 0; i < 3; ++i) {
            ImGui::InputText(kSegments[i], &strokeFiles_[i]);
            widgets_.track(kSegments[i]);
        }
        if (widgets_.button("apply images##edges")) {
            try {
                for (const std::string& f : strokeFiles_) render::loadStrokeImage(f);
                e.startImage = strokeFiles_[0];
                e.middleImage = strokeFiles_[1];
                e.endImage = strokeFiles_[2];
                c = true;
            } catch (const std::exception& ex) {
                message_ = ex.what();
            }
        }
    }
    return c;
}

// Width, colour, brightness and transparency for every class at once (from
// the first class's values), and their per-edge spreads.
bool StylePanel::edgeLook(render::EdgeStyle& e) {
    render::EdgeClassStyle all = e.classes[0];
    bool look = widgets_.slider("width##edges", all.width, L::kEdgeWidth, "%.2f", true);
    look |= widgets_.color("colour##edges", all.color);
    look |= widgets_.slider("brightness##edges", all.brightness, L::kEdgeBrightness);
    look |= widgets_.slider("alpha##edges", all.alpha, L::kUnit);
    if (look)
        for (render::EdgeClassStyle& k : e.classes) {
            const bool on = k.enabled;
            k = all;
            k.enabled = on;
        }
    bool c = look;
    c |= widgets_.slider("width spread##edges", e.widthSpread, L::kUnit);
    c |= widgets_.slider("brightness spread##edges", e.brightnessSpread, L::kUnit);
    c |= widgets_.slider("alpha spread##edges", e.alphaSpread, L::kUnit);
    return c;
}

// Length (overshoot past the corners), tilt, the textures' lengths, the seed.
bool StylePanel::edgeShape(render::EdgeStyle& e) {
    bool c = widgets_.checkbox("relative length##edges", e.relativeLength);
    const L::Range over = e.relativeLength ? L::kRelativeOvershoot : L::kOvershoot;
    c |= widgets_.slider("overshoot##edges", e.overshoot.mean, over, "%.2f");
    c |= widgets_.slider("overshoot spread##edges", e.overshoot.spread, L::spreadOf(L::kOvershoot), "%.2f", true);
    c |= widgets_.slider("tilt##edges", e.tiltDeg.mean, L::kTilt, "%.2f deg");
    c |= widgets_.slider("tilt spread##edges", e.tiltDeg.spread, L::spreadOf(L::kTilt), "%.2f deg");
    c |= widgets_.slider("cap length##edges", e.capLengthPx, L::kCapLength, "%.1f px", true);
    c |= widgets_.slider("period##edges", e.periodPx, L::kPeriod, "%.1f px", true);
    int seed = int(e.seed);
    if (widgets_.sliderInt("seed##edges", seed, 0, int(L::kMaxEdgeSeed))) {
        e.seed = uint32_t(seed);
        c = true;
    }
    c |= widgets_.slider("depth bias##edges", e.depthBias, L::kDepthBias, "%.5f", true);
    c |= widgets_.slider("slope bias##edges", e.slopeBias, L::kSlopeBias, "%.2f");
    return c;
}

bool StylePanel::edgeClasses(render::EdgeStyle& e) {
    bool c = false;
    static const char* const kSelect[] = {"by class", "features (crease angle)"};
    int select = e.selectFeatures ? 1 : 0;
    if (widgets_.combo("select##edges", select, kSelect, 2)) {
        e.selectFeatures = select == 1;
        c = true;
    }
    c |= widgets_.slider("crease angle##edges", e.creaseAngleDeg, L::kCreaseAngle, "%.1f deg");
    for (size_t i = 0; i < e.classes.size(); ++i) {
        const std::string id = std::string("##edges.") + render::kEdgeClassKeys[i];
        render::EdgeClassStyle& k = e.classes[i];
        c |= widgets_.checkbox((std::string(render::kEdgeClassKeys[i]) + id).c_str(), k.enabled);
        if (!ImGui::TreeNode((std::string("look") + id).c_str())) continue;
        c |= widgets_.slider(("width" + id).c_str(), k.width, L::kEdgeWidth, "%.2f", true);
        c |= widgets_.color(("colour" + id).c_str(), k.color);
        c |= widgets_.slider(("brightness" + id).c_str(), k.brightness, L::kEdgeBrightness);
        c |= widgets_.slider(("alpha" + id).c_str(), k.alpha, L::kUnit);
        ImGui::TreePop();
    }
    return c;
}

bool StylePanel::edges(render::EdgeStyle& e) {
    bool c = widgets_.checkbox("drawn##edges", e.enabled);
    c |= strokes(e);
    bool metres = e.worldUnits;
    if (widgets_.checkbox("widths in metres##edges", metres)) {
        e.worldUnits = metres;
        c = true;
    }
    c |= edgeLook(e);
    c |= edgeShape(e);
    c |= edgeClasses(e);
    c |= widgets_.checkbox("hidden lines##edges", e.hiddenEnabled);
    c |= widgets_.slider("hidden alpha##edges", e.hiddenAlpha, L::kUnit);
    c |= widgets_.slider("hidden dash##edges", e.hiddenDashPx, L::kHiddenDash, "%.1f px", true);
    return c;
}

bool StylePanel::edgeLod(render::EdgeLodStyle& l) {
    bool c = widgets_.checkbox("enabled##lod", l.enabled);
    c |= widgets_.slider("full px##lod", l.fullPx, L::kLodPx, "%.1f", true);
    c |= widgets_.slider("middle px##lod", l.middlePx, L::kLodPx, "%.1f", true);
    c |= widgets_.slider("fade px##lod", l.fadePx, L::kLodPx, "%.1f", true);
    c |= widgets_.slider("max distance##lod", l.maxDistance, L::kLodDistance, "%.0f m", true);
    c |= widgets_.slider("landmark margin##lod", l.landmarkMargin, L::kLandmarkMargin, "%.0f m", true);
    c |= widgets_.slider("generalize beyond##lod", l.generalizeDistance, L::kLodDistance, "%.0f m", true);
    c |= widgets_.checkbox("occlusion culling##lod", l.occlusionCulling);
    c |= widgets_.checkbox("tier per edge##lod", l.tierByEdge);
    return c;
}

}  // namespace vedute::ui
