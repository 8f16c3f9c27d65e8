#include "render/style_file.hpp"
#include "render/style_limits.hpp"

#include "core/error.hpp"
#include "core/file_read.hpp"
#include "core/json_checks.hpp"
#include "render/edge_style_file.hpp"
#include "render/shadow_map_style_file.hpp"
#include "render/height_scale_file.hpp"
#include "render/geometry_lod_file.hpp"
#include "render/light_style_file.hpp"
#include "render/window_style_file.hpp"
#include "render/shadow_style_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace vedute::render {

namespace styles {  // generated from styles/*.json by cmake/BuiltinStyles.cmake
struct Builtin { const char* name; const char* json; };
extern const Builtin kBuiltins[];
extern const size_t kBuiltinCount;
}  // namespace styles

namespace {

using nlohmann::json;
using namespace json_checks;
namespace L = limits;

void parseTone(const Ctx& c, const json& j, render::ToneStyle& t) {
    allowKeys(c, j, "/tone", {"levels", "thresholds"});
    if (j.contains("levels")) {
        const json& l = j["levels"];
        if (!l.is_number_integer() || (l.get<int>() != 2 && l.get<int>() != 3))
            c.fail("/tone/levels", "must be 2 or 3 (got " + l.dump() + ")");
        t.levels = l.get<int>();
    }
    if (j.contains("thresholds")) {
        const json& th = j["thresholds"];
        if (!th.is_array() || th.size() != 2)
            c.fail("/tone/thresholds", "expected [dark_below, light_above], two numbers in -1..1");
        t.darkBelow = number(c, th[0], "/tone/thresholds/0", L::kToneThreshold.lo, L::kToneThreshold.hi);
        t.lightAbove = number(c, th[1], "/tone/thresholds/1", L::kToneThreshold.lo, L::kToneThreshold.hi);
        if (t.darkBelow > t.lightAbove) c.fail("/tone/thresholds", "dark_below must not exceed light_above");
    }
}

void parseFog(const Ctx& c, const json& j, render::FogStyle& f) {
    allowKeys(c, j, "/fog", {"enabled", "color", "start", "end", "strength"});
    if (j.contains("enabled")) f.enabled = boolean(c, j["enabled"], "/fog/enabled");
    if (j.contains("color")) f.color = color(c, j["color"], "/fog/color");
    if (j.contains("start")) f.start = number(c, j["start"], "/fog/start", L::kFogDistance.lo, L::kFogDistance.hi);
    if (j.contains("end")) f.end = number(c, j["end"], "/fog/end", L::kFogDistance.lo, L::kFogDistance.hi);
    if (j.contains("strength")) f.strength = number(c, j["strength"], "/fog/strength", L::kUnit.lo, L::kUnit.hi);
    if (f.end <= f.start) c.fail("/fog/end", "must be greater than /fog/start");
}

// Rows a style leaves out that follow from rows it has: windows and doors a
// darker wall, trees a darker park (so an older style file keeps its harmony).
void deriveMissingRows(const json& palette, render::Style& s) {
    using render::PaletteRow;
    auto derive = [&](PaletteRow row, PaletteRow from, float scale) {
        if (palette.contains(render::kPaletteRowNames[int(row)])) return;
        for (int t = 0; t < 3; ++t) s.palette[int(row)][t] = s.palette[int(from)][t] * scale;
    };
    derive(PaletteRow::Window, PaletteRow::Wall, 0.55f);
    derive(PaletteRow::Door, PaletteRow::Wall, 0.45f);
    derive(PaletteRow::Tree, PaletteRow::Park, 0.8f);
}

void parsePalette(const Ctx& c, const json& j, render::Style& s) {
    if (!j.is_object()) c.fail("/palette", std::string("expected an object, got ") + typeName(j));
    for (auto it = j.begin(); it != j.end(); ++it) {
        int row = -1;
        for (int r = 0; r < render::kPaletteRows; ++r)
            if (it.key() == render::kPaletteRowNames[r]) row = r;
        std::string path = "/palette/" + it.key();
        if (row < 0) {
            std::string list;
            for (const char* k : render::kPaletteRowNames) list += (list.empty() ? "" : ", ") + std::string(k);
            c.fail(path, "unknown key (expected one of: " + list + ")");
        }
        const json& v = it.value();
        if (v.is_array() && v.size() == 3 && !v[0].is_number()) {
            for (int t = 0; t < 3; ++t) s.palette[row][t] = color(c, v[t], path + "/" + std::to_string(t));
        } else if (v.is_string()) {
            glm::vec3 one = color(c, v, path);  // one colour for every tone
            s.palette[row] = {one, one, one};
        } else {
            c.fail(path, "expected [dark, mid, light] colours or one colour");
        }
    }
}

void parseModelColors(const Ctx& c, const json& j, render::ModelColorStyle& m) {
    allowKeys(c, j, "/model_colors", {"strength"});
    if (j.contains("strength")) m.strength = number(c, j["strength"], "/model_colors/strength", L::kUnit.lo, L::kUnit.hi);
}

}  // namespace

