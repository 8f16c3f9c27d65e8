#include "render/pipeline_warmup.hpp"

#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"

#include <chrono>

namespace vedute::render {

namespace {

// Enough buildings for every kind of object the generator makes (roof
// shapes, trees, generalized blocks) and for clusters; small enough that its
// frames cost little beside the compiles.
constexpr uint64_t kWarmUpBuildings = 40;

}  // namespace

WarmUpResult warmUpPipelines(Renderer& renderer, OffscreenTarget& target, const Style& style, bool expandedEdges) {
    const auto t0 = std::chrono::steady_clock::now();
    city::GeneratorConfig cfg;
    cfg.buildings = kWarmUpBuildings;
    const city::City c = city::generateCity(cfg);
    const city::CityMesh mesh = city::meshCity(c);
    const SceneBuffers scene(renderer.context(), mesh, expandedEdges);
    const Framing framing = framingOf(c);
    Camera cam = presetCamera(CameraPreset::Oblique, framing, float(target.width()) / float(target.height()));
    fitClipPlanes(cam, framing);
    WarmUpResult r;
    for (; r.frames < kWarmUpFrames; ++r.frames) renderer.renderOffscreen(target, scene, cam, style);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace vedute::render
