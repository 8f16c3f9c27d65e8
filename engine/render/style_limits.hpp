// The value ranges a style accepts: one source of truth for the style
// parsers (render/*_style_file.cpp, style_file.cpp), which reject values
// outside them, and the style panel (engine/ui), whose sliders stop at them.
#pragma once

#include "shared_types.h"

namespace vedute::render::limits {

struct Range {
    float lo, hi;
};

// Tone and fog.
inline constexpr Range kToneThreshold{-1.0f, 1.0f};  // dot(N, L)
inline constexpr Range kFogDistance{0.0f, 100.0f};   // multiples of the eye-to-target distance
inline constexpr Range kUnit{0.0f, 1.0f};            // strengths, opacities, alphas, jitter spreads

// Light.
inline constexpr Range kAzimuth{-360.0f, 360.0f};
inline constexpr Range kElevation{0.0f, 90.0f};

// Edges.
inline constexpr Range kEdgeWidth{0.0f, 256.0f};
inline constexpr Range kEdgeBrightness{0.0f, 4.0f};
inline constexpr Range kHiddenDash{0.0f, 1024.0f};
inline constexpr Range kLodPx{0.0f, 100000.0f};        // full_px, middle_px, fade_px
inline constexpr Range kLodDistance{0.0f, 1e7f};       // max_distance, generalize_distance
inline constexpr Range kLandmarkMargin{0.0f, 1e5f};
inline constexpr Range kCapLength{0.0f, 1024.0f};
inline constexpr Range kPeriod{1.0f, 4096.0f};
inline constexpr Range kOvershoot{-256.0f, 256.0f};    // px; spread 0 .. hi - lo
inline constexpr Range kRelativeOvershoot{-0.5f, 1.0f};  // fractions of the edge length
inline constexpr Range kTilt{-45.0f, 45.0f};           // degrees; spread 0 .. hi - lo
inline constexpr Range kCreaseAngle{0.0f, 180.0f};
inline constexpr Range kDepthBias{0.0f, 0.1f};
inline constexpr Range kSlopeBias{0.0f, 16.0f};
inline constexpr unsigned kMaxEdgeSeed = 16777215;     // 24 bits

// Shadow map.
inline constexpr Range kShadowMapResolution{256.0f, 8192.0f};
inline constexpr Range kShadowCascades{1.0f, float(SHADOW_CASCADES_MAX)};
inline constexpr Range kShadowMapDistance{0.0f, 1.0e6f};
inline constexpr Range kShadowMapBias{0.0f, 10.0f};

// Windows.
inline constexpr Range kFloorHeight{1.0f, 20.0f};
inline constexpr Range kBayWidth{0.5f, 50.0f};
inline constexpr Range kWindowSize{0.05f, 0.95f};  // width (of a bay), height (of a floor)
inline constexpr Range kWindowSill{0.0f, 0.9f};
inline constexpr Range kWindowsPx{1.0f, 1000.0f};
inline constexpr Range kBandsPx{0.5f, 1000.0f};
inline constexpr Range kWindowFadePx{0.0f, 100.0f};

// Height scaling: bodies keep some height, roofs may go flat.
inline constexpr Range kBodyScale{0.1f, 10.0f};
inline constexpr Range kRoofScale{0.0f, 10.0f};

// Ground shadows.
inline constexpr Range kShadowSoftness{0.0f, 30.0f};
inline constexpr Range kHatchAngle{-360.0f, 360.0f};
inline constexpr Range kHatchSpacing{0.05f, 1000.0f};
inline constexpr Range kHatchWidth{0.0f, 1000.0f};

// Geometry LOD (issue 14): coarse_below_px, generalize_below_px.
inline constexpr Range kGeometryLodPx{0.0f, 100000.0f};

// The spread of a jittered value in range r.
constexpr Range spreadOf(Range r) { return {0.0f, r.hi - r.lo}; }

}  // namespace vedute::render::limits
