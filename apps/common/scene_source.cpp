#include "common/scene_source.hpp"

#include "city/generator.hpp"
#include "models/model.hpp"

#include <chrono>
#include <cstdio>

namespace vedute::cli {

namespace {

void report(const LoadProgress& progress, float fraction) {
    if (progress) progress(fraction);
}

LoadedScene generateScene(const CityOptions& o, const char* program, bool quiet, const LoadProgress& progress) {
    city::GeneratorConfig cfg;
    cfg.buildings = o.buildings;
    cfg.seed = o.seed;
    cfg.parkTreeDensity = o.trees.parkTreeDensity;
    cfg.streetTreeSpacing = o.trees.streetTreeSpacing;
    LoadedScene s;
    auto t0 = std::chrono::steady_clock::now();
    ProgressLine line(std::string(program) + ": generating " + std::to_string(cfg.buildings) + " buildings", !quiet);
    const city::City c = city::generateCity(cfg, [&](float f) {
        line(f);
        report(progress, 0.3f * f);
    });
    s.generateS = secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    s.mesh = city::meshCity(c, [&](float f) { report(progress, 0.3f + 0.7f * f); });
    s.meshS = secondsSince(t0);
    s.framing = render::framingOf(c);
    s.objects = c.buildings.size();
    s.patches = c.patches.size();
    s.trees = c.trees.size();
    s.buildings.reserve(c.buildings.size());
    for (const city::Building& b : c.buildings)
        s.buildings.push_back({b.height, b.floorHeight, b.roofPitchDeg, b.patch, b.roof, b.landmark});
    return s;
}

LoadedScene loadModelScene(const CityOptions& o, const char* program, bool quiet, const LoadProgress& progress) {
    const auto t0 = std::chrono::steady_clock::now();
    models::LoadOptions load = o.load;
    load.progress = progress;  // a model comes meshed: its load is all of it
    models::LoadedModel model = models::loadModel(o.model, load);
    LoadedScene s;
    s.generateS = secondsSince(t0);
    if (!quiet)
        for (const auto& w : model.warnings)
            std::fprintf(stderr, "%s: %s: warning: %s\n", program, o.model.c_str(), w.c_str());
    if (!quiet && model.geoFrame.geocentric)
        std::fprintf(stderr, "%s: %s: placed upright: %s\n", program, o.model.c_str(), model.geoFrame.describe().c_str());
    s.mesh = std::move(model.mesh);
    s.framing = render::framingOfBox(s.mesh.boundsMin, s.mesh.boundsMax);
    s.objects = model.objectNames.size();
    s.isModel = true;
    s.format = std::move(model.format);
    s.origin = model.origin;
    s.objectNames = std::move(model.objectNames);
    s.attributes = std::move(model.attributes);
    s.geoFrame = model.geoFrame;
    return s;
}

}  // namespace

LoadedScene loadScene(const CityOptions& o, const char* program, bool quiet, const LoadProgress& progress) {
    return o.model.empty() ? generateScene(o, program, quiet, progress) : loadModelScene(o, program, quiet, progress);
}

}  // namespace vedute::cli
