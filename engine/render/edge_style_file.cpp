#include "render/edge_style_file.hpp"
#include "render/style_limits.hpp"

#include "render/stroke_textures.hpp"

#include <algorithm>
#include <filesystem>

namespace vedute::render {

using namespace json_checks;
namespace L = limits;
using nlohmann::json;

const std::array<const char*, 10> kEdgeClassKeys = {
    "ground_outline", "vertical_corner", "eave", "ridge", "hip", "rake", "roof_outline", "crease", "smooth", "boundary"};

render::EdgeStyle defaultEdgeStyle() {
    render::EdgeStyle e;
    e.enabled = false;
    for (auto& k : e.classes) k = render::EdgeClassStyle{};
    return e;
}

namespace {

void parseJitter(const Ctx& c, const json& j, const std::string& path, render::Jitter& out, float lo, float hi,
                 bool* relative = nullptr) {
    if (j.is_number()) {
        out = {number(c, j, path, lo, hi), 0.0f};
        return;
    }
    if (relative) allowKeys(c, j, path, {"mean", "spread", "relative"});
    else allowKeys(c, j, path, {"mean", "spread"});
    if (j.contains("mean")) out.mean = number(c, j["mean"], path + "/mean", lo, hi);
    if (j.contains("spread")) out.spread = number(c, j["spread"], path + "/spread", 0.0f, hi - lo);
    if (relative && j.contains("relative")) *relative = boolean(c, j["relative"], path + "/relative");
}

std::string strokePath(const Ctx& c, const json& j, const std::string& path) {
    std::string p = string(c, j, path);
    if (p.empty()) c.fail(path, "empty file name");
    std::filesystem::path fp(p);
    if (fp.is_relative() && std::filesystem::exists(c.origin))
        fp = std::filesystem::path(c.origin).parent_path() / fp;
    return fp.string();
}

void parseStroke(const Ctx& c, const json& j, render::EdgeStyle& e) {
    if (j.is_string()) {
        std::string name = j.get<std::string>();
        auto names = render::proceduralStrokeNames();
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            std::string list;
            for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
            c.fail("/edges/stroke", "unknown procedural stroke \"" + name + "\" (have " + list +
                                        "; or give {\"start\", \"middle\", \"end\"} image files)");
        }
        e.procedural = name;
        e.startImage.clear();
        e.middleImage.clear();
        e.endImage.clear();
        return;
    }
    allowKeys(c, j, "/edges/stroke", {"start", "middle", "end"});
    for (const char* k : {"start", "middle", "end"})
        if (!j.contains(k)) c.fail(std::string("/edges/stroke/") + k, "missing (all of start, middle, end are needed)");
    e.startImage = strokePath(c, j["start"], "/edges/stroke/start");
    e.middleImage = strokePath(c, j["middle"], "/edges/stroke/middle");
    e.endImage = strokePath(c, j["end"], "/edges/stroke/end");
}

// Width, colour, brightness, alpha: defaults for all classes, or one class.
void parseLook(const Ctx& c, const json& j, const std::string& path, render::EdgeClassStyle& k) {
    if (j.contains("width")) k.width = number(c, j["width"], path + "/width", L::kEdgeWidth.lo, L::kEdgeWidth.hi);
    if (j.contains("color")) k.color = color(c, j["color"], path + "/color");
    if (j.contains("brightness")) k.brightness = number(c, j["brightness"], path + "/brightness", L::kEdgeBrightness.lo, L::kEdgeBrightness.hi);
    if (j.contains("alpha")) k.alpha = number(c, j["alpha"], path + "/alpha", L::kUnit.lo, L::kUnit.hi);
}

// The random spreads of width, brightness and alpha.
void parseJitterSpreads(const Ctx& c, const json& jj, render::EdgeStyle& e) {
    allowKeys(c, jj, "/edges/jitter", {"width", "brightness", "alpha"});
    if (jj.contains("width")) e.widthSpread = number(c, jj["width"], "/edges/jitter/width", L::kUnit.lo, L::kUnit.hi);
    if (jj.contains("brightness")) e.brightnessSpread = number(c, jj["brightness"], "/edges/jitter/brightness", L::kUnit.lo, L::kUnit.hi);
    if (jj.contains("alpha")) e.alphaSpread = number(c, jj["alpha"], "/edges/jitter/alpha", L::kUnit.lo, L::kUnit.hi);
}

void parseHidden(const Ctx& c, const json& h, render::EdgeStyle& e) {
    allowKeys(c, h, "/edges/hidden", {"enabled", "alpha", "dash"});
    e.hiddenEnabled = h.contains("enabled") ? boolean(c, h["enabled"], "/edges/hidden/enabled") : true;
    if (h.contains("alpha")) e.hiddenAlpha = number(c, h["alpha"], "/edges/hidden/alpha", L::kUnit.lo, L::kUnit.hi);
    if (h.contains("dash")) e.hiddenDashPx = number(c, h["dash"], "/edges/hidden/dash", L::kHiddenDash.lo, L::kHiddenDash.hi);
}

void parseLod(const Ctx& c, const json& l, render::EdgeLodStyle& d) {
    allowKeys(c, l, "/edges/lod", {"enabled", "full_px", "middle_px", "fade_px", "max_distance", "landmark_margin",
                                        "generalize_distance", "occlusion_culling", "tier_by"});
    if (l.contains("enabled")) d.enabled = boolean(c, l["enabled"], "/edges/lod/enabled");
    if (l.contains("full_px")) d.fullPx = number(c, l["full_px"], "/edges/lod/full_px", L::kLodPx.lo, L::kLodPx.hi);
    if (l.contains("middle_px")) d.middlePx = number(c, l["middle_px"], "/edges/lod/middle_px", L::kLodPx.lo, L::kLodPx.hi);
    if (l.contains("fade_px")) d.fadePx = number(c, l["fade_px"], "/edges/lod/fade_px", L::kLodPx.lo, L::kLodPx.hi);
    if (l.contains("max_distance")) d.maxDistance = number(c, l["max_distance"], "/edges/lod/max_distance", L::kLodDistance.lo, L::kLodDistance.hi);
    if (l.contains("landmark_margin"))
        d.landmarkMargin = number(c, l["landmark_margin"], "/edges/lod/landmark_margin", L::kLandmarkMargin.lo, L::kLandmarkMargin.hi);
    if (l.contains("generalize_distance"))
        d.generalizeDistance = number(c, l["generalize_distance"], "/edges/lod/generalize_distance", L::kLodDistance.lo, L::kLodDistance.hi);
    if (l.contains("occlusion_culling"))
        d.occlusionCulling = boolean(c, l["occlusion_culling"], "/edges/lod/occlusion_culling");
    if (l.contains("tier_by")) {
        const std::string by = string(c, l["tier_by"], "/edges/lod/tier_by");
        if (by != "edge" && by != "object") c.fail("/edges/lod/tier_by", "must be \"edge\" or \"object\" (got \"" + by + "\")");
        d.tierByEdge = by == "edge";
    }
    if (d.middlePx > d.fullPx) c.fail("/edges/lod/middle_px", "must not exceed full_px");
}

// Per-class overrides: true/false, or an object of look keys.
void parseClasses(const Ctx& c, const json& cl, render::EdgeStyle& e) {
    if (!cl.is_object()) c.fail("/edges/classes", std::string("expected an object, got ") + typeName(cl));
    for (auto it = cl.begin(); it != cl.end(); ++it) {
        std::string path = "/edges/classes/" + it.key();
        int idx = -1;
        for (int i = 0; i < int(kEdgeClassKeys.size()); ++i)
            if (it.key() == kEdgeClassKeys[i]) idx = i;
        if (idx < 0) {
            std::string list;
            for (const char* k : kEdgeClassKeys) list += (list.empty() ? "" : ", ") + std::string(k);
            c.fail(path, "unknown edge class (expected one of: " + list + ")");
        }
        const json& v = it.value();
        if (v.is_boolean()) {
            e.classes[idx].enabled = v.get<bool>();
            continue;
        }
        allowKeys(c, v, path, {"enabled", "width", "color", "brightness", "alpha"});
        if (v.contains("enabled")) e.classes[idx].enabled = boolean(c, v["enabled"], path + "/enabled");
        parseLook(c, v, path, e.classes[idx]);
    }
}

// Units, and the look every class starts from.
void parseUnitsAndLook(const Ctx& c, const json& j, render::EdgeStyle& e) {
    if (j.contains("units")) {
        std::string u = string(c, j["units"], "/edges/units");
        if (u != "px" && u != "m") c.fail("/edges/units", "must be \"px\" or \"m\" (got \"" + u + "\")");
        e.worldUnits = u == "m";
    }
    render::EdgeClassStyle all = e.classes[0];
    parseLook(c, j, "/edges", all);
    for (auto& k : e.classes) k = all;
}

// Stroke length, overshoot and tilt along each edge.
void parseStrokeShape(const Ctx& c, const json& j, render::EdgeStyle& e) {
    if (j.contains("cap_length")) e.capLengthPx = number(c, j["cap_length"], "/edges/cap_length", L::kCapLength.lo, L::kCapLength.hi);
    if (j.contains("period")) e.periodPx = number(c, j["period"], "/edges/period", L::kPeriod.lo, L::kPeriod.hi);
    if (j.contains("overshoot")) {
        parseJitter(c, j["overshoot"], "/edges/overshoot", e.overshoot, L::kOvershoot.lo, L::kOvershoot.hi, &e.relativeLength);
        if (e.relativeLength && (e.overshoot.mean < L::kRelativeOvershoot.lo || e.overshoot.mean > L::kRelativeOvershoot.hi))
            c.fail("/edges/overshoot/mean", "relative overshoot must be between -0.5 and 1 (fractions of the length)");
    }
    if (j.contains("tilt")) parseJitter(c, j["tilt"], "/edges/tilt", e.tiltDeg, L::kTilt.lo, L::kTilt.hi);
}

// The jitter seed, which edges are selected, and the depth test's biases.
void parseSelection(const Ctx& c, const json& j, render::EdgeStyle& e) {
    if (j.contains("seed")) {
        if (!j["seed"].is_number_integer() || j["seed"].get<int64_t>() < 0 || j["seed"].get<int64_t>() > int64_t(L::kMaxEdgeSeed))
            c.fail("/edges/seed", "must be a whole number between 0 and 16777215 (got " + j["seed"].dump() + ")");
        e.seed = j["seed"].get<uint32_t>();
    }
    if (j.contains("select")) {
        std::string s = string(c, j["select"], "/edges/select");
        if (s != "classes" && s != "features") c.fail("/edges/select", "must be \"classes\" or \"features\" (got \"" + s + "\")");
        e.selectFeatures = s == "features";
    }
    if (j.contains("crease_angle")) e.creaseAngleDeg = number(c, j["crease_angle"], "/edges/crease_angle", L::kCreaseAngle.lo, L::kCreaseAngle.hi);
    if (j.contains("depth_bias")) e.depthBias = number(c, j["depth_bias"], "/edges/depth_bias", L::kDepthBias.lo, L::kDepthBias.hi);
    if (j.contains("slope_bias")) e.slopeBias = number(c, j["slope_bias"], "/edges/slope_bias", L::kSlopeBias.lo, L::kSlopeBias.hi);
}

}  // namespace

void parseEdgeStyle(const Ctx& c, const json& j, render::EdgeStyle& e) {
    allowKeys(c, j, "/edges",
              {"enabled", "stroke", "units", "width", "color", "brightness", "alpha", "cap_length", "period",
               "overshoot", "tilt", "jitter", "seed", "select", "crease_angle", "depth_bias", "slope_bias", "hidden",
               "lod", "classes"});
    e.enabled = j.contains("enabled") ? boolean(c, j["enabled"], "/edges/enabled") : true;
    if (j.contains("stroke")) parseStroke(c, j["stroke"], e);
    parseUnitsAndLook(c, j, e);
    parseStrokeShape(c, j, e);
    if (j.contains("jitter")) parseJitterSpreads(c, j["jitter"], e);
    parseSelection(c, j, e);
    if (j.contains("hidden")) parseHidden(c, j["hidden"], e);
    if (j.contains("lod")) parseLod(c, j["lod"], e.lod);
    if (j.contains("classes")) parseClasses(c, j["classes"], e);
}

}  // namespace vedute::render
