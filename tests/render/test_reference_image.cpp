// A small default city frame against a stored reference image.
//
// Tolerance: lavapipe is deterministic, so on it the frame matches exactly;
// to allow other drivers' rasterization rules at polygon borders, a pixel
// counts as different when a channel differs by more than 8/255, and at most
// 0.5 % of pixels may differ, with a mean absolute difference under 1/255.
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
    std::string path = test::sourceDir() + "/tests/reference/" + name;
    const char* update = std::getenv("VEDUTE_UPDATE_REFERENCES");
    if (update && std::string(update) == "1") {
        image::writeImage8(path, got);
        GTEST_SKIP() << "wrote reference " << path;
    }
    ASSERT_TRUE(std::filesystem::exists(path))
        << path << " is missing: run with VEDUTE_UPDATE_REFERENCES=1 to create it";
    image::Image8 ref = image::readImage8(path);
    ASSERT_EQ(ref.width, got.width);
    ASSERT_EQ(ref.height, got.height);
    size_t differing = 0;
    double sumAbs = 0.0;
    for (size_t i = 0; i < size_t(got.width) * got.height; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            int d = std::abs(int(got.rgb[i * 3 + c]) - int(ref.rgb[i * 3 + c]));
            worst = std::max(worst, d);
            sumAbs += d;
        }
        if (worst > 8) ++differing;
    }
    size_t n = size_t(got.width) * got.height;
    double mean = sumAbs / double(n * 3);
    if (differing > 0 || mean > 0.0) {
        // Leave the frame beside the build for a look.
        image::writeImage8(std::filesystem::temp_directory_path().string() + "/vedute-actual-" + name, got);
    }
    EXPECT_LE(double(differing), 0.005 * double(n)) << differing << " of " << n << " pixels differ by more than 8/255";
    EXPECT_LT(mean, 1.0) << "mean absolute difference " << mean << "/255";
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
