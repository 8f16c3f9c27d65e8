#include "render/sun_position.hpp"

#include <algorithm>
#include <cmath>

namespace vedute::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double d) { return d * kPi / 180.0; }
double deg(double r) { return r * 180.0 / kPi; }
double wrap360(double d) { return d - 360.0 * std::floor(d / 360.0); }

// The sun's declination and the equation of time (minutes) at Julian century T.
struct SunOrbit {
    double declinationDeg, equationOfTimeMin;
};

SunOrbit sunOrbit(double T) {
    const double L0 = wrap360(280.46646 + T * (36000.76983 + T * 0.0003032));  // geometric mean longitude
    const double M = 357.52911 + T * (35999.05029 - 0.0001537 * T);            // mean anomaly
    const double e = 0.016708634 - T * (0.000042037 + 0.0000001267 * T);       // orbit eccentricity
    const double C = std::sin(rad(M)) * (1.914602 - T * (0.004817 + 0.000014 * T)) +
                     std::sin(rad(2 * M)) * (0.019993 - 0.000101 * T) + std::sin(rad(3 * M)) * 0.000289;
    const double omega = 125.04 - 1934.136 * T;
    const double apparentLong = L0 + C - 0.00569 - 0.00478 * std::sin(rad(omega));
    const double meanObliquity = 23.0 + (26.0 + (21.448 - T * (46.815 + T * (0.00059 - T * 0.001813))) / 60.0) / 60.0;
    const double obliquity = meanObliquity + 0.00256 * std::cos(rad(omega));
    const double declination = deg(std::asin(std::sin(rad(obliquity)) * std::sin(rad(apparentLong))));
    const double y = std::pow(std::tan(rad(obliquity / 2.0)), 2.0);
    const double eot = y * std::sin(2 * rad(L0)) - 2 * e * std::sin(rad(M)) +
                       4 * e * y * std::sin(rad(M)) * std::cos(2 * rad(L0)) - 0.5 * y * y * std::sin(4 * rad(L0)) -
                       1.25 * e * e * std::sin(2 * rad(M));
    return {declination, 4.0 * deg(eot)};
}

// Standard atmospheric refraction (degrees) at a true elevation (NOAA's fit).
double refraction(double elevationDeg) {
    const double e = elevationDeg;
    if (e > 85.0) return 0.0;
    const double t = std::tan(rad(e));
    double arcsec;
    if (e > 5.0) arcsec = 58.1 / t - 0.07 / (t * t * t) + 0.000086 / std::pow(t, 5.0);
    else if (e > -0.575) arcsec = 1735.0 + e * (-518.2 + e * (103.4 + e * (-12.79 + e * 0.711)));
    else arcsec = -20.772 / t;
    return arcsec / 3600.0;
}

}  // namespace

double julianDay(int year, int month, int day, double hoursUt) {
    if (month <= 2) {
        year -= 1;
        month += 12;
    }
    const int a = year / 100;
    const int b = 2 - a + a / 4;
    return std::floor(365.25 * (year + 4716)) + std::floor(30.6001 * (month + 1)) + day + b - 1524.5 + hoursUt / 24.0;
}

SunPosition sunPosition(const SunTime& t, double latitudeDeg, double longitudeDeg) {
    const double jd = julianDay(t.year, t.month, t.day, t.hours - t.utcOffsetHours);
    const SunOrbit orbit = sunOrbit((jd - 2451545.0) / 36525.0);
    // True solar time (minutes) and the hour angle (degrees, 0 at solar noon).
    const double solarMinutes =
        t.hours * 60.0 + orbit.equationOfTimeMin + 4.0 * longitudeDeg - 60.0 * t.utcOffsetHours;
    const double hourAngle = wrap360(solarMinutes / 4.0) - 180.0;
    const double lat = rad(latitudeDeg), dec = rad(orbit.declinationDeg);
    const double cosZenith =
        std::clamp(std::sin(lat) * std::sin(dec) + std::cos(lat) * std::cos(dec) * std::cos(rad(hourAngle)), -1.0, 1.0);
    const double zenith = std::acos(cosZenith);
    double azimuth;
    const double denom = std::cos(lat) * std::sin(zenith);
    if (std::abs(denom) < 1e-12) {
        azimuth = latitudeDeg > 0.0 ? 180.0 : 0.0;  // at a pole or overhead: any; face the equator
    } else {
        const double c = std::clamp((std::sin(lat) * cosZenith - std::sin(dec)) / denom, -1.0, 1.0);
        const double a = deg(std::acos(c));
        azimuth = hourAngle > 0.0 ? wrap360(a + 180.0) : wrap360(540.0 - a);
    }
    const double elevation = 90.0 - deg(zenith);
    return {azimuth, elevation + refraction(elevation)};
}

}  // namespace vedute::render
