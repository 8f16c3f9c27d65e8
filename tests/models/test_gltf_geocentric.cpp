// Earth-centred glTF models placed upright (issue 15): a box city at an ECEF
// point, by a node translation or CESIUM_RTC, loads level in its
// east-north-up frame with its boxes' sizes and places kept; a local model
// is left as it was; LoadOptions::up turns a file by its up vector and
// turns the placement off.
#include "geo_test_city.hpp"
#include "gltf_test_util.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace {

using namespace gltf_test;
using geo_test::Placement;
namespace models = vedute::models;

constexpr double kCm = 0.01;
const double kCos10 = std::cos(10.0 * 3.14159265358979323846 / 180.0);

LoadedModel loadCity(const TempDir& tmp, const std::string& glb, const LoadOptions& opts = {}) {
    return loadGltf(tmp.file("city.glb", glb).string(), opts);
}

// The share of triangle area facing up (roofs) or sideways (walls), each
// within 10 degrees; the boxes' floors are the rest.
double uprightShare(const LoadedModel& m) {
    double upright = 0, total = 0;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) {
        const auto& a = m.mesh.vertices[m.mesh.indices[t]].pos;
        const auto& b = m.mesh.vertices[m.mesh.indices[t + 1]].pos;
        const auto& c = m.mesh.vertices[m.mesh.indices[t + 2]].pos;
        const glm::dvec3 n = glm::cross(glm::dvec3(b - a), glm::dvec3(c - a));
        const double area = glm::length(n) * 0.5, up = n.z / glm::length(n);
        total += area;
        if (up >= kCos10 || std::fabs(up) <= std::sqrt(1.0 - kCos10 * kCos10)) upright += area;
    }
    return upright / total;
}

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
};

// Each object's bounds, its positions put back in the output frame (plus the origin).
std::vector<Box> objectBounds(const LoadedModel& m) {
    std::vector<Box> out;
    for (const auto& r : m.mesh.buildings) {
        Box b;
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
            const glm::dvec3 p = glm::dvec3(m.mesh.vertices[m.mesh.indices[k]].pos) + m.origin;
            b.lo = glm::min(b.lo, p);
            b.hi = glm::max(b.hi, p);
        }
        out.push_back(b);
    }
    return out;
}

struct Place {
    const char* name;
    double lat, lon, height;
};

void PrintTo(const Place& p, std::ostream* os) { *os << p.name; }

const Place kPlaces[] = {{"Tokyo", 35.681236, 139.767125, 40.0},
                         {"Delft", 52.011577, 4.357068, 0.0},
                         {"SaoPaulo", -23.550520, -46.633308, 760.0}};

class Geocentric : public ::testing::TestWithParam<std::tuple<Place, Placement>> {};

TEST_P(Geocentric, BoxCityStandsUprightWhereItIs) {
    const auto [place, placement] = GetParam();
    TempDir tmp;
    const std::string glb = geo_test::cityGlb(placement, place.lat, place.lon, place.height);
    const LoadedModel m = loadCity(tmp, glb);
    checkInvariants(m);
    ASSERT_TRUE(m.geoFrame.geocentric) << m.geoFrame.describe();
    EXPECT_NEAR(m.geoFrame.latitudeDeg, place.lat, 1e-6);
    EXPECT_NEAR(m.geoFrame.longitudeDeg, place.lon, 1e-6);
    EXPECT_NEAR(m.geoFrame.heightM, place.height, kCm);
    EXPECT_EQ(m.geoFrame.describe().find("-0.0 m"), std::string::npos) << m.geoFrame.describe();
    EXPECT_LT(glm::length(m.origin), kCm) << "the origin is the frame's";
    EXPECT_GE(uprightShare(m), 0.75);

    // Each box where it was authored (x east, y north, z up from the point):
    // sizes, heights and distances kept to a centimetre.
    ASSERT_EQ(m.mesh.buildings.size(), geo_test::kCity.size());
    const std::vector<Box> got = objectBounds(m);
    for (size_t b = 0; b < got.size(); ++b) {
        SCOPED_TRACE("box " + std::to_string(b));
        EXPECT_EQ(m.objectNames[b], "box " + std::to_string(b));
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(got[b].lo[k], geo_test::kCity[b].lo[k], kCm);
            EXPECT_NEAR(got[b].hi[k], geo_test::kCity[b].hi[k], kCm);
        }
        EXPECT_NEAR(got[b].hi.z - got[b].lo.z, geo_test::kCity[b].hi.z - geo_test::kCity[b].lo.z, kCm);
        for (size_t o = 0; o < b; ++o) {
            const glm::dvec3 want = (geo_test::kCity[b].lo + geo_test::kCity[b].hi - geo_test::kCity[o].lo -
                                     geo_test::kCity[o].hi) * 0.5;
            EXPECT_NEAR(glm::length((got[b].lo + got[b].hi - got[o].lo - got[o].hi) * 0.5), glm::length(want), kCm);
        }
    }
}

// The same file with the up axis given: the placement is off (the user
// knows better), and the city is as tilted as its coordinates say.
TEST_P(Geocentric, AnExplicitUpAxisLeavesItAsItIs) {
    const auto [place, placement] = GetParam();
    TempDir tmp;
    const std::string glb = geo_test::cityGlb(placement, place.lat, place.lon, place.height);
    LoadOptions yUp;
    yUp.zUp = false;
    LoadOptions upVector;
    upVector.up = glm::dvec3(0, 1, 0);
    for (const LoadOptions& opts : {yUp, upVector}) {
        const LoadedModel m = loadCity(tmp, glb, opts);
        EXPECT_FALSE(m.geoFrame.geocentric);
        EXPECT_GT(glm::length(m.origin), 6.0e6);
        EXPECT_LT(uprightShare(m), 0.5) << "tilted by the latitude";
    }
}

