// Tone shading on lavapipe (validation on): a single box under three-tone
// shading shows exactly the three expected shades where the CPU projection
// of each face lands, and the background is the sky colour; model colour
// hints tint the tones (keeping their luminance) and vanish at strength 0.
#include "test_support.hpp"

#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/scene_buffers.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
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


// ---- model colour hints -------------------------------------------------

// Two boxes side by side on screen (along the view's perpendicular), the
// first hinted red and the second blue (hinted = false: no hints at all).
city::CityMesh twoBoxes(bool hinted) {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({-12, -12}, {10, 10}, 14.0f), 0, m);
    const size_t firstOfSecond = m.vertices.size();
    city::meshBuilding(test::boxBuilding({12, 12}, {10, 10}, 14.0f), 1, m);
    if (hinted) {
        m.hintColors = {{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
        for (size_t i = 0; i < m.vertices.size(); ++i) m.vertices[i].hint = i < firstOfSecond ? 1 : 2;
    }
    return m;
}

float luminance(const float* px) { return 0.2126f * px[0] + 0.7152f * px[1] + 0.0722f * px[2]; }

TEST_F(ToneShading, ModelColourHintsTintTheTonesAndKeepThemApart) {
    const uint32_t W = 320, H = 240;
    render::Style style = test::testStyle();
    style.light = {250.0f, 35.0f, render::LightSpace::World};
    style.tone = {3, 0.1f, 0.5f};
    style.modelColors.strength = 1.0f;
    render::Camera cam = boxCamera();
    auto img = test::renderMesh(twoBoxes(true), cam, style, W, H);
    glm::vec3 L = render::lightDirection(style.light, cam);

    struct Probe {
        const char* name;
        glm::vec3 offset, normal;
        int row;
    };
    const Probe probes[] = {
        {"roof", {0, 0, 14}, {0, 0, 1}, int(render::PaletteRow::Roof)},
        {"south wall", {0, -5, 7}, {0, -1, 0}, int(render::PaletteRow::Wall)},
        {"east wall", {5, 0, 7}, {1, 0, 0}, int(render::PaletteRow::Wall)},
    };
    for (int box = 0; box < 2; ++box) {
        const glm::vec3 centre = box == 0 ? glm::vec3(-12, -12, 0) : glm::vec3(12, 12, 0);
        std::set<int> lums;
        for (const Probe& p : probes) {
            std::string what = std::string(box == 0 ? "red box " : "blue box ") + p.name;
            glm::ivec2 q = project(cam, centre + p.offset, W, H);
            ASSERT_TRUE(q.x >= 0 && q.y >= 0 && q.x < int(W) && q.y < int(H)) << what;
            const float* px = img.at(q.x, q.y);
            const glm::vec3 tone = style.palette[p.row][expectedTone(style, glm::dot(p.normal, L))];
            // The hint's hue, at the palette tone's luminance.
            if (box == 0) {
                EXPECT_GT(px[0], px[2] + 0.05f) << what;
                EXPECT_GT(px[0], px[1]) << what;
            } else {
                EXPECT_GT(px[2], px[0] + 0.05f) << what;
                EXPECT_GT(px[2], px[1]) << what;
            }
            EXPECT_NEAR(luminance(px), 0.2126f * tone.r + 0.7152f * tone.g + 0.0722f * tone.b, 4e-3f) << what;
            lums.insert(int(std::lround(luminance(px) * 100)));
        }
        // The three faces take three tones, still told apart.
        EXPECT_EQ(lums.size(), 3u) << (box == 0 ? "red box" : "blue box");
    }

    // Half strength lies between palette and hint: redder than the palette, less than full.
    style.modelColors.strength = 0.5f;
    auto half = test::renderMesh(twoBoxes(true), cam, style, W, H);
    style.modelColors.strength = 0.0f;
    auto none = test::renderMesh(twoBoxes(true), cam, style, W, H);
    glm::ivec2 q = project(cam, glm::vec3(-12, -12, 0) + probes[1].offset, W, H);
    auto redness = [&](const image::ImageRGBA& i) { return i.at(q.x, q.y)[0] - i.at(q.x, q.y)[2]; };
    EXPECT_GT(redness(half), redness(none) + 0.02f);
    EXPECT_LT(redness(half), redness(img) - 0.02f);
}

TEST_F(ToneShading, StrengthZeroOrNoHintsIsThePalette) {
    const uint32_t W = 200, H = 150;
    render::Style style = test::testStyle();
    style.light = {250.0f, 35.0f, render::LightSpace::World};
    render::Camera cam = boxCamera();
    style.modelColors.strength = 0.0f;
    auto hinted = test::renderMesh(twoBoxes(true), cam, style, W, H);
    auto plain = test::renderMesh(twoBoxes(false), cam, style, W, H);
    style.modelColors.strength = 1.0f;
    auto plainFull = test::renderMesh(twoBoxes(false), cam, style, W, H);
    ASSERT_EQ(hinted.pixels.size(), plain.pixels.size());
    size_t differ = 0, differFull = 0;
    for (size_t i = 0; i < plain.pixels.size(); ++i) {
        differ += hinted.pixels[i] != plain.pixels[i];
        differFull += plainFull.pixels[i] != plain.pixels[i];
    }
    EXPECT_EQ(differ, 0u) << "strength 0 must leave hinted faces exactly as without hints";
    EXPECT_EQ(differFull, 0u) << "without hints the strength must not matter";
    // A hint index past the table is refused when uploading.
    city::CityMesh bad = twoBoxes(true);
    bad.vertices[0].hint = 3;
    EXPECT_NE(test::errorOf([&] { render::SceneBuffers s(test::gpu(), bad); }).find("colour hint 3"), std::string::npos);
}

}  // namespace
