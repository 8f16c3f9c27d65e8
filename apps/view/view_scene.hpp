// The scene the viewer shows: what was loaded (cli::LoadedScene), its GPU
// buffers and its objects' boxes, owned together and replaced together
// (Viewer::install). Before the first load completes it is a placeholder:
// a bare ground square, so that frames (and the UI over them) draw at once.
#pragma once

#include "common/scene_source.hpp"
#include "render/scene_buffers.hpp"
#include "render/scene_ray.hpp"

#include <memory>
#include <vector>

namespace vedute::view {

struct ViewScene {
    std::unique_ptr<cli::LoadedScene> scene;
    std::shared_ptr<render::SceneBuffers> buffers;  // shared: retired to the renderer's deletion queue
    std::vector<render::Box> boxes;
    bool placeholder = false;
};

// The ground square shown until the first scene is in (no objects).
std::unique_ptr<cli::LoadedScene> placeholderScene();

}  // namespace vedute::view
