// Synchronization validation: the Khronos layer's hazard checks on a
// context of their own, over frames that run every pass of the engine
// (single and both occlusion phases, strokes with and without hidden
// edges, ground shadows of every type, culled and drawn directly, MSAA and
// not, pipelined frames in flight) and every benchmark baseline. Any read-after-write, write-after-read or layout hazard the
// layer reports is a validation error and fails the test.
#include "test_support.hpp"

#include "baselines/baseline.hpp"
#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"

#include <memory>

using namespace vedute;

namespace {

vk::Context& syncContext() {
    static std::unique_ptr<vk::Context> ctx = [] {
        vk::ContextOptions o;
        o.validate = true;
        o.syncValidation = true;
        return std::make_unique<vk::Context>(o);
    }();
    return *ctx;
}

std::string firstMessages(const vk::Context& ctx) {
    std::string out;
    for (const std::string& m : ctx.validationMessages())
        if (m.find("error") != std::string::npos && out.size() < 4000) out += m + "\n";
    return out;
}

struct SyncScene {
    SyncScene()
        : city([] {
              city::GeneratorConfig cfg;
              cfg.buildings = 300;
              cfg.seed = 4;
              return city::generateCity(cfg);
          }()),
          mesh(city::meshCity(city)),
          scene(syncContext(), mesh, /*expandedEdges=*/true) {}
    city::City city;
    city::CityMesh mesh;
    render::SceneBuffers scene;
};

// A few frames along a street: the first without history (single phase),
// then both occlusion phases.
void streetFrames(render::Renderer& r, render::OffscreenTarget& target, const SyncScene& s, const render::Style& style,
                  int frames) {
    render::Camera cam = render::presetCamera(render::CameraPreset::Street, render::framingOf(s.city), 1.6f);
    const glm::vec3 step = (cam.target - cam.eye) * 0.05f;
    for (int i = 0; i < frames; ++i) {
        r.renderOffscreen(target, s.scene, cam, style);
        cam.eye += step;
        cam.target += step;
    }
}

TEST(SyncValidation, EveryEnginePassIsHazardFree) {
    vk::Context& ctx = syncContext();
    const uint32_t before = ctx.validationErrors();
    SyncScene s;
    for (uint32_t msaa : {1u, 4u}) {
        render::OffscreenTarget target(ctx, 160, 100, render::supportedSamples(ctx, msaa));
        for (const char* style : {"panorama", "blueprint"}) {  // blueprint: hidden edges, occlusion off
            render::Renderer r(ctx, target.formats());
            streetFrames(r, target, s, render::loadStyle(style), 4);
        }
        // Ground shadows (panorama's are soft): hatched and hard, GPU-driven and drawn directly.
        for (const char* style : {"architect", "plan"}) {
            render::Renderer r(ctx, target.formats());
            streetFrames(r, target, s, render::loadStyle(style), 3);
            r.settings().culling = false;
            streetFrames(r, target, s, render::loadStyle(style), 1);
        }
        // Pipelined: frames in flight share the target and the depth pyramid.
        render::Renderer r(ctx, target.formats());
        render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(s.city), 1.6f);
        const render::Style style = render::loadStyle("ink");
        for (int i = 0; i < 4; ++i) r.submitOffscreen(target, s.scene, cam, style);
        r.finish();
    }
    EXPECT_EQ(ctx.validationErrors(), before) << firstMessages(ctx);
}

TEST(SyncValidation, TheShadowMapPassIsHazardFree) {
    vk::Context& ctx = syncContext();
    const uint32_t before = ctx.validationErrors();
    SyncScene s;
    render::Style style = render::loadStyle("panorama");
    style.shadowMap.enabled = true;
    style.shadowMap.resolution = 256;
    for (uint32_t msaa : {1u, 4u}) {
        render::OffscreenTarget target(ctx, 160, 100, render::supportedSamples(ctx, msaa));
        for (bool culling : {true, false}) {
            render::Renderer r(ctx, target.formats());
            r.settings().culling = culling;
            streetFrames(r, target, s, style, 3);
        }
        // Frames in flight share the map: the next one writes it after the last one read it.
        render::Renderer r(ctx, target.formats());
        render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(s.city), 1.6f);
        for (int i = 0; i < 4; ++i) {
            style.shadowMap.resolution = i < 2 ? 256 : 512;  // a new map while the old one may be in use
            r.submitOffscreen(target, s.scene, cam, style);
        }
        r.finish();
    }
    EXPECT_EQ(ctx.validationErrors(), before) << firstMessages(ctx);
}

TEST(SyncValidation, EveryBaselineIsHazardFree) {
    vk::Context& ctx = syncContext();
    const uint32_t before = ctx.validationErrors();
    SyncScene s;
    render::OffscreenTarget target(ctx, 160, 100, render::supportedSamples(ctx, 4));
    int ran = 0;
    for (const baselines::Baseline& b : baselines::all()) {
        if (std::string(b.name) == "geometry" && !ctx.features().geometryShader) continue;
        SCOPED_TRACE(b.name);
        render::Renderer r(ctx, target.formats());
        b.install(r);
        streetFrames(r, target, s, render::loadStyle("panorama"), 3);
        ++ran;
    }
    EXPECT_GE(ran, 6);
    EXPECT_EQ(ctx.validationErrors(), before) << firstMessages(ctx);
}

}  // namespace
