#include "view_scene.hpp"

namespace vedute::view {

std::unique_ptr<cli::LoadedScene> placeholderScene() {
    auto s = std::make_unique<cli::LoadedScene>();
    constexpr float half = 200.0f;  // m: about the size of a small city, so the camera presets look as usual
    city::CityMesh& m = s->mesh;
    const glm::vec3 up(0.0f, 0.0f, 1.0f);
    for (const glm::vec2 c : {glm::vec2(-half, -half), glm::vec2(half, -half), glm::vec2(half, half),
                              glm::vec2(-half, half)})
        m.vertices.push_back({glm::vec3(c, 0.0f), up, city::SurfaceClass::Street, false, city::kNoBuilding});
    m.indices = {0, 1, 2, 0, 2, 3};
    m.groundFirstIndex = 0;
    m.groundIndexCount = 6;
    m.boundsMin = glm::vec3(-half, -half, 0.0f);
    m.boundsMax = glm::vec3(half, half, 1.0f);
    s->framing = render::framingOfBox(m.boundsMin, m.boundsMax);
    return s;
}

}  // namespace vedute::view
