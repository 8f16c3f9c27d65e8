// The scene the apps draw, from the city options: a synthetic city generated
// and meshed, or a model file loaded (its warnings printed once, here).
#pragma once

#include "common/app_options.hpp"

#include "city/mesh.hpp"
#include "models/geo_frame.hpp"
#include "models/object_attributes.hpp"
#include "render/camera.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vedute::cli {

// What a synthetic building is, kept per building for the viewer's
// selection window (the mesh keeps only geometry): 20 bytes a building.
struct BuildingFacts {
    float height = 0.0f, floorHeight = 0.0f, roofPitchDeg = 0.0f;  // eave height, storey height (m)
    uint32_t patch = 0;
    city::RoofStyle roof = city::RoofStyle::Flat;
    bool landmark = false;
};

struct LoadedScene {
    city::CityMesh mesh;
    render::Framing framing;
    uint64_t objects = 0;  // the city's buildings, or the model's objects
    uint64_t patches = 0;  // the city's patches (0 for a model)
    uint64_t trees = 0;    // the city's trees (0 for a model), in objects of their own (a group per patch)
    // A model's (defaults for the synthetic city): what models::loadModel gave.
    bool isModel = false;
    std::string format;  // "glTF", "CityJSON", "OSM"
    glm::dvec3 origin{0.0};
    std::vector<std::string> objectNames;
    double generateS = 0, meshS = 0;  // generating (or loading) and meshing, seconds
    std::vector<BuildingFacts> buildings;  // the synthetic city's, by building index (empty for a model)
    models::ObjectAttributes attributes;   // a model's, per object: what its file says (models::LoadedModel)
    models::GeoFrame geoFrame;             // a model's: the east-north-up frame an earth-centred one was placed in
};

// The share of a load done, 0..1 (the viewer's progress bar); it may throw
// to abandon the load (a type not derived from std::exception).
using LoadProgress = std::function<void(float)>;

// Generates o.buildings buildings (with a progress line unless quiet), or
// loads o.model; warnings go to stderr as "program: file: warning: ..."
// unless quiet, and so does the frame an earth-centred model was placed in
// ("program: file: placed upright: east-north-up at ..."). Throws vedute::Error for an unreadable model. `progress`
// (optional) hears how far it got: generating to 0.3, meshing to 1; a model's loader all the way.
LoadedScene loadScene(const CityOptions& o, const char* program, bool quiet, const LoadProgress& progress = {});

}  // namespace vedute::cli
