// Field-by-field comparison of two styles for the UI tests: each differing
// field is its own failure, named by its style-file path.
#pragma once

#include "render/style.hpp"

#include <gtest/gtest.h>

#include <string>

namespace vedute::test {

inline void expectSameVec(glm::vec3 a, glm::vec3 b, const std::string& what) {
    EXPECT_EQ(a.x, b.x) << what << ".r";
    EXPECT_EQ(a.y, b.y) << what << ".g";
    EXPECT_EQ(a.z, b.z) << what << ".b";
}

#define VEDUTE_SAME(field) EXPECT_EQ(a.field, b.field) << who << ": " #field
#define VEDUTE_SAME_COLOR(field) expectSameVec(a.field, b.field, who + ": " #field)

inline void expectSameEdges(const render::Style& a, const render::Style& b, const std::string& who) {
    VEDUTE_SAME(edges.enabled);
    VEDUTE_SAME(edges.procedural);
    VEDUTE_SAME(edges.startImage);
    VEDUTE_SAME(edges.middleImage);
    VEDUTE_SAME(edges.endImage);
    VEDUTE_SAME(edges.worldUnits);
    VEDUTE_SAME(edges.capLengthPx);
    VEDUTE_SAME(edges.periodPx);
    VEDUTE_SAME(edges.overshoot.mean);
    VEDUTE_SAME(edges.overshoot.spread);
    VEDUTE_SAME(edges.relativeLength);
    VEDUTE_SAME(edges.tiltDeg.mean);
    VEDUTE_SAME(edges.tiltDeg.spread);
    VEDUTE_SAME(edges.widthSpread);
    VEDUTE_SAME(edges.brightnessSpread);
    VEDUTE_SAME(edges.alphaSpread);
    VEDUTE_SAME(edges.seed);
    VEDUTE_SAME(edges.selectFeatures);
    VEDUTE_SAME(edges.creaseAngleDeg);
    VEDUTE_SAME(edges.depthBias);
    VEDUTE_SAME(edges.slopeBias);
    VEDUTE_SAME(edges.hiddenEnabled);
    VEDUTE_SAME(edges.hiddenAlpha);
    VEDUTE_SAME(edges.hiddenDashPx);
    for (size_t i = 0; i < a.edges.classes.size(); ++i) {
        VEDUTE_SAME(edges.classes[i].enabled) << " class " << i;
        VEDUTE_SAME(edges.classes[i].width) << " class " << i;
        VEDUTE_SAME_COLOR(edges.classes[i].color);
        VEDUTE_SAME(edges.classes[i].brightness) << " class " << i;
        VEDUTE_SAME(edges.classes[i].alpha) << " class " << i;
    }
    VEDUTE_SAME(edges.lod.enabled);
    VEDUTE_SAME(edges.lod.fullPx);
    VEDUTE_SAME(edges.lod.middlePx);
    VEDUTE_SAME(edges.lod.fadePx);
    VEDUTE_SAME(edges.lod.maxDistance);
    VEDUTE_SAME(edges.lod.landmarkMargin);
    VEDUTE_SAME(edges.lod.generalizeDistance);
    VEDUTE_SAME(edges.lod.occlusionCulling);
    VEDUTE_SAME(edges.lod.tierByEdge);
}

inline void expectSameCues(const render::Style& a, const render::Style& b, const std::string& who) {
    VEDUTE_SAME(shadowMap.enabled);
    VEDUTE_SAME(shadowMap.resolution);
    VEDUTE_SAME(shadowMap.distance);
    VEDUTE_SAME(shadowMap.cascades);
    VEDUTE_SAME(shadowMap.bias);
    VEDUTE_SAME(windows.enabled);
    VEDUTE_SAME(windows.floorHeight);
    VEDUTE_SAME(windows.bayWidth);
    VEDUTE_SAME(windows.width);
    VEDUTE_SAME(windows.height);
    VEDUTE_SAME(windows.sill);
    VEDUTE_SAME(windows.windowsPx);
    VEDUTE_SAME(windows.bandsPx);
    VEDUTE_SAME(windows.fadePx);
    VEDUTE_SAME(heightScale.body);
    VEDUTE_SAME(heightScale.roof);
    VEDUTE_SAME(shadows.type);
    VEDUTE_SAME_COLOR(shadows.color);
    VEDUTE_SAME(shadows.opacity);
    VEDUTE_SAME(shadows.softnessDeg);
    VEDUTE_SAME(shadows.hatch.angleDeg);
    VEDUTE_SAME(shadows.hatch.spacing);
    VEDUTE_SAME(shadows.hatch.width);
    VEDUTE_SAME(shadows.hatch.cross);
}

inline void expectSameStyle(const render::Style& a, const render::Style& b, const std::string& who) {
    VEDUTE_SAME(name);
    VEDUTE_SAME_COLOR(sky);
    VEDUTE_SAME(light.azimuthDeg);
    VEDUTE_SAME(light.elevationDeg);
    VEDUTE_SAME(light.space);
    VEDUTE_SAME(tone.levels);
    VEDUTE_SAME(tone.darkBelow);
    VEDUTE_SAME(tone.lightAbove);
    VEDUTE_SAME(fog.enabled);
    VEDUTE_SAME_COLOR(fog.color);
    VEDUTE_SAME(fog.start);
    VEDUTE_SAME(fog.end);
    VEDUTE_SAME(fog.strength);
    for (int r = 0; r < render::kPaletteRows; ++r)
        for (int t = 0; t < 3; ++t)
            expectSameVec(a.palette[r][t], b.palette[r][t],
                          who + ": palette." + render::kPaletteRowNames[r] + "[" + std::to_string(t) + "]");
    VEDUTE_SAME(modelColors.strength);
    expectSameEdges(a, b, who);
    expectSameCues(a, b, who);
}

#undef VEDUTE_SAME
#undef VEDUTE_SAME_COLOR

}  // namespace vedute::test
