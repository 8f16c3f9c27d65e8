// Panoramic height scaling on lavapipe (validation on): seen from the side
// (orthographic, so heights map to pixels linearly) a gable house's wall
// and roof heights change by the body and roof factors, landmarks too; its
// strokes lie on the scaled eave and ridge, not the unscaled ones; and a
// building that only the scaling brings into the view is not culled
// (culling on and off give the same frame).
#include "test_support.hpp"

#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/cull_reference.hpp"
#include "render/height_scale.hpp"
#include "render/object_buffer.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

using namespace vedute;

namespace {

constexpr uint32_t W = 320, H = 240;
constexpr float kEave = 12.0f;

// A gable house 20 m x 12 m, eave 12 m, ridge along x; its south wall and
// south roof plane face the camera.
city::Building house(bool landmark) {
    city::Building b = test::boxBuilding({0, 0}, {20, 12}, kEave, city::RoofStyle::Gable);
    b.landmark = landmark;
    return b;
}

float rise(const city::Building& b) { return city::roofRise(b); }

// Orthographic, looking north, 40 m of height over 240 px (6 px per metre), z from -4 to 36.
render::Camera side() {
    render::Camera cam;
    cam.orthographic = true;
    cam.orthoHeight = 40.0f;
    cam.eye = {0.0f, -200.0f, 16.0f};
    cam.target = {0.0f, 0.0f, 16.0f};
    cam.nearPlane = 1.0f;
    cam.farPlane = 1000.0f;
    return cam;
}

glm::vec2 project(const render::Camera& cam, glm::vec3 p) { return test::toPixel(cam, p, W, H); }

using Frame = test::RenderedFrame;
Frame render(const city::CityMesh& m, const render::Camera& cam, const render::Style& s, bool culling = true) {
    return test::renderFrame(m, cam, s, W, H, culling);
}

render::Style scaled(float body, float roof) {
    render::Style s = test::testStyle();
    s.light = {200.0f, 35.0f, render::LightSpace::World};
    s.heightScale = {body, roof};
    return s;
}

// Which of `rows` a pixel shows (the nearest of their tones; -1: the sky).
int rowOf(const float* px, const render::Style& s, std::initializer_list<int> rows) {
    const glm::vec3 c(px[0], px[1], px[2]);
    float best = glm::length(c - s.sky);
    int row = -1;
    for (int r : rows)
        for (int t = 0; t < 3; ++t) {
            const float d = glm::length(c - s.palette[r][t]);
            if (d < best) {
                best = d;
                row = r;
            }
        }
    return row;
}

// Pixels of each of `rows` in image column x, by row.
std::vector<int> rowCounts(const image::ImageRGBA& img, int x, const render::Style& s, std::initializer_list<int> rows) {
    std::vector<int> n(render::kPaletteRows, 0);
    for (uint32_t y = 0; y < H; ++y) {
        const int r = rowOf(img.at(x, y), s, rows);
        if (r >= 0) ++n[r];
    }
    return n;
}

class HeightScale : public test::GpuTest {};

TEST_F(HeightScale, WallAndRoofHeightsChangeByTheFactors) {
    for (bool landmark : {false, true}) {
        const city::Building b = house(landmark);
        city::CityMesh m;
        city::meshBuilding(b, 0, m);
        const int wallRow = int(landmark ? render::PaletteRow::LandmarkWall : render::PaletteRow::Wall);
        const int roofRow = int(landmark ? render::PaletteRow::LandmarkRoof : render::PaletteRow::Roof);
        const float pxPerM = float(H) / side().orthoHeight;
        for (auto [body, roof] : {std::pair{1.0f, 1.0f}, std::pair{1.5f, 0.5f}, std::pair{0.8f, 2.0f}}) {
            const render::Style s = scaled(body, roof);
            const Frame f = render(m, side(), s);
            const std::vector<int> n = rowCounts(f.img, int(W) / 2, s, {wallRow, roofRow});
            const std::string what = std::string(landmark ? "landmark" : "house") + " body " + std::to_string(body) +
                                     " roof " + std::to_string(roof);
            // Projected heights: the wall from the ground to the eave, the roof plane above (±1.5 px).
            EXPECT_NEAR(float(n[wallRow]), kEave * body * pxPerM, 1.5f) << what;
            EXPECT_NEAR(float(n[roofRow]), rise(b) * roof * pxPerM, 1.5f) << what;
        }
    }
}

TEST_F(HeightScale, StrokesLieOnTheScaledEdges) {
    const city::Building b = house(false);
    city::CityMesh m;
    city::meshBuilding(b, 0, m);
    render::Style s = scaled(1.5f, 0.5f);
    s.edges.enabled = true;
    s.edges.overshoot = {0.0f, 0.0f};
    s.edges.tiltDeg = {0.0f, 0.0f};
    s.edges.widthSpread = s.edges.brightnessSpread = s.edges.alphaSpread = 0.0f;
    for (auto& k : s.edges.classes) {
        k.color = {0.0f, 0.0f, 1.0f};  // blue: no face or the sky is
        k.width = 2.0f;
        k.alpha = 1.0f;
        k.brightness = 1.0f;
    }
    const render::Camera cam = side();
    const Frame f = render(m, cam, s);
    // The centres of the blue runs down the middle column: the ridge, the eave, the ground.
    std::vector<float> centres;
    int start = -1;
    for (int y = 0; y <= int(H); ++y) {
        const float* px = y < int(H) ? f.img.at(W / 2, y) : nullptr;
        const bool blue = px && px[2] - std::max(px[0], px[1]) > 0.2f;
        if (blue && start < 0) start = y;
        if (!blue && start >= 0) {
            centres.push_back(0.5f * float(start + y - 1));
            start = -1;
        }
    }
    const float eave = kEave * 1.5f, ridge = eave + rise(b) * 0.5f;
    const float expected[] = {project(cam, {0, 0, ridge}).y, project(cam, {0, -6, eave}).y, project(cam, {0, -6, 0}).y};
    ASSERT_EQ(centres.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(centres[k] + 0.5f, expected[k], 2.0f) << "stroke " << k;
    // Not where the unscaled eave and ridge project (18 and 21 px away).
    for (float z : {kEave, kEave + rise(b)})
        for (float c : centres) EXPECT_GT(std::abs(c + 0.5f - project(cam, {0, -6, z}).y), 6.0f) << z;
}

TEST_F(HeightScale, CullBoundsFollowTheScaling) {
    // A flat box 12 m tall under a view that starts 20 m up: unscaled it lies
    // wholly below the frustum; at twice the body height it reaches 24 m.
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {20, 12}, 12.0f), 0, m);
    render::Camera cam = side();
    cam.orthoHeight = 20.0f;
    cam.eye.z = cam.target.z = 30.0f;
    const render::Style s = scaled(2.0f, 1.0f);
    // The CPU reference agrees: culled unscaled, visible scaled.
    const gpu::GpuObject o = render::objectRecords(m)[0];
    gpu::CullUniforms u = render::cullUniforms(cam, W, H, s.edges.lod, 1, true);
    EXPECT_FALSE(render::cullObject(o, u).visible);
    render::setHeightScale(u, s.heightScale);
    EXPECT_TRUE(render::cullObject(o, u).visible);

    const Frame culled = render(m, cam, s, true), direct = render(m, cam, s, false);
    ASSERT_TRUE(culled.stats.gpuDriven);
    EXPECT_EQ(culled.stats.cull.faceDraws, 1u);
    EXPECT_EQ(culled.stats.cull.frustumCulled, 0u);
    // 4 m of wall at 12 px per metre in the bottom rows.
    const int wall = int(render::PaletteRow::Wall);
    const std::vector<int> n = rowCounts(culled.img, int(W) / 2, s, {wall});
    EXPECT_NEAR(float(n[wall]), 4.0f * float(H) / cam.orthoHeight, 1.5f);
    size_t differ = 0;
    for (size_t i = 0; i < culled.img.pixels.size(); ++i) differ += culled.img.pixels[i] != direct.img.pixels[i];
    EXPECT_EQ(differ, 0u) << "culling on and off must give the same frame";
    // Unscaled, it is culled and nothing of it shows.
    const Frame unscaled = render(m, cam, scaled(1.0f, 1.0f), true);
    EXPECT_EQ(unscaled.stats.cull.frustumCulled, 1u);
    EXPECT_EQ(rowCounts(unscaled.img, int(W) / 2, s, {wall})[wall], 0);
}

}  // namespace
