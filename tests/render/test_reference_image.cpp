// A small default city frame against a stored reference image.
//
// Exact: lavapipe is deterministic, so any differing channel fails (see
// test::expectMatchesReference). The tests run on lavapipe; another driver's
// rasterization rules at polygon borders would need their own references.
//
// To regenerate on purpose (after an intended look change), run
//   VEDUTE_UPDATE_REFERENCES=1 build/tests/vedute_render_tests --gtest_filter='ReferenceImage.*'
// look at the new PNGs in tests/reference/, and commit them.
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "image/image_io.hpp"
#include "render/style_file.hpp"
#include "render/camera.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace vedute;

namespace {

class ReferenceImage : public test::GpuTest {};

void compareWithReference(const image::Image8& got, const std::string& name) {
    test::expectMatchesReference(got, name);
}

TEST_F(ReferenceImage, SmallDefaultCityBirdseye) {
    city::GeneratorConfig cfg;
    cfg.buildings = 400;
    cfg.seed = 3;
    city::City c = city::generateCity(cfg);
    city::CityMesh mesh = city::meshCity(c);
    const uint32_t W = 320, H = 200;
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(c), float(W) / H);
    render::Style style = render::loadStyle(render::kDefaultStyle);
    auto img = test::renderMesh(mesh, cam, style, W, H, 4);
    compareWithReference(image::toSrgb8(img), "city_400_seed3_birdseye.png");
}

TEST_F(ReferenceImage, SmallDefaultCityTopOrthographic) {
    city::GeneratorConfig cfg;
    cfg.buildings = 400;
    cfg.seed = 3;
    city::City c = city::generateCity(cfg);
    city::CityMesh mesh = city::meshCity(c);
    const uint32_t W = 240, H = 240;
    render::Camera cam = render::presetCamera(render::CameraPreset::Top, render::framingOf(c), float(W) / H);
    render::Style style = render::loadStyle("plan");
    auto img = test::renderMesh(mesh, cam, style, W, H, 1);
    compareWithReference(image::toSrgb8(img), "city_400_seed3_top_plan.png");
}

}  // namespace