render::Style parseStyle(const std::string& text, const std::string& origin) {
    Ctx c{origin};
    const json j = json_checks::parse(text, origin);
    allowKeys(c, j, "", {"name", "description", "sky", "tone", "light", "fog", "palette", "model_colors", "edges",
                         "shadow_map", "windows", "height_scale", "shadows",
                         "geometry_lod"});
    render::Style s;
    // Defaults for rows a style leaves out come from the built-in default look.
    s.palette.fill({glm::vec3(0.5f), glm::vec3(0.7f), glm::vec3(0.9f)});
    if (j.contains("name")) s.name = string(c, j["name"], "/name");
    if (j.contains("description")) string(c, j["description"], "/description");
    if (j.contains("sky")) s.sky = color(c, j["sky"], "/sky");
    if (j.contains("tone")) parseTone(c, j["tone"], s.tone);
    if (j.contains("light")) parseLightStyle(c, j["light"], s.light);
    if (j.contains("fog")) parseFog(c, j["fog"], s.fog);
    if (j.contains("palette")) parsePalette(c, j["palette"], s);
    deriveMissingRows(j.contains("palette") ? j["palette"] : json::object(), s);
    if (j.contains("model_colors")) parseModelColors(c, j["model_colors"], s.modelColors);
    s.edges = defaultEdgeStyle();
    if (j.contains("edges")) parseEdgeStyle(c, j["edges"], s.edges);
    if (j.contains("shadow_map")) parseShadowMapStyle(c, j["shadow_map"], s.shadowMap);
    if (j.contains("windows")) parseWindowStyle(c, j["windows"], s.windows);
    if (j.contains("height_scale")) parseHeightScaleStyle(c, j["height_scale"], s.heightScale);
    if (j.contains("shadows")) parseShadowStyle(c, j["shadows"], s.shadows);
    if (j.contains("geometry_lod")) parseGeometryLodStyle(c, j["geometry_lod"], s.geometryLod);
    return s;
}

std::vector<std::string> builtinStyleNames() {
    std::vector<std::string> names;
    for (size_t i = 0; i < styles::kBuiltinCount; ++i) names.emplace_back(styles::kBuiltins[i].name);
    return names;
}

render::Style loadStyle(const std::string& spec) {
    bool looksLikePath = spec.find('/') != std::string::npos || spec.find('.') != std::string::npos;
    if (!looksLikePath) {
        for (size_t i = 0; i < styles::kBuiltinCount; ++i)
            if (spec == styles::kBuiltins[i].name) return parseStyle(styles::kBuiltins[i].json, spec + ".json");
        std::string list;
        for (const auto& n : builtinStyleNames()) list += (list.empty() ? "" : ", ") + n;
        throw Error("--style " + spec + ": no such built-in style (have " + list + "; or give a .json path)");
    }
    return parseStyle(readSmallFile(spec, "style"), spec);
}

}  // namespace vedute::render
