// Golden images: every built-in style preset from three cameras, and one real
// model per format (glTF, CityJSON, OSM), rendered through the default frame
// (GPU-driven, occlusion on, one frame without history) and compared bit for
// bit with PNGs stored in
// tests/reference/styles/. lavapipe renders deterministically, so any
// differing 8-bit channel fails: a refactor must not move a pixel.
//
// To regenerate on purpose (after an intended look change), run
//   VEDUTE_UPDATE_REFERENCES=1 build/tests/vedute_render_tests --gtest_filter='StyleReference*'
// look at the new PNGs, and say why in the commit that changes them.
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "image/image_io.hpp"
#include "models/model.hpp"
#include "render/style_file.hpp"
#include "render/camera.hpp"

#include <cstdlib>
#include <filesystem>

using namespace vedute;

namespace {

constexpr uint32_t kWidth = 256, kHeight = 160;

void expectBitIdentical(const image::Image8& got, const std::string& name) {
    test::expectMatchesReference(got, "styles/" + name);
}

const city::City& referenceCity() {
    static const city::City c = [] {
        city::GeneratorConfig cfg;
        cfg.buildings = 600;
        cfg.seed = 7;
        return city::generateCity(cfg);
    }();
    return c;
}

const city::CityMesh& referenceMesh() {
    static const city::CityMesh m = city::meshCity(referenceCity());
    return m;
}

struct StyleCase {
    const char* style;
    render::CameraPreset camera;
};

class StyleReference : public test::GpuTest, public ::testing::WithParamInterface<StyleCase> {};

TEST_P(StyleReference, BitIdentical) {
    const StyleCase& p = GetParam();
    render::Camera cam = render::presetCamera(p.camera, render::framingOf(referenceCity()), float(kWidth) / kHeight);
    render::Style style = render::loadStyle(p.style);
    auto img = test::renderMesh(referenceMesh(), cam, style, kWidth, kHeight, 4);
    expectBitIdentical(image::toSrgb8(img), std::string(p.style) + "_" + render::cameraPresetName(p.camera) + ".png");
}

std::vector<StyleCase> allCases() {
    std::vector<StyleCase> out;
    for (const char* s : {"panorama", "plan", "ink", "pencil", "charcoal", "blueprint", "architect"})
        for (render::CameraPreset c : {render::CameraPreset::Birdseye, render::CameraPreset::Street,
                                       render::CameraPreset::Top})
            out.push_back({s, c});
    return out;
}

INSTANTIATE_TEST_SUITE_P(Presets, StyleReference, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<StyleCase>& i) {
                             return std::string(i.param.style) + "_" + render::cameraPresetName(i.param.camera);
                         });

// One real model per format, each in its own style.
struct ModelCase {
    const char* file;  // under the test data folder
    const char* style;
    const char* reference;
};

class StyleReferenceModel : public test::GpuTest, public ::testing::WithParamInterface<ModelCase> {};

TEST_P(StyleReferenceModel, BitIdentical) {
    auto data = test::testDataDir();
    if (!data) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const ModelCase& c = GetParam();
    models::LoadedModel m = models::loadModel(*data + c.file);
    render::Framing f = render::framingOfBox(m.mesh.boundsMin, m.mesh.boundsMax);
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, f, float(kWidth) / kHeight);
    auto img = test::renderMesh(m.mesh, cam, render::loadStyle(c.style), kWidth, kHeight, 4);
    expectBitIdentical(image::toSrgb8(img), c.reference);
}

INSTANTIATE_TEST_SUITE_P(
    Formats, StyleReferenceModel,
    ::testing::Values(ModelCase{"/city-gltf-cityjson2gltf/delft/delft.gltf", "pencil", "model_delft_pencil_birdseye.png"},
                      ModelCase{"/cityjson-cjio-testdata/delft.json", "ink", "model_delft_cityjson_ink_birdseye.png"},
                      ModelCase{"/osm-buildings/hamburg_hagenbeck.osm", "panorama",
                                "model_hamburg_osm_panorama_birdseye.png"}),
    [](const ::testing::TestParamInfo<ModelCase>& i) {
        return std::string(i.index == 0 ? "gltf" : i.index == 1 ? "cityjson" : "osm");
    });

}  // namespace
