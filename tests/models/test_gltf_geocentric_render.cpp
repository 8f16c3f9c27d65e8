// An earth-centred model renders without jitter (issue 15): the box city at
// Tokyo, 6,370 km from the Earth's centre, placed in its east-north-up
// frame, renders as the same city authored locally, its roofs where a CPU
// projection puts them, and a camera moved by a millimetre changes next to
// nothing. Faces alone and with strokes (validation on).
#include "geo_test_city.hpp"
#include "test_support.hpp"

#include "models/model.hpp"
#include "render/style_file.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace vedute;

namespace {

constexpr uint32_t kW = 160, kH = 120;
// At most this share of pixels may differ (by more than 0.02 in a channel).
constexpr double kMaxDifferingShare = 0.005;

class GeocentricRender : public test::GpuTest {};

models::LoadedModel loadGlb(const std::string& name, const std::string& glb) {
    const std::string path = test::writeTestFile("vedute_geo_", name, glb);
    return models::loadModel(path);
}

double differingShare(const image::ImageRGBA& a, const image::ImageRGBA& b) {
    size_t differ = 0;
    const size_t n = size_t(a.width) * a.height;
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k)
            if (std::fabs(a.pixels[i * 4 + k] - b.pixels[i * 4 + k]) > 0.02f) {
                ++differ;
                break;
            }
    return double(differ) / double(n);
}

bool isSky(const image::ImageRGBA& img, glm::vec2 px, const render::Style& s) {
    const float* p = img.at(uint32_t(px.x), uint32_t(px.y));
    return std::fabs(p[0] - s.sky.r) + std::fabs(p[1] - s.sky.g) + std::fabs(p[2] - s.sky.b) < 0.01f;
}

// `cam` moved by `by` (metres, both eye and target).
render::Camera moved(render::Camera cam, glm::vec3 by) {
    cam.eye += by;
    cam.target += by;
    return cam;
}

TEST_F(GeocentricRender, FarFromTheOriginWithoutJitter) {
    const models::LoadedModel geo =
        loadGlb("tokyo.glb", geo_test::cityGlb(geo_test::Placement::NodeTranslation, 35.681236, 139.767125, 40.0));
    const models::LoadedModel local = loadGlb("local.glb", geo_test::cityGlb(geo_test::Placement::Local));
    ASSERT_TRUE(geo.geoFrame.geocentric);
    ASSERT_GT(glm::length(geo.geoFrame.originEcef), 6.3e6);
    ASSERT_FALSE(local.geoFrame.geocentric);

    // One camera in the city's frame: each mesh is relative to its own origin.
    const render::Framing f = render::framingOfBox(local.mesh.boundsMin, local.mesh.boundsMax);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, f, float(kW) / float(kH));
    const render::Camera geoCam = moved(cam, glm::vec3(local.origin - geo.origin));
    const glm::vec3 mm(0.001f, 0.0f, 0.0f);

    render::Style pencil = render::loadStyle("pencil");
    pencil.fog.enabled = false;
    for (const render::Style& style : {test::testStyle(), pencil}) {
        SCOPED_TRACE(style.edges.enabled ? "with strokes" : "faces");
        const image::ImageRGBA want = test::renderMesh(local.mesh, cam, style, kW, kH);
        const image::ImageRGBA got = test::renderMesh(geo.mesh, geoCam, style, kW, kH);
        const image::ImageRGBA nudged = test::renderMesh(geo.mesh, moved(geoCam, mm), style, kW, kH);
        EXPECT_LE(differingShare(got, want), kMaxDifferingShare) << "not the city authored locally";
        EXPECT_LE(differingShare(got, nudged), kMaxDifferingShare) << "a millimetre moves the image";
        // Each roof's centre (a CPU projection) is on the city, in both.
        for (const geo_test::Box& b : geo_test::kCity) {
            const glm::dvec3 roof((b.lo.x + b.hi.x) * 0.5, (b.lo.y + b.hi.y) * 0.5, b.hi.z);
            const glm::vec2 px = test::toPixel(geoCam, glm::vec3(roof - geo.origin), kW, kH);
            ASSERT_TRUE(px.x >= 0 && px.y >= 0 && px.x < kW && px.y < kH);
            EXPECT_FALSE(isSky(got, px, style)) << "roof at " << px.x << ", " << px.y;
        }
    }
}

}  // namespace
