// Issue 6b baseline: the geometry-shader edge expansion draws the
// vertex-pulled path's strokes, from direct draws and from the cull pass's
// indirect commands, with and without hidden edges and multisampling: the
// same pixels covered, colours equal to within 0.005 (linear) per channel.
#include "test_support.hpp"

#include "baselines/baseline.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/style_file.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <algorithm>
#include <cmath>

using namespace vedute;

namespace {

class EdgeGeometryShader : public test::GpuTest {};

constexpr float kTolerance = 0.005f;  // linear colour, per channel

float maxChannelDifference(const image::ImageRGBA& a, const image::ImageRGBA& b) {
    float m = 0.0f;
    for (size_t i = 0; i < a.pixels.size(); ++i) m = std::max(m, std::abs(a.pixels[i] - b.pixels[i]));
    return m;
}

size_t differingPixels(const image::ImageRGBA& a, const image::ImageRGBA& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
    return n;
}

TEST_F(EdgeGeometryShader, DrawsTheSamePixelsAsVertexPulling) {
    vk::Context& ctx = test::gpu();
    if (!ctx.features().geometryShader) GTEST_SKIP() << ctx.deviceName() << " has no geometry shaders";
    city::GeneratorConfig cfg;
    cfg.buildings = 300;
    cfg.seed = 9;
    city::City c = city::generateCity(cfg);
    city::CityMesh mesh = city::meshCity(c);
    render::SceneBuffers scene(ctx, mesh);
    const render::Framing fr = render::framingOf(c);
    for (uint32_t msaa : {1u, 4u}) {
        render::OffscreenTarget target(ctx, 200, 150, render::supportedSamples(ctx, msaa));
        render::Renderer renderer(ctx, target.formats()), geometryRenderer(ctx, target.formats());
        baselines::install("geometry", geometryRenderer);
        // Occlusion depends on the previous frame: compare frame by frame.
        renderer.settings().occlusion = geometryRenderer.settings().occlusion = false;
        for (const char* styleName : {"panorama", "blueprint"}) {  // blueprint: hidden edges, dashed
            render::Style style = render::loadStyle(styleName);
            for (bool culling : {false, true}) {
                for (auto preset : {render::CameraPreset::Oblique, render::CameraPreset::Street}) {
                    render::Camera cam = render::presetCamera(preset, fr, 4.0f / 3.0f);
                    renderer.settings().culling = geometryRenderer.settings().culling = culling;
                    render::FrameStats sp = renderer.renderOffscreen(target, scene, cam, style);
                    auto pulled = target.read();
                    render::FrameStats sg = geometryRenderer.renderOffscreen(target, scene, cam, style);
                    auto geometry = target.read();
                    const std::string what = std::string(styleName) + (culling ? " GPU-driven " : " direct ") +
                                             render::cameraPresetName(preset) + " msaa " + std::to_string(msaa);
                    EXPECT_EQ(sp.gpuDriven, culling) << what;
                    EXPECT_EQ(sg.gpuDriven, culling) << what;
                    EXPECT_EQ(sp.cull.edgesDrawn, sg.cull.edgesDrawn) << what;
                    // Colours within a few half-float steps (interpolants through the
                    // GS stage round differently on llvmpipe: at most 0.0032 seen) and
                    // few such pixels; a stroke pixel missing or added (one triangle
                    // of a quad dropped, say) differs by far more.
                    EXPECT_LE(maxChannelDifference(pulled, geometry), kTolerance) << what;
                    EXPECT_LE(differingPixels(pulled, geometry), pulled.pixels.size() / 4 / 200) << what;  // < 0.5 %
                }
            }
        }
    }
}

TEST_F(EdgeGeometryShader, StrokesReallyComeFromTheEdgePass) {
    // Guards the comparison above: the strokes are there, so an empty
    // geometry-shader output would not pass as "the same pixels".
    vk::Context& ctx = test::gpu();
    if (!ctx.features().geometryShader) GTEST_SKIP() << ctx.deviceName() << " has no geometry shaders";
    city::GeneratorConfig cfg;
    cfg.buildings = 100;
    cfg.seed = 3;
    city::City c = city::generateCity(cfg);
    city::CityMesh mesh = city::meshCity(c);
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, 160, 120, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(c), 4.0f / 3.0f);
    render::Style style = render::loadStyle("ink");
    baselines::install("geometry", renderer);
    renderer.renderOffscreen(target, scene, cam, style);
    auto withStrokes = target.read();
    style.edges.enabled = false;
    renderer.renderOffscreen(target, scene, cam, style);
    auto faces = target.read();
    EXPECT_GT(differingPixels(withStrokes, faces), 500u);
}

}  // namespace
