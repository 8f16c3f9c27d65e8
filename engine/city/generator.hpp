// Synthetic city generator: a perturbed street grid with arterials, patches
// as faces of that planar graph, lots subdivided inside patches, buildings on
// the lots. Deterministic: the same config gives the same city on every
// platform (own PRNG, no std:: distributions).
#pragma once

#include "city/city.hpp"

#include <array>
#include <cstdint>
#include <functional>

namespace vedute::city {

struct GeneratorConfig {
    uint64_t buildings = 5000;  // exact number of buildings to generate
    uint64_t seed = 1;
    float blockSize = 110.0f;     // mean street spacing (centre line to centre line), m
    float jitter = 0.18f;         // node jitter as a fraction of blockSize (< 0.25 keeps blocks convex)
    int arterialEvery = 5;        // every n-th grid line is an arterial
    float streetWidth = 12.0f;    // local street width, m
    float arterialWidth = 24.0f;  // arterial width, m
    float lotWidth = 16.0f;       // target lot frontage, m
    float lotDepth = 28.0f;       // target lot depth, m
    float parkFraction = 0.06f;   // share of patches that are parks
    float squareFraction = 0.03f; // share of patches that are squares
    float lShapeFraction = 0.35f; // share of flat-roofed buildings with an L footprint
    // Relative weights of flat, hip, gable, pyramid roofs.
    std::array<float, kRoofStyleCount> roofMix{0.35f, 0.20f, 0.35f, 0.10f};
    float floorHeight = 3.2f;
    float centreHeight = 60.0f;   // typical eave height at the centre, m
    float edgeHeight = 9.0f;      // typical eave height at the outskirts, m
    float landmarkRate = 1.0f / 1500.0f;  // landmarks per building (at least one)
    // Trees, objects of known size as depth cues (paper section 2); 0 turns each off.
    float parkTreeDensity = 40.0f;    // park trees per hectare of park (0..kMaxParkTreeDensity)
    float streetTreeSpacing = 16.0f;  // m between street trees along arterials (0, or 6..1000)
};

// Throws vedute::Error for an unusable config (zero/absurd sizes, NaN,
// more than kMaxBuildings buildings, tree densities and spacings out of range).
inline constexpr uint64_t kMaxBuildings = 16'000'000;
// Random packing at kParkTreeSpacing (trees.hpp) tops out near 120 per hectare.
inline constexpr float kMaxParkTreeDensity = 100.0f;
inline constexpr float kMinStreetTreeSpacing = 6.0f, kMaxStreetTreeSpacing = 1000.0f;
void validate(const GeneratorConfig& cfg);

// Optional progress callback: fraction done in [0, 1].
using Progress = std::function<void(float)>;

City generateCity(const GeneratorConfig& cfg, const Progress& progress = {});

}  // namespace vedute::city
