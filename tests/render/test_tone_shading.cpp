// Tone shading on lavapipe (validation on): a single box under three-tone
// shading shows exactly the three expected shades where the CPU projection
// of each face lands, and the background is the sky colour.
#include "test_support.hpp"

#include "city/mesh.hpp"
#include "render/camera.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

using namespace vedute;

namespace {

city::CityMesh singleBox(float w, float d, float h) {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {w, d}, h), 0, m);
    return m;
}

render::Camera boxCamera() {
    render::Camera cam;
    cam.eye = {60.0f, -60.0f, 55.0f};  // south-east, above
    cam.target = {0.0f, 0.0f, 8.0f};
    cam.fovYDeg = 30.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 500.0f;
    return cam;
}

glm::ivec2 project(const render::Camera& cam, glm::vec3 p, uint32_t w, uint32_t h) {
    glm::vec4 c = cam.viewProjection(float(w) / float(h)) * glm::vec4(p, 1.0f);
    glm::vec2 ndc(c.x / c.w, c.y / c.w);
    return {int(std::floor((ndc.x * 0.5f + 0.5f) * float(w))), int(std::floor((ndc.y * 0.5f + 0.5f) * float(h)))};
}

int expectedTone(const render::Style& s, float d) {
    if (s.tone.levels == 2) return d < s.tone.darkBelow ? 0 : 2;
    return d < s.tone.darkBelow ? 0 : (d < s.tone.lightAbove ? 1 : 2);
}

void expectColor(const float* px, glm::vec3 want, const std::string& what) {
    // Half-float target: 1e-3 covers the rounding of palette values.
    EXPECT_NEAR(px[0], want.r, 2e-3f) << what;
    EXPECT_NEAR(px[1], want.g, 2e-3f) << what;
    EXPECT_NEAR(px[2], want.b, 2e-3f) << what;
}

struct Face {
    const char* name;
    glm::vec3 centre;
    glm::vec3 normal;
    int paletteRow;
};

class ToneShading : public test::GpuTest {};

TEST_F(ToneShading, ThreeTonesLandWhereTheFacesProject) {
    const uint32_t W = 320, H = 240;
    render::Style style = test::testStyle();
    style.light = {250.0f, 35.0f, render::LightSpace::World};
    style.tone = {3, 0.1f, 0.5f};
    render::Camera cam = boxCamera();
    auto img = test::renderMesh(singleBox(20.0f, 20.0f, 16.0f), cam, style, W, H);

    glm::vec3 L = render::lightDirection(style.light, cam);
    const Face faces[] = {
        {"roof", {0, 0, 16}, {0, 0, 1}, int(render::PaletteRow::Roof)},
        {"south wall", {0, -10, 8}, {0, -1, 0}, int(render::PaletteRow::Wall)},
        {"east wall", {10, 0, 8}, {1, 0, 0}, int(render::PaletteRow::Wall)},
    };
    std::set<int> tones;
    for (const Face& f : faces) {
        int tone = expectedTone(style, glm::dot(f.normal, L));
        tones.insert(tone);
        glm::ivec2 p = project(cam, f.centre, W, H);
        ASSERT_TRUE(p.x >= 0 && p.y >= 0 && p.x < int(W) && p.y < int(H)) << f.name;
        expectColor(img.at(p.x, p.y), style.palette[f.paletteRow][tone], f.name);
    }
    // The light was chosen so the three visible faces take all three tones.
    EXPECT_EQ(tones.size(), 3u);

    // Background: the sky colour at a corner.
    expectColor(img.at(2, 2), style.sky, "sky");

    // Exactly three shades besides the sky (msaa 1: no blended edge pixels).
    std::set<std::tuple<int, int, int>> shades;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const float* px = img.at(x, y);
            if (std::abs(px[0] - style.sky.r) < 1e-3f && std::abs(px[1] - style.sky.g) < 1e-3f &&
                std::abs(px[2] - style.sky.b) < 1e-3f)
                continue;
            shades.insert({int(std::lround(px[0] * 1000)), int(std::lround(px[1] * 1000)), int(std::lround(px[2] * 1000))});
        }
    EXPECT_EQ(shades.size(), 3u);
}

TEST_F(ToneShading, TwoToneUsesOnlyDarkAndLight) {
    const uint32_t W = 200, H = 150;
    render::Style style = test::testStyle();
    style.light = {250.0f, 35.0f, render::LightSpace::World};
    style.tone = {2, 0.3f, 0.3f};
    render::Camera cam = boxCamera();
    auto img = test::renderMesh(singleBox(20.0f, 20.0f, 16.0f), cam, style, W, H);
    glm::vec3 L = render::lightDirection(style.light, cam);
    // South wall: dot 0.27 is below 0.3 -> dark under two tones (mid under three).
    glm::vec3 n(0, -1, 0);
    ASSERT_LT(glm::dot(n, L), 0.3f);
    ASSERT_GT(glm::dot(n, L), 0.1f);
    glm::ivec2 p = project(cam, {0, -10, 8}, W, H);
    expectColor(img.at(p.x, p.y), style.palette[int(render::PaletteRow::Wall)][0], "south wall");
    p = project(cam, {0, 0, 16}, W, H);
    expectColor(img.at(p.x, p.y), style.palette[int(render::PaletteRow::Roof)][2], "roof");
}

TEST_F(ToneShading, LandmarksUseTheirOwnPaletteRows) {
    const uint32_t W = 200, H = 150;
    render::Style style = test::testStyle();
    style.light = {250.0f, 35.0f, render::LightSpace::World};
    render::Camera cam = boxCamera();
    city::Building b = test::boxBuilding({0, 0}, {20, 20}, 16.0f);
    b.landmark = true;
    city::CityMesh m;
    city::meshBuilding(b, 0, m);
    auto img = test::renderMesh(m, cam, style, W, H);
    glm::vec3 L = render::lightDirection(style.light, cam);
    glm::ivec2 p = project(cam, {0, 0, 16}, W, H);
    expectColor(img.at(p.x, p.y),
                style.palette[int(render::PaletteRow::LandmarkRoof)][expectedTone(style, L.z)], "landmark roof");
}

}  // namespace
