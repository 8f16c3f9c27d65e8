#include "models/model.hpp"

#include "core/error.hpp"
#include "models/tileset_loader.hpp"
#include "models/b3dm.hpp"
#include "models/i3dm.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <new>

namespace vedute::models {

city::SurfaceClass guessSurface(glm::vec3 n) {
    if (n.z > 0.5f) return city::SurfaceClass::Roof;
    if (n.z < -0.5f) return city::SurfaceClass::Ground;
    return city::SurfaceClass::Wall;
}

LoadedModel loadModel(const std::string& path, const LoadOptions& opts) {
    std::string name = std::filesystem::path(path).filename().string();
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    auto ends = [&](const char* suffix) {
        std::string s(suffix);
        return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
    };
    if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
    if (std::filesystem::is_directory(path)) throw Error(path + ": is a directory, not a model file");
    auto load = [&] {
        if (ends(".gltf") || ends(".glb")) return loadGltf(path, opts);
        if (ends(".json") && isTileset(path)) return loadTileset(path, opts);  // 3D Tiles (tileset_loader.hpp)
        if (ends(".json") || ends(".jsonl") || ends(".city.jsonl")) return loadCityJson(path, opts);
        if (ends(".osm")) return loadOsm(path, opts);
        if (ends(".b3dm")) return loadB3dm(path, opts);
        if (ends(".i3dm")) return loadI3dm(path, opts);
        throw Error(path + ": unknown model format (use .gltf, .glb, .json/.city.json, .jsonl, .osm, .b3dm or .i3dm)");
    };
    reportProgress(opts, 0.0f);
    LoadedModel model;
    try {
        model = load();
    } catch (const std::bad_alloc&) {  // any loader: a file's sizes asked for more than there is
        throw Error(path + ": out of memory while loading");
    }
    reportProgress(opts, 1.0f);
    model.mesh.closedShells = false;  // a model's surfaces may be open (a wall alone, a gap)
    storeyHeightsFromAttributes(model);
    return model;
}

void storeyHeightsFromAttributes(LoadedModel& model) {
    const size_t n = std::min(model.mesh.buildings.size(), model.attributes.objects());
    for (size_t i = 0; i < n; ++i) {
        const std::string_view v = model.attributes.find(i, "storey_height");
        if (v.empty()) continue;
        char* end = nullptr;
        const std::string text(v);
        const float h = std::strtof(text.c_str(), &end);
        if (end != text.c_str() && h > 0.0f && h <= 100.0f) model.mesh.buildings[i].floorHeight = h;
    }
}

}  // namespace vedute::models
