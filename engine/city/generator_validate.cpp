// validate(): every GeneratorConfig field is checked before generation, with
// a one-line message naming the parameter.
#include "city/generator.hpp"

#include "core/error.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace vedute::city {
namespace {

std::string num(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

[[noreturn]] void fail(const char* name, const std::string& rule, const std::string& got) {
    throw Error(std::string(name) + ": " + rule + " (got " + got + ")");
}

// A finite value in [lo, hi].
void requireRange(const char* name, double v, double lo, double hi) {
    if (!std::isfinite(v) || v < lo || v > hi)
        fail(name, "must be a finite number between " + num(lo) + " and " + num(hi), num(v));
}

}  // namespace

void validate(const GeneratorConfig& cfg) {
    if (cfg.buildings < 1 || cfg.buildings > kMaxBuildings)
        fail("buildings", "must be between 1 and " + std::to_string(kMaxBuildings), std::to_string(cfg.buildings));
    requireRange("blockSize", cfg.blockSize, 20.0, 2000.0);
    if (!std::isfinite(cfg.jitter) || cfg.jitter < 0.0f || cfg.jitter >= 0.25f)
        fail("jitter", "must be at least 0 and below 0.25 so blocks stay convex", num(cfg.jitter));
    if (cfg.arterialEvery < 1 || cfg.arterialEvery > 1000)
        fail("arterialEvery", "must be between 1 and 1000", std::to_string(cfg.arterialEvery));
    requireRange("streetWidth", cfg.streetWidth, 1.0, 200.0);
    requireRange("arterialWidth", cfg.arterialWidth, 1.0, 400.0);
    // With the largest jitter two parallel streets come within half a block;
    // beyond this the blocks between them vanish.
    const double widest = std::fmax(cfg.streetWidth, cfg.arterialWidth);
    if (widest > 0.4 * cfg.blockSize)
        fail(cfg.arterialWidth >= cfg.streetWidth ? "arterialWidth" : "streetWidth",
             "must be at most 0.4 x blockSize (" + num(0.4 * cfg.blockSize) + ") so blocks remain", num(widest));
    requireRange("lotWidth", cfg.lotWidth, 8.0, 500.0);
    requireRange("lotDepth", cfg.lotDepth, 8.0, 500.0);
    requireRange("parkFraction", cfg.parkFraction, 0.0, 0.9);
    requireRange("squareFraction", cfg.squareFraction, 0.0, 0.9);
    if (cfg.parkFraction + cfg.squareFraction > 0.9f + 1e-6f)
        fail("parkFraction", "plus squareFraction must be at most 0.9 so some patches hold buildings",
             num(cfg.parkFraction + cfg.squareFraction));
    requireRange("lShapeFraction", cfg.lShapeFraction, 0.0, 1.0);
    double mixSum = 0.0;
    for (int i = 0; i < kRoofStyleCount; ++i) {
        const float w = cfg.roofMix[i];
        if (!std::isfinite(w) || w < 0.0f || w > 1e6f)
            fail("roofMix", std::string("weight of ") + roofStyleName(static_cast<RoofStyle>(i)) +
                                " roofs must be a finite number between 0 and 1e+06", num(w));
        mixSum += w;
    }
    if (!(mixSum > 0.0)) fail("roofMix", "needs at least one positive weight", "all zero");
    requireRange("floorHeight", cfg.floorHeight, 2.0, 10.0);
    requireRange("centreHeight", cfg.centreHeight, 1.0, 1000.0);
    requireRange("edgeHeight", cfg.edgeHeight, 1.0, 1000.0);
    requireRange("landmarkRate", cfg.landmarkRate, 0.0, 1.0);
    requireRange("parkTreeDensity", cfg.parkTreeDensity, 0.0, kMaxParkTreeDensity);
    const float spacing = cfg.streetTreeSpacing;
    if (!std::isfinite(spacing) || (spacing != 0.0f && (spacing < kMinStreetTreeSpacing || spacing > kMaxStreetTreeSpacing)))
        fail("streetTreeSpacing",
             "must be 0 (no street trees) or a finite number between " + num(kMinStreetTreeSpacing) + " and " +
                 num(kMaxStreetTreeSpacing),
             num(spacing));
}

}  // namespace vedute::city