INSTANTIATE_TEST_SUITE_P(Places, Geocentric,
                         ::testing::Combine(::testing::ValuesIn(kPlaces),
                                            ::testing::Values(Placement::NodeTranslation, Placement::Rtc)),
                         [](const auto& param) {
                             return std::string(std::get<0>(param.param).name) +
                                    (std::get<1>(param.param) == Placement::Rtc ? "_Rtc" : "_Node");
                         });

void expectSameVertices(const LoadedModel& a, const LoadedModel& b) {
    ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
    EXPECT_EQ(a.origin, b.origin);
    for (size_t v = 0; v < a.mesh.vertices.size(); ++v) {
        ASSERT_EQ(a.mesh.vertices[v].pos, b.mesh.vertices[v].pos) << "vertex " << v;
        ASSERT_EQ(a.mesh.vertices[v].normal, b.mesh.vertices[v].normal) << "vertex " << v;
    }
}

// A model in local coordinates is not moved: the same vertices, bit for
// bit, as with the up axis given, and its boxes where the file puts them.
TEST(GeocentricNot, ALocalModelIsUnchanged) {
    TempDir tmp;
    const std::string glb = geo_test::cityGlb(Placement::Local);
    const LoadedModel guessed = loadCity(tmp, glb);
    EXPECT_FALSE(guessed.geoFrame.geocentric);
    LoadOptions yUp;
    yUp.zUp = false;
    expectSameVertices(guessed, loadCity(tmp, glb, yUp));
    LoadOptions upVector;
    upVector.up = glm::dvec3(0, 2, 0);  // any length: +Y is glTF's up
    expectSameVertices(guessed, loadCity(tmp, glb, upVector));
    const std::vector<Box> got = objectBounds(guessed);
    ASSERT_EQ(got.size(), geo_test::kCity.size());
    for (size_t b = 0; b < got.size(); ++b)
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(got[b].lo[k], geo_test::kCity[b].lo[k], 1e-4) << "box " << b;
            EXPECT_NEAR(got[b].hi[k], geo_test::kCity[b].hi[k], 1e-4) << "box " << b;
        }
}

// Far from the origin but not an Earth radius (a national grid, say): recentred, not placed.
TEST(GeocentricNot, ProjectedCoordinatesAreNotPlaced) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {10, 20, 10}), kBoxIndices);
    doc["nodes"][0]["translation"] = {155000.0, 0.0, -463000.0};  // Dutch RD, Y-up
    const LoadedModel m = loadGltf(tmp.file("rd.gltf", doc.dump()).string(), {});
    EXPECT_FALSE(m.geoFrame.geocentric);
    EXPECT_NEAR(m.origin.x, 155005.0, 1e-6);
    EXPECT_NEAR(m.origin.y, 462995.0, 1e-6);  // glTF z -10..0 is y 0..10 south of 463,000
    EXPECT_NEAR(m.origin.z, 0.0, 1e-6);
}

// LoadOptions::up: a file whose up is +X (the city turned so) stands upright
// when told so, and only then.
TEST(UpVector, TurnsTheFileSoItsUpIsZ) {
    TempDir tmp;
    // Local (x, y, z) stored as file Z-up (z, -y, x), i.e. glTF (z, x, y): up is the file's +X.
    const glm::dmat3 upIsX(glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0));
    const std::string glb = geo_test::cityGlb(Placement::Local, 0, 0, 0, upIsX);
    LoadOptions opts;
    opts.up = glm::dvec3(3, 0, 0);
    const LoadedModel m = loadCity(tmp, glb, opts);
    checkInvariants(m);
    EXPECT_FALSE(m.geoFrame.geocentric);
    const std::vector<Box> got = objectBounds(m);
    ASSERT_EQ(got.size(), geo_test::kCity.size());
    for (size_t b = 0; b < got.size(); ++b) {
        EXPECT_NEAR(got[b].lo.z, geo_test::kCity[b].lo.z, 1e-4) << "box " << b;
        EXPECT_NEAR(got[b].hi.z, geo_test::kCity[b].hi.z, 1e-4) << "box " << b;
    }
    const std::vector<Box> asYUp = objectBounds(loadCity(tmp, glb));
    EXPECT_GT(std::fabs(asYUp[2].hi.z - asYUp[2].lo.z - 60.0), 1.0) << "read as Y-up it lies on its side";
}

// A caller that sets zUp (the tileset loader: 3D Tiles content is Y-up)
// keeps its convention whatever up vector its options carry.
TEST(UpVector, ZUpWins) {
    TempDir tmp;
    const std::string glb = geo_test::cityGlb(Placement::Local);
    LoadOptions yUp;
    yUp.zUp = false;
    LoadOptions both = yUp;
    both.up = glm::dvec3(1, 0, 0);
    expectSameVertices(loadCity(tmp, glb, yUp), loadCity(tmp, glb, both));
}

TEST(UpVector, ZeroOrNotFiniteIsAnError) {
    TempDir tmp;
    const std::string glb = geo_test::cityGlb(Placement::Local);
    for (const glm::dvec3 up : {glm::dvec3(0.0), glm::dvec3(std::nan(""), 1, 0),
                                glm::dvec3(std::numeric_limits<double>::infinity(), 0, 0)}) {
        LoadOptions opts;
        opts.up = up;
        const std::string e = vedute::test::errorOf([&] { loadCity(tmp, glb, opts); });
        EXPECT_NE(e.find("the up direction must be a non-zero vector"), std::string::npos) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

}  // namespace
