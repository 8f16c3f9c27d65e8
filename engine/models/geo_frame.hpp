// Earth-centred models placed upright (issue 15). Real city data mostly
// comes in earth-centred, earth-fixed (ECEF) coordinates: 3D Tiles tilesets
// (root.transform), GLBs with an ECEF node translation or CESIUM_RTC. Taken
// as they are, "up" is the direction from the Earth's centre, tilted by the
// latitude, and floats lose centimetres at 6,370 km. A model found about one
// Earth radius from the origin is therefore placed in the local
// east-north-up (ENU) frame at its centre on the WGS84 ellipsoid, in double
// precision: x east, y north, z up, metres.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string>

namespace vedute::models {

// WGS84 (EPSG:4326 / 4978).
inline constexpr double kWgs84SemiMajorM = 6378137.0;
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;

struct GeoFrame {
    bool geocentric = false;       // false: the model's own frame (the rest is unset)
    glm::dvec3 originEcef{0.0};    // the local origin, ECEF metres
    double latitudeDeg = 0.0;      // geodetic, of the origin
    double longitudeDeg = 0.0;
    double heightM = 0.0;          // above the ellipsoid
    glm::dmat4 ecefToLocal{1.0};   // ECEF -> ENU at the origin (a rigid motion)
    glm::dmat4 localToEcef{1.0};   // its inverse
    // One line for the user: "east-north-up at 52.01234 N, 4.35678 E, 12.3 m (WGS84)",
    // or "the model's own (not geocentric)".
    std::string describe() const;
};

// Whether a point lies about one Earth radius from the origin (between
// 6,000 and 6,600 km: from below the deepest trench to above any city),
// i.e. is ECEF rather than local coordinates. A local model's coordinates
// in metres never get there; projected ones mostly do not, and those that
// do (UTM south of the equator: northing up to 10,000 km) have an easting
// under 1,000 km and z near the ground, which is left out; and the point
// must lie between 40 km below the ellipsoid (the centre of a model up to
// 1,400 km across) and 12 km above it, which Web Mercator and Gauss-Krueger
// coordinates 6,000 km out do not.
bool looksGeocentric(const glm::dvec3& p);

glm::dvec3 geodeticToEcef(double latitudeDeg, double longitudeDeg, double heightM);
// The geodetic coordinates of an ECEF point (Bowring's method with two
// refinements: sub-millimetre on and near the ellipsoid).
void ecefToGeodetic(const glm::dvec3& ecef, double& latitudeDeg, double& longitudeDeg, double& heightM);

// The ENU frame whose origin is `ecef` (its height kept: the origin is the
// point itself, not its foot on the ellipsoid), z along the ellipsoid normal.
GeoFrame enuFrameAt(const glm::dvec3& ecef);

}  // namespace vedute::models
