#include "models/geo_frame.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <cstdio>

namespace vedute::models {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kE2 = kWgs84Flattening * (2.0 - kWgs84Flattening);  // first eccentricity squared
constexpr double kSemiMinorM = kWgs84SemiMajorM * (1.0 - kWgs84Flattening);

}  // namespace

std::string GeoFrame::describe() const {
    if (!geocentric) return "the model's own (not geocentric)";
    char buf[160];
    const double height = std::fabs(heightM) < 0.05 ? 0.0 : heightM;  // "0.0 m", not "-0.0 m"
    std::snprintf(buf, sizeof buf, "east-north-up at %.5f %c, %.5f %c, %.1f m (WGS84)", std::fabs(latitudeDeg),
                  latitudeDeg < 0 ? 'S' : 'N', std::fabs(longitudeDeg), longitudeDeg < 0 ? 'W' : 'E', height);
    return buf;
}

bool looksGeocentric(const glm::dvec3& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    const double r = glm::length(p);
    if (r < 6.0e6 || r > 6.6e6) return false;
    // A projected point (UTM, with its false northing south of the equator)
    // can lie that far out too: easting under 1,000 km, height under 10 km.
    // The ECEF points that look like that are within 0.1 degrees of the
    // equator near 90 E or 90 W: open ocean, Galapagos excepted.
    if (std::fabs(p.x) < 1.0e6 && std::fabs(p.z) < 1.0e4) return false;
    // And it lies near the ellipsoid: Web Mercator or Gauss-Krueger metres
    // can reach 6,000 km out too, but 90 km or more below the ground. The
    // centre of a model 1,400 km across lies 40 km below it (the chord).
    double lat = 0, lon = 0, h = 0;
    ecefToGeodetic(p, lat, lon, h);
    return h > -40000.0 && h < 12000.0;
}

glm::dvec3 geodeticToEcef(double latitudeDeg, double longitudeDeg, double heightM) {
    const double lat = latitudeDeg * kDeg, lon = longitudeDeg * kDeg;
    const double s = std::sin(lat), c = std::cos(lat);
    const double n = kWgs84SemiMajorM / std::sqrt(1.0 - kE2 * s * s);  // prime vertical radius
    return {(n + heightM) * c * std::cos(lon), (n + heightM) * c * std::sin(lon), (n * (1.0 - kE2) + heightM) * s};
}

void ecefToGeodetic(const glm::dvec3& p, double& latitudeDeg, double& longitudeDeg, double& heightM) {
    const double lon = std::atan2(p.y, p.x);
    const double rho = std::hypot(p.x, p.y);
    const double ep2 = kE2 / (1.0 - kE2);  // second eccentricity squared
    // Bowring's parametric start, then two fixed-point refinements of the latitude.
    double beta = std::atan2(p.z * kWgs84SemiMajorM, rho * kSemiMinorM);
    double lat = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double sb = std::sin(beta), cb = std::cos(beta);
        lat = std::atan2(p.z + ep2 * kSemiMinorM * sb * sb * sb, rho - kE2 * kWgs84SemiMajorM * cb * cb * cb);
        beta = std::atan2((1.0 - kWgs84Flattening) * std::sin(lat), std::cos(lat));
    }
    const double s = std::sin(lat), c = std::cos(lat);
    const double n = kWgs84SemiMajorM / std::sqrt(1.0 - kE2 * s * s);
    // Near the poles rho / cos(lat) is ill-conditioned: use z there.
    heightM = std::fabs(c) > 1e-3 ? rho / c - n : p.z / s - n * (1.0 - kE2);
    latitudeDeg = lat / kDeg;
    longitudeDeg = lon / kDeg;
}

GeoFrame enuFrameAt(const glm::dvec3& ecef) {
    GeoFrame f;
    f.geocentric = true;
    f.originEcef = ecef;
    ecefToGeodetic(ecef, f.latitudeDeg, f.longitudeDeg, f.heightM);
    const double lat = f.latitudeDeg * kDeg, lon = f.longitudeDeg * kDeg;
    const glm::dvec3 east(-std::sin(lon), std::cos(lon), 0.0);
    const glm::dvec3 north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
    const glm::dvec3 up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
    // Columns: the local axes in ECEF, then the origin.
    f.localToEcef = glm::dmat4(glm::dvec4(east, 0.0), glm::dvec4(north, 0.0), glm::dvec4(up, 0.0), glm::dvec4(ecef, 1.0));
    // The rotation's inverse is its transpose.
    const glm::dmat3 r = glm::transpose(glm::dmat3(east, north, up));
    f.ecefToLocal = glm::dmat4(r);
    f.ecefToLocal[3] = glm::dvec4(-(r * ecef), 1.0);
    return f;
}

}  // namespace vedute::models
