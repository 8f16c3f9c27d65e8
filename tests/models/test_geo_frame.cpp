// The earth-centred frame (issue 15): WGS84 conversions both ways, and the
// east-north-up frame at a point: upright, metric, and exact in double.
#include "models/geo_frame.hpp"
#include "test_random.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

using namespace vedute::models;

namespace {

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

}  // namespace

TEST(GeoFrame, KnownPointsOfTheEllipsoid) {
    const glm::dvec3 equator = geodeticToEcef(0.0, 0.0, 0.0);
    EXPECT_NEAR(equator.x, kWgs84SemiMajorM, 1e-6);
    EXPECT_NEAR(equator.y, 0.0, 1e-6);
    const glm::dvec3 pole = geodeticToEcef(90.0, 0.0, 0.0);
    EXPECT_NEAR(pole.z, kWgs84SemiMajorM * (1.0 - kWgs84Flattening), 1e-6);  // 6,356,752.314 m
    EXPECT_NEAR(pole.z, 6356752.314, 1e-3);
    const glm::dvec3 east = geodeticToEcef(0.0, 90.0, 100.0);
    EXPECT_NEAR(east.y, kWgs84SemiMajorM + 100.0, 1e-6);
}

TEST(GeoFrame, GeodeticRoundTripsToAMillimetre) {
    vedute::test::Rng rng{15};
    for (int k = 0; k < 2000; ++k) {
        const double lat = rng.range(-89.99f, 89.99f), lon = rng.range(-180.0f, 180.0f), h = rng.range(-500.0f, 9000.0f);
        double lat2 = 0, lon2 = 0, h2 = 0;
        ecefToGeodetic(geodeticToEcef(lat, lon, h), lat2, lon2, h2);
        ASSERT_NEAR(lat2, lat, 1e-9) << k;  // 1e-9 degrees: 0.1 mm
        ASSERT_NEAR(lon2, lon, 1e-9) << k;
        ASSERT_NEAR(h2, h, 1e-3) << k;
    }
    double lat = 0, lon = 0, h = 0;
    ecefToGeodetic(geodeticToEcef(90.0, 0.0, 12.0), lat, lon, h);  // the pole itself
    EXPECT_NEAR(lat, 90.0, 1e-9);
    EXPECT_NEAR(h, 12.0, 1e-3);
}

TEST(GeoFrame, EastNorthUpIsUprightAndMetric) {
    const double lat = 52.0116, lon = 4.3571;  // Delft
    const glm::dvec3 origin = geodeticToEcef(lat, lon, 5.0);
    const GeoFrame f = enuFrameAt(origin);
    ASSERT_TRUE(f.geocentric);
    EXPECT_NEAR(f.latitudeDeg, lat, 1e-9);
    EXPECT_NEAR(f.longitudeDeg, lon, 1e-9);
    EXPECT_NEAR(f.heightM, 5.0, 1e-4);
    const glm::dvec3 o = apply(f.ecefToLocal, origin);
    EXPECT_LT(glm::length(o), 1e-6);  // the origin itself, exact in double
    // 30 m above it on the ellipsoid normal is 30 m up.
    const glm::dvec3 up = apply(f.ecefToLocal, geodeticToEcef(lat, lon, 35.0));
    EXPECT_NEAR(up.z, 30.0, 1e-6);
    EXPECT_NEAR(glm::length(glm::dvec2(up)), 0.0, 1e-6);
    // A little north is +y, a little east is +x, both level to the curvature.
    const glm::dvec3 north = apply(f.ecefToLocal, geodeticToEcef(lat + 0.001, lon, 5.0));  // ~111 m
    EXPECT_GT(north.y, 110.0);
    EXPECT_NEAR(north.x, 0.0, 1e-6);
    EXPECT_NEAR(north.z, 0.0, 0.01);  // the Earth drops ~1 mm over 111 m
    const glm::dvec3 east = apply(f.ecefToLocal, geodeticToEcef(lat, lon + 0.001, 5.0));  // ~68.6 m
    EXPECT_GT(east.x, 68.0);
    EXPECT_LT(east.x, 69.0);
    EXPECT_NEAR(east.y, 0.0, 0.01);
    // Rigid: the inverse undoes it, lengths are kept.
    const glm::dvec3 p = origin + glm::dvec3(123.0, -45.0, 67.0);
    EXPECT_LT(glm::length(apply(f.localToEcef, apply(f.ecefToLocal, p)) - p), 1e-6);
    EXPECT_NEAR(glm::length(apply(f.ecefToLocal, p)), glm::length(glm::dvec3(123.0, -45.0, 67.0)), 1e-6);
    EXPECT_NE(f.describe().find("52.01160 N, 4.35710 E"), std::string::npos) << f.describe();
}

TEST(GeoFrame, OnlyCoordinatesAboutAnEarthRadiusOutAreGeocentric) {
    EXPECT_TRUE(looksGeocentric(geodeticToEcef(35.68, 139.77, 40.0)));  // Tokyo
    EXPECT_TRUE(looksGeocentric(geodeticToEcef(-33.9, 18.4, 0.0)));
    EXPECT_FALSE(looksGeocentric({0.0, 0.0, 0.0}));
    EXPECT_FALSE(looksGeocentric({85000.0, 446000.0, 10.0}));    // RD New (Dutch national grid)
    EXPECT_FALSE(looksGeocentric({500000.0, 5800000.0, 30.0}));  // UTM: 5.82e6 m, below an Earth radius
    EXPECT_FALSE(looksGeocentric({261000.0, 6243000.0, 20.0}));  // UTM 34S (Cape Town): 6.25e6 m out
    EXPECT_FALSE(looksGeocentric({1.29e6, 6.13e6, 520.0}));   // Web Mercator (Munich): 6.27e6 m out
    EXPECT_FALSE(looksGeocentric({2.55e6, 5.65e6, 100.0}));   // Gauss-Krueger zone 2: 6.2e6 m out
    EXPECT_TRUE(looksGeocentric(geodeticToEcef(27.99, 86.93, 8849.0)));  // the top of Everest
    EXPECT_FALSE(looksGeocentric({NAN, 6.4e6, 0.0}));
    EXPECT_FALSE(enuFrameAt({0.0, 0.0, 0.0}).describe().empty());
    EXPECT_EQ(GeoFrame{}.describe(), "the model's own (not geocentric)");
}
