// The sun's position (NOAA's equations) against published values, and the
// style's "light" presets: "upper_left", a world azimuth/elevation, and
// "sun" for a date, time and place, with one-line errors for bad values.
#include "render/camera.hpp"
#include "render/style_file.hpp"
#include "render/sun_position.hpp"
#include "test_support.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace vedute;
using render::SunPosition;
using render::SunTime;

namespace {

constexpr double kTolerance = 0.5;  // degrees (published values vs NOAA's equations)

render::Style styleWithLight(const std::string& light) {
    return render::parseStyle(R"({"light": )" + light + "}", "light.json");
}

std::string lightError(const std::string& light) {
    return test::errorOf([&] { styleWithLight(light); });
}

}  // namespace

// Reda & Andreas (2004), "Solar position algorithm for solar radiation
// applications", the worked example (NREL SPA): Golden, Colorado,
// 2003-10-17 12:30:30 local time (UTC-7): zenith 50.11162, azimuth 194.34024.
TEST(SunPosition, MatchesTheSpaWorkedExample) {
    const SunPosition p = render::sunPosition({2003, 10, 17, 12.0 + 30.0 / 60.0 + 30.0 / 3600.0, -7.0}, 39.742476,
                                              -105.1786);
    EXPECT_NEAR(p.elevationDeg, 90.0 - 50.11162, kTolerance);
    EXPECT_NEAR(p.azimuthDeg, 194.34024, kTolerance);
    // NOAA's equations are far closer than the tolerance here.
    EXPECT_NEAR(p.elevationDeg, 90.0 - 50.11162, 0.05);
    EXPECT_NEAR(p.azimuthDeg, 194.34024, 0.05);
}

// Meeus, "Astronomical Algorithms", example 7.a: 1957 October 4.81 is JD 2436116.31.
TEST(SunPosition, JulianDayOfMeeusExample) {
    EXPECT_NEAR(render::julianDay(1957, 10, 4, 0.81 * 24.0), 2436116.31, 1e-6);
    EXPECT_NEAR(render::julianDay(2000, 1, 1, 12.0), 2451545.0, 1e-9);  // J2000.0
}

// The June solstice of 2024 fell on June 20, 20:51 UTC (USNO): the sun's
// declination was +23.44, so at local solar noon on the Tropic of Cancer it
// stands overhead, and at 51.5 N it culminates at 90 - 51.5 + 23.44, due south.
TEST(SunPosition, SolsticeNoonElevations) {
    // Solar noon at longitude 0 on June 20, 2024 is about 12:01:50 UTC (equation of time -1.8 min).
    const SunTime noon{2024, 6, 20, 12.0 + 1.8 / 60.0, 0.0};
    EXPECT_NEAR(render::sunPosition(noon, 23.44, 0.0).elevationDeg, 90.0, kTolerance);
    const SunPosition london = render::sunPosition(noon, 51.5, 0.0);
    EXPECT_NEAR(london.elevationDeg, 90.0 - 51.5 + 23.44, kTolerance);
    EXPECT_NEAR(london.azimuthDeg, 180.0, 1.0);
    // South of the sun it culminates due north.
    const double north = render::sunPosition(noon, -33.9, 0.0).azimuthDeg;
    EXPECT_LT(std::min(north, 360.0 - north), 1.0) << north;
    // Morning in the east, afternoon in the west; the UTC offset shifts the local clock.
    EXPECT_LT(render::sunPosition({2024, 6, 20, 9.0, 0.0}, 51.5, 0.0).azimuthDeg, 180.0);
    EXPECT_GT(render::sunPosition({2024, 6, 20, 15.0, 0.0}, 51.5, 0.0).azimuthDeg, 180.0);
    const SunPosition cest = render::sunPosition({2024, 6, 20, 14.0 + 1.8 / 60.0, 2.0}, 51.5, 0.0);
    EXPECT_NEAR(cest.elevationDeg, london.elevationDeg, 1e-6);
}

