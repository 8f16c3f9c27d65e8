// What an exported glTF or tileset says of each object in its property
// table (models::ObjectFacts): the synthetic city's roof shapes, a model's
// type, height and roof where its attributes name them.
#pragma once

#include "common/scene_source.hpp"
#include "models/gltf_export.hpp"

#include <vector>

namespace vedute::cli {

// By object index (scene.mesh.buildings); empty facts where nothing is known
// (the writer then measures the height and names the class by the range).
std::vector<models::ObjectFacts> exportFacts(const LoadedScene& scene);

}  // namespace vedute::cli
