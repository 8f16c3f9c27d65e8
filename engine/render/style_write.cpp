#include "render/style_write.hpp"

#include "core/error.hpp"
#include "core/json_checks.hpp"
#include "render/edge_style_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace vedute::render {

namespace {

using json = nlohmann::ordered_json;

// The shortest decimal that reads back (as the parser does: double, then
// float) as exactly x.
json num(float x) {
    char buf[32];
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(x));
        if (float(std::strtod(buf, nullptr)) == x) return std::strtod(buf, nullptr);
    }
    return double(x);
}

double srgbOf(float linear) {
    const double c = std::clamp(double(linear), 0.0, 1.0);
    return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

// An sRGB value in 0..1 that the parser's srgbToLinear maps to exactly
// `linear`, searched around the analytic inverse; the closest when none does.
float srgbPreimage(float linear) {
    const float start = float(srgbOf(linear));
    float best = start, bestErr = std::abs(json_checks::srgbToLinear(start) - linear);
    for (float dir : {1.0f, -1.0f}) {
        float s = start;
        for (int i = 0; i < 256 && bestErr > 0.0f; ++i) {
            s = std::clamp(std::nextafter(s, dir), 0.0f, 1.0f);
            const float err = std::abs(json_checks::srgbToLinear(s) - linear);
            if (err < bestErr) best = s, bestErr = err;
        }
    }
    return best;
}

json color(glm::vec3 c) {
    unsigned bytes[3];
    bool exact = true;
    for (int i = 0; i < 3; ++i) {
        bytes[i] = unsigned(std::lround(std::clamp(srgbOf(c[i]), 0.0, 1.0) * 255.0));
        exact = exact && json_checks::srgbToLinear(float(bytes[i]) / 255.0f) == c[i];
    }
    if (exact) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", bytes[0], bytes[1], bytes[2]);
        return buf;
    }
    const glm::vec3 s(srgbPreimage(c.r), srgbPreimage(c.g), srgbPreimage(c.b));
    bool reached = true;
    for (int i = 0; i < 3; ++i) reached = reached && json_checks::srgbToLinear(s[i]) == c[i];
    if (reached) return json::array({num(s.r), num(s.g), num(s.b)});
    // Not every linear float is an sRGB float's image (defaults such as 0.1,
    // the derived window rows): those are written as they are.
    return {{"linear", json::array({num(c.r), num(c.g), num(c.b)})}};
}

json look(const EdgeClassStyle& k) {
    return {{"width", num(k.width)}, {"color", color(k.color)}, {"brightness", num(k.brightness)},
            {"alpha", num(k.alpha)}};
}

json stroke(const EdgeStyle& e) {
    if (e.startImage.empty()) return e.procedural;
    auto abs = [](const std::string& p) { return std::filesystem::absolute(p).lexically_normal().string(); };
    return {{"start", abs(e.startImage)}, {"middle", abs(e.middleImage)}, {"end", abs(e.endImage)}};
}

json edgeLod(const EdgeLodStyle& l) {
    return {{"enabled", l.enabled},
            {"full_px", num(l.fullPx)},
            {"middle_px", num(l.middlePx)},
            {"fade_px", num(l.fadePx)},
            {"max_distance", num(l.maxDistance)},
            {"landmark_margin", num(l.landmarkMargin)},
            {"generalize_distance", num(l.generalizeDistance)},
            {"occlusion_culling", l.occlusionCulling},
            {"tier_by", l.tierByEdge ? "edge" : "object"}};
}

