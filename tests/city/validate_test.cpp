#include "city/generator.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

using namespace vedute::city;

namespace {

// The message of the Error validate() throws for cfg, or "" if it accepts it.
std::string rejection(const GeneratorConfig& cfg) {
    try {
        validate(cfg);
    } catch (const vedute::Error& e) {
        return e.what();
    }
    return "";
}

GeneratorConfig with(const std::function<void(GeneratorConfig&)>& change) {
    GeneratorConfig cfg;
    change(cfg);
    return cfg;
}

// The message starts with the parameter name and is one line.
void expectNamed(const GeneratorConfig& cfg, const std::string& name) {
    const std::string msg = rejection(cfg);
    EXPECT_EQ(msg.rfind(name + ":", 0), 0u) << "message: '" << msg << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos);
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

TEST(CityValidate, DefaultConfigIsAccepted) { EXPECT_EQ(rejection(GeneratorConfig{}), ""); }

TEST(CityValidate, RejectsBuildingCountsOutOfRange) {
    expectNamed(with([](auto& c) { c.buildings = 0; }), "buildings");
    expectNamed(with([](auto& c) { c.buildings = kMaxBuildings + 1; }), "buildings");
    EXPECT_EQ(rejection(with([](auto& c) { c.buildings = kMaxBuildings; })), "");
    EXPECT_EQ(rejection(with([](auto& c) { c.buildings = 0; })), "buildings: must be between 1 and 16000000 (got 0)");
}

TEST(CityValidate, RejectsNonFiniteAndNegativeSizes) {
    expectNamed(with([](auto& c) { c.blockSize = kNaN; }), "blockSize");
    expectNamed(with([](auto& c) { c.blockSize = kInf; }), "blockSize");
    expectNamed(with([](auto& c) { c.blockSize = -110.0f; }), "blockSize");
    expectNamed(with([](auto& c) { c.streetWidth = -1.0f; }), "streetWidth");
    expectNamed(with([](auto& c) { c.arterialWidth = -24.0f; }), "arterialWidth");
    expectNamed(with([](auto& c) { c.arterialWidth = kNaN; }), "arterialWidth");
    expectNamed(with([](auto& c) { c.lotWidth = kNaN; }), "lotWidth");
    expectNamed(with([](auto& c) { c.lotDepth = -kInf; }), "lotDepth");
    expectNamed(with([](auto& c) { c.floorHeight = 0.0f; }), "floorHeight");
    expectNamed(with([](auto& c) { c.centreHeight = kNaN; }), "centreHeight");
    expectNamed(with([](auto& c) { c.edgeHeight = -3.0f; }), "edgeHeight");
}

TEST(CityValidate, RejectsStreetsTooWideForTheBlocks) {
    expectNamed(with([](auto& c) { c.arterialWidth = 60.0f; }), "arterialWidth");
    expectNamed(with([](auto& c) {
        c.streetWidth = 50.0f;
        c.arterialWidth = 20.0f;
    }), "streetWidth");
}

TEST(CityValidate, RejectsFractionsOutOfRange) {
    expectNamed(with([](auto& c) { c.jitter = 0.25f; }), "jitter");
    expectNamed(with([](auto& c) { c.jitter = -0.1f; }), "jitter");
    expectNamed(with([](auto& c) { c.parkFraction = 1.5f; }), "parkFraction");
    expectNamed(with([](auto& c) { c.squareFraction = kNaN; }), "squareFraction");
    expectNamed(with([](auto& c) {
        c.parkFraction = 0.5f;
        c.squareFraction = 0.5f;
    }), "parkFraction");
    expectNamed(with([](auto& c) { c.lShapeFraction = 2.0f; }), "lShapeFraction");
    expectNamed(with([](auto& c) { c.landmarkRate = -0.01f; }), "landmarkRate");
    expectNamed(with([](auto& c) { c.arterialEvery = 0; }), "arterialEvery");
}

TEST(CityValidate, RejectsBadRoofMix) {
    expectNamed(with([](auto& c) { c.roofMix = {0.0f, 0.0f, 0.0f, 0.0f}; }), "roofMix");
    expectNamed(with([](auto& c) { c.roofMix = {1.0f, -0.5f, 0.0f, 0.0f}; }), "roofMix");
    expectNamed(with([](auto& c) { c.roofMix = {1.0f, kNaN, 0.0f, 0.0f}; }), "roofMix");
    EXPECT_EQ(rejection(with([](auto& c) { c.roofMix = {0.0f, 0.0f, 1.0f, 0.0f}; })), "");
}

TEST(CityValidate, RejectsTreeDensitiesAndSpacingsOutOfRange) {
    expectNamed(with([](auto& c) { c.parkTreeDensity = -1.0f; }), "parkTreeDensity");
    expectNamed(with([](auto& c) { c.parkTreeDensity = kNaN; }), "parkTreeDensity");
    expectNamed(with([](auto& c) { c.parkTreeDensity = kMaxParkTreeDensity + 1.0f; }), "parkTreeDensity");
    expectNamed(with([](auto& c) { c.streetTreeSpacing = 3.0f; }), "streetTreeSpacing");
    expectNamed(with([](auto& c) { c.streetTreeSpacing = -16.0f; }), "streetTreeSpacing");
    expectNamed(with([](auto& c) { c.streetTreeSpacing = kInf; }), "streetTreeSpacing");
    expectNamed(with([](auto& c) { c.streetTreeSpacing = kNaN; }), "streetTreeSpacing");
    expectNamed(with([](auto& c) { c.streetTreeSpacing = 1001.0f; }), "streetTreeSpacing");
    EXPECT_EQ(rejection(with([](auto& c) { c.streetTreeSpacing = 3.0f; })),
              "streetTreeSpacing: must be 0 (no street trees) or a finite number between 6 and 1000 (got 3)");
    // 0 turns either kind off; the bounds themselves are accepted.
    EXPECT_EQ(rejection(with([](auto& c) {
                  c.parkTreeDensity = 0.0f;
                  c.streetTreeSpacing = 0.0f;
              })), "");
    EXPECT_EQ(rejection(with([](auto& c) {
                  c.parkTreeDensity = kMaxParkTreeDensity;
                  c.streetTreeSpacing = kMinStreetTreeSpacing;
              })), "");
    EXPECT_EQ(rejection(with([](auto& c) { c.streetTreeSpacing = kMaxStreetTreeSpacing; })), "");
}

TEST(CityValidate, GenerateCityValidatesFirst) {
    EXPECT_THROW(generateCity(with([](auto& c) { c.buildings = 0; })), vedute::Error);
    EXPECT_THROW(generateCity(with([](auto& c) { c.blockSize = kNaN; })), vedute::Error);
}
