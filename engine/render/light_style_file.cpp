#include "render/light_style_file.hpp"
#include "render/style_limits.hpp"

#include "render/sun_position.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace vedute::render {

using namespace json_checks;
namespace L = limits;
using nlohmann::json;

namespace {

// Named lights. "upper_left": from the upper left of the image whatever
// the view (the cartographic convention for relief and static maps).
struct LightPreset {
    const char* name;
    LightStyle light;
};
const LightPreset kPresets[] = {
    {"upper_left", {315.0f, 45.0f, LightSpace::Camera}},
};

void parsePreset(const Ctx& c, const json& j, LightStyle& l) {
    const std::string name = string(c, j, "/light/preset");
    for (const LightPreset& p : kPresets)
        if (name == p.name) {
            l = p.light;
            return;
        }
    std::string list;
    for (const LightPreset& p : kPresets) list += (list.empty() ? "" : ", ") + std::string(p.name);
    c.fail("/light/preset", "unknown preset \"" + name + "\" (have " + list + ")");
}

// "YYYY-MM-DD", a real Gregorian date from 1901 to 2099 (NOAA's range).
void parseDate(const Ctx& c, const json& j, SunTime& t) {
    const std::string path = "/light/sun/date", s = string(c, j, path);
    int y = 0, m = 0, d = 0;
    char tail = 0;
    if (s.size() != 10 || std::sscanf(s.c_str(), "%4d-%2d-%2d%c", &y, &m, &d, &tail) != 3)
        c.fail(path, "expected \"YYYY-MM-DD\" (got \"" + s + "\")");
    static const int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    if (y < 1901 || y > 2099) c.fail(path, "the year must be between 1901 and 2099 (got " + std::to_string(y) + ")");
    if (m < 1 || m > 12 || d < 1 || d > kDays[m - 1] + (m == 2 && leap ? 1 : 0))
        c.fail(path, "no such date (got \"" + s + "\")");
    t.year = y;
    t.month = m;
    t.day = d;
}

// "HH:MM" or "HH:MM:SS", local time.
void parseTime(const Ctx& c, const json& j, SunTime& t) {
    const std::string path = "/light/sun/time", s = string(c, j, path);
    int h = 0, m = 0, sec = 0;
    char tail = 0;
    const bool hm = s.size() == 5 && std::sscanf(s.c_str(), "%2d:%2d%c", &h, &m, &tail) == 2;
    const bool hms = s.size() == 8 && std::sscanf(s.c_str(), "%2d:%2d:%2d%c", &h, &m, &sec, &tail) == 3;
    if (!hm && !hms) c.fail(path, "expected \"HH:MM\" or \"HH:MM:SS\" (got \"" + s + "\")");
    if (h < 0 || h > 23 || m < 0 || m > 59 || sec < 0 || sec > 59) c.fail(path, "no such time (got \"" + s + "\")");
    t.hours = h + m / 60.0 + sec / 3600.0;
}

// The sun's apparent direction, in the world: azimuth clockwise from
// north (+Y), as LightSpace::World reads it.
void parseSun(const Ctx& c, const json& j, LightStyle& l) {
    allowKeys(c, j, "/light/sun", {"date", "time", "utc_offset", "latitude", "longitude"});
    for (const char* k : {"date", "time", "latitude", "longitude"})
        if (!j.contains(k)) c.fail("/light/sun", std::string("missing \"") + k + "\"");
    SunTime t;
    parseDate(c, j["date"], t);
    parseTime(c, j["time"], t);
    if (j.contains("utc_offset")) t.utcOffsetHours = number(c, j["utc_offset"], "/light/sun/utc_offset", -12.0f, 14.0f);
    const float lat = number(c, j["latitude"], "/light/sun/latitude", -90.0f, 90.0f);
    const float lon = number(c, j["longitude"], "/light/sun/longitude", -180.0f, 180.0f);
    const SunPosition p = sunPosition(t, lat, lon);
    if (p.elevationDeg <= 0.0) {
        std::ostringstream why;
        why.precision(3);
        why << "the sun is below the horizon then (elevation " << p.elevationDeg << " degrees)";
        c.fail("/light/sun", why.str());
    }
    l = {float(p.azimuthDeg), float(p.elevationDeg), LightSpace::World};
}

}  // namespace

std::vector<NamedLight> lightPresets() {
    std::vector<NamedLight> out;
    for (const LightPreset& p : kPresets) out.push_back({p.name, p.light});
    return out;
}

void parseLightStyle(const Ctx& c, const json& j, LightStyle& l) {
    allowKeys(c, j, "/light", {"azimuth", "elevation", "relative_to", "preset", "sun"});
    if (j.contains("sun")) {
        for (const char* k : {"azimuth", "elevation", "relative_to", "preset"})
            if (j.contains(k)) c.fail("/light/sun", std::string("gives the direction: \"") + k + "\" cannot go with it");
        parseSun(c, j["sun"], l);
        return;
    }
    if (j.contains("preset")) parsePreset(c, j["preset"], l);  // explicit keys below adjust it
    if (j.contains("azimuth")) l.azimuthDeg = number(c, j["azimuth"], "/light/azimuth", L::kAzimuth.lo, L::kAzimuth.hi);
    if (j.contains("elevation")) l.elevationDeg = number(c, j["elevation"], "/light/elevation", L::kElevation.lo, L::kElevation.hi);
    if (j.contains("relative_to")) {
        const json& r = j["relative_to"];
        if (r == "world") l.space = LightSpace::World;
        else if (r == "camera") l.space = LightSpace::Camera;
        else c.fail("/light/relative_to", "must be \"world\" or \"camera\" (got " + r.dump() + ")");
    }
}

}  // namespace vedute::render