json edges(const EdgeStyle& e) {
    json j = {{"enabled", e.enabled}, {"stroke", stroke(e)}, {"units", e.worldUnits ? "m" : "px"}};
    j.update(look(e.classes[0]));  // the look every class starts from; each class below has its own
    j["cap_length"] = num(e.capLengthPx);
    j["period"] = num(e.periodPx);
    j["overshoot"] = {{"mean", num(e.overshoot.mean)}, {"spread", num(e.overshoot.spread)},
                      {"relative", e.relativeLength}};
    j["tilt"] = {{"mean", num(e.tiltDeg.mean)}, {"spread", num(e.tiltDeg.spread)}};
    j["jitter"] = {{"width", num(e.widthSpread)}, {"brightness", num(e.brightnessSpread)},
                   {"alpha", num(e.alphaSpread)}};
    j["seed"] = e.seed;
    j["select"] = e.selectFeatures ? "features" : "classes";
    j["crease_angle"] = num(e.creaseAngleDeg);
    j["depth_bias"] = num(e.depthBias);
    j["slope_bias"] = num(e.slopeBias);
    j["hidden"] = {{"enabled", e.hiddenEnabled}, {"alpha", num(e.hiddenAlpha)}, {"dash", num(e.hiddenDashPx)}};
    j["lod"] = edgeLod(e.lod);
    json classes = json::object();
    for (size_t i = 0; i < e.classes.size(); ++i) {
        json k = {{"enabled", e.classes[i].enabled}};
        k.update(look(e.classes[i]));
        classes[kEdgeClassKeys[i]] = k;
    }
    j["classes"] = classes;
    return j;
}

json palette(const Style& s) {
    json p = json::object();
    for (int r = 0; r < kPaletteRows; ++r)
        p[kPaletteRowNames[r]] = json::array({color(s.palette[r][0]), color(s.palette[r][1]), color(s.palette[r][2])});
    return p;
}

json windows(const WindowStyle& w) {
    return {{"enabled", w.enabled},        {"floor_height", num(w.floorHeight)}, {"bay_width", num(w.bayWidth)},
            {"width", num(w.width)},       {"height", num(w.height)},            {"sill", num(w.sill)},
            {"windows_px", num(w.windowsPx)}, {"bands_px", num(w.bandsPx)},      {"fade_px", num(w.fadePx)}};
}

const char* shadowTypeName(ShadowType t) {
    switch (t) {
        case ShadowType::Hard: return "hard";
        case ShadowType::Soft: return "soft";
        case ShadowType::Hatched: return "hatched";
        case ShadowType::None: break;
    }
    return "none";
}

json shadows(const ShadowStyle& s) {
    return {{"type", shadowTypeName(s.type)},
            {"color", color(s.color)},
            {"opacity", num(s.opacity)},
            {"softness", num(s.softnessDeg)},
            {"hatch",
             {{"angle", num(s.hatch.angleDeg)},
              {"spacing", num(s.hatch.spacing)},
              {"width", num(s.hatch.width)},
              {"cross", s.hatch.cross}}}};
}

}  // namespace

std::string writeStyle(const Style& s) {
    json j;
    j["name"] = s.name;
    j["sky"] = color(s.sky);
    j["tone"] = {{"levels", s.tone.levels}, {"thresholds", {num(s.tone.darkBelow), num(s.tone.lightAbove)}}};
    j["light"] = {{"azimuth", num(s.light.azimuthDeg)},
                  {"elevation", num(s.light.elevationDeg)},
                  {"relative_to", s.light.space == LightSpace::World ? "world" : "camera"}};
    j["fog"] = {{"enabled", s.fog.enabled}, {"color", color(s.fog.color)}, {"start", num(s.fog.start)},
                {"end", num(s.fog.end)}, {"strength", num(s.fog.strength)}};
    j["palette"] = palette(s);
    j["model_colors"] = {{"strength", num(s.modelColors.strength)}};
    j["edges"] = edges(s.edges);
    j["shadow_map"] = {{"enabled", s.shadowMap.enabled}, {"resolution", s.shadowMap.resolution},
                       {"distance", num(s.shadowMap.distance)}, {"bias", num(s.shadowMap.bias)},
                       {"cascades", s.shadowMap.cascades}};
    j["windows"] = windows(s.windows);
    j["height_scale"] = {{"body", num(s.heightScale.body)}, {"roof", num(s.heightScale.roof)}};
    j["shadows"] = shadows(s.shadows);
    j["geometry_lod"] = {{"coarse_below_px", num(s.geometryLod.coarseBelowPx)},
                         {"generalize_below_px", num(s.geometryLod.generalizeBelowPx)}};
    return j.dump(2) + "\n";
}

void saveStyle(const Style& s, const std::string& path) {
    const std::string text = writeStyle(s);
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) throw Error(path + ": cannot write the style (writing " + tmp + " failed)", kExitOutput);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        const std::string why = ec.message();
        std::filesystem::remove(tmp, ec);
        throw Error(path + ": cannot write the style (" + why + ")", kExitOutput);
    }
}

}  // namespace vedute::render