TEST(LightStyle, SunPresetSetsAWorldDirection) {
    const render::Style s = styleWithLight(
        R"({"sun": {"date": "2003-10-17", "time": "12:30:30", "utc_offset": -7, "latitude": 39.742476, "longitude": -105.1786}})");
    EXPECT_EQ(s.light.space, render::LightSpace::World);
    EXPECT_NEAR(s.light.azimuthDeg, 194.34, kTolerance);
    EXPECT_NEAR(s.light.elevationDeg, 90.0 - 50.11, kTolerance);
    // Azimuth clockwise from north (+Y): a sun in the south-south-west lights from -Y, slightly -X.
    render::Camera cam;
    const glm::vec3 L = render::lightDirection(s.light, cam);
    EXPECT_LT(L.y, -0.5f);
    EXPECT_LT(L.x, 0.0f);
    EXPECT_NEAR(std::asin(L.z) * 180.0 / 3.14159265358979, 90.0 - 50.11, kTolerance);
}

TEST(LightStyle, UpperLeftPresetLightsFromTheImagesUpperLeft) {
    const render::Style s = styleWithLight(R"({"preset": "upper_left"})");
    EXPECT_EQ(s.light.space, render::LightSpace::Camera);
    // A plan view, north up: the light comes from the north-west, above.
    render::Camera top;
    top.eye = {0.0f, 0.0f, 500.0f};
    top.target = {0.0f, 0.0f, 0.0f};
    top.up = {0.0f, 1.0f, 0.0f};
    const glm::vec3 L = render::lightDirection(s.light, top);
    EXPECT_LT(L.x, -0.3f);
    EXPECT_GT(L.y, 0.3f);
    EXPECT_GT(L.z, 0.3f);
    // Explicit keys adjust a preset.
    EXPECT_NEAR(styleWithLight(R"({"preset": "upper_left", "elevation": 30})").light.elevationDeg, 30.0f, 1e-6f);
}

TEST(LightStyle, BadValuesAreOneLineErrors) {
    struct Case {
        const char* light;
        const char* expected;
    };
    const Case cases[] = {
        {R"({"preset": "sunset"})", "light.json: /light/preset: unknown preset \"sunset\" (have upper_left)"},
        {R"({"sun": {"date": "2024-02-30", "time": "12:00", "latitude": 0, "longitude": 0}})",
         "light.json: /light/sun/date: no such date (got \"2024-02-30\")"},
        {R"({"sun": {"date": "24-06-21", "time": "12:00", "latitude": 0, "longitude": 0}})",
         "light.json: /light/sun/date: expected \"YYYY-MM-DD\" (got \"24-06-21\")"},
        {R"({"sun": {"date": "2024-06-21", "time": "25:00", "latitude": 0, "longitude": 0}})",
         "light.json: /light/sun/time: no such time (got \"25:00\")"},
        {R"({"sun": {"date": "2024-06-21", "time": "12:00", "latitude": 91, "longitude": 0}})",
         "light.json: /light/sun/latitude: must be between -90 and 90 (got 91)"},
        {R"({"sun": {"date": "2024-06-21", "time": "12:00", "longitude": 0}})",
         "light.json: /light/sun: missing \"latitude\""},
        {R"({"sun": {"date": "2024-06-21", "time": "12:00", "latitude": 0, "longitude": 0}, "azimuth": 10})",
         "light.json: /light/sun: gives the direction: \"azimuth\" cannot go with it"},
        {R"({"sun": {"date": "2024-06-21", "time": "00:00", "latitude": 51.5, "longitude": 0}})",
         "light.json: /light/sun: the sun is below the horizon then (elevation -"},
        {R"({"sun": {"date": "2024-06-21", "time": "12:00", "latitude": 0, "longitude": 0, "tz": 1}})",
         "light.json: /light/sun/tz: unknown key"},
    };
    for (const Case& c : cases) {
        const std::string err = lightError(c.light);
        EXPECT_EQ(err.rfind(c.expected, 0), 0u) << c.light << "\n  got: " << err;
        EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    }
}
