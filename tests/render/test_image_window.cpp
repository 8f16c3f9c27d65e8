// Windows of a larger image (render/image_window.hpp): the cropped
// projection puts every point where the whole image has it, and an image
// rendered as tiles equals the image rendered whole (what vedute-capture's
// posters rely on), seams included.
#include "test_support.hpp"
#include "small_city.hpp"

#include "image/image_io.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"

#include <algorithm>
#include <cstdlib>
#include <random>

using namespace vedute;

namespace {

glm::dvec2 pixelOf(const glm::mat4& vp, glm::vec3 p, double width, double height) {
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    return {(double(c.x) / c.w * 0.5 + 0.5) * width, (double(c.y) / c.w * 0.5 + 0.5) * height};
}

void expectWindowPixelsAreImagePixels(const render::Camera& cam, uint32_t W, uint32_t H) {
    const render::ImageWindow window{W, H, 3 * int64_t(W) / 5, int64_t(H) / 4, W / 7, H / 9};
    const glm::mat4 whole = cam.viewProjection(float(W) / float(H));
    const glm::mat4 cropped = render::windowViewProjection(cam, window);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-300.0f, 300.0f);
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 p(u(rng), u(rng), u(rng) * 0.1f + 30.0f);
        const glm::dvec2 inImage = pixelOf(whole, p, W, H);
        const glm::dvec2 inWindow = pixelOf(cropped, p, window.width, window.height);
        // Float matrices: a few thousandths of a pixel at 30,000 px.
        EXPECT_NEAR(inWindow.x + double(window.x), inImage.x, 2e-3 * W / 1000.0 + 1e-3) << i;
        EXPECT_NEAR(inWindow.y + double(window.y), inImage.y, 2e-3 * H / 1000.0 + 1e-3) << i;
        // Depth (reversed Z) and clip w are the whole image's.
        const glm::vec4 a = whole * glm::vec4(p, 1.0f), b = cropped * glm::vec4(p, 1.0f);
        EXPECT_NEAR(b.z / b.w, a.z / a.w, 1e-6f);
        EXPECT_NEAR(b.w, a.w, 1e-4f * std::abs(a.w));
    }
}

TEST(ImageWindow, CroppedProjectionPutsPointsWhereTheWholeImageHasThem) {
    render::Camera cam;
    cam.eye = {400.0f, -500.0f, 350.0f};
    cam.target = {0.0f, 0.0f, 0.0f};
    cam.nearPlane = 1.0f;
    cam.farPlane = 3000.0f;
    expectWindowPixelsAreImagePixels(cam, 1024, 1024);
    expectWindowPixelsAreImagePixels(cam, 30000, 20000);
    cam.orthographic = true;
    cam.orthoHeight = 800.0f;
    cam.nearPlane = -1000.0f;
    expectWindowPixelsAreImagePixels(cam, 14043, 9933);
}

TEST(ImageWindow, TheWholeImageIsTheCameraItself) {
    render::Camera cam;
    const glm::mat4 a = cam.viewProjection(1.5f), b = render::windowViewProjection(cam, render::wholeImage(1500, 1000));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_EQ(a[c][r], b[c][r]);  // bit for bit: today's frames unchanged
}

// How a tiled render differs from the whole one, in 8-bit sRGB channels.
struct Difference {
    uint64_t pixels = 0, differing = 0, over8 = 0;  // compared; any channel differs; by more than 8 levels
    int maxDiff = 0;
};

void count(Difference& d, const uint8_t* a, const uint8_t* b) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a[c]) - int(b[c])));
    ++d.pixels;
    if (m > 0) ++d.differing;
    if (m > 8) ++d.over8;
    d.maxDiff = std::max(d.maxDiff, m);
}

struct TiledComparison {
    Difference all, seams;  // seams: pixels within 2 px of a tile border
    uint64_t inked = 0;     // pixels of the whole image that are not the sky (something was drawn)
};

// Renders the image whole and as tiles x tiles windows with one renderer and target.
TiledComparison renderTiled(const test::SmallCity& city, const render::Camera& cam, const render::Style& style,
                            uint32_t size, uint32_t tiles) {
    vk::Context& ctx = test::gpu();
    render::OffscreenTarget whole(ctx, size, size, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, whole.formats());
    renderer.renderOffscreen(whole, city.buffers, cam, style);
    const image::Image8 ref = whole.readSrgb8();
    const uint32_t t = size / tiles;
    render::OffscreenTarget tile(ctx, t, t, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer tileRenderer(ctx, tile.formats());
    TiledComparison out;
    const uint8_t* sky = ref.at(0, 0);
    for (uint32_t i = 0; i < size * size; ++i)
        if (std::abs(int(ref.rgb[i * 3]) - int(sky[0])) + std::abs(int(ref.rgb[i * 3 + 1]) - int(sky[1])) > 6) ++out.inked;
    for (uint32_t ty = 0; ty < tiles; ++ty)
        for (uint32_t tx = 0; tx < tiles; ++tx) {
            const render::ImageWindow w{size, size, int64_t(tx * t), int64_t(ty * t), t, t};
            tileRenderer.renderOffscreen(tile, city.buffers, cam, style, w);
            const image::Image8 got = tile.readSrgb8();
            for (uint32_t y = 0; y < t; ++y)
                for (uint32_t x = 0; x < t; ++x) {
                    const uint8_t* a = got.at(x, y);
                    const uint8_t* b = ref.at(tx * t + x, ty * t + y);
                    count(out.all, a, b);
                    const bool seam = (x < 2 && tx > 0) || (x >= t - 2 && tx + 1 < tiles) || (y < 2 && ty > 0) ||
                                      (y >= t - 2 && ty + 1 < tiles);
                    if (seam) count(out.seams, a, b);
                }
        }
    return out;
}

void report(const char* what, const TiledComparison& c) {
    auto line = [](const Difference& d) {
        return std::to_string(d.differing) + " of " + std::to_string(d.pixels) + " differ, " +
               std::to_string(d.over8) + " by more than 8 levels, max " + std::to_string(d.maxDiff);
    };
    std::printf("%s: all pixels: %s; seams: %s; %llu pixels not the sky\n", what, line(c.all).c_str(),
                line(c.seams).c_str(), (unsigned long long)c.inked);
}

// Tolerance: a tile's vertices, moved by the crop's float rounding (about
// 1e-4 px), may flip the coverage of a pixel centre lying on a triangle's
// edge or a stroke's side; such a pixel differs by up to a full step in
// colour. At most 0.3% of the pixels may differ at all and 0.01% by more
// than 8 levels (0.05% along the seams, a smaller sample). Measured on
// lavapipe (Mesa 22.3.6): birdseye architect 0.06% differ (max 5 levels),
// seams 0.09% (max 5); oblique default 0.055%, 10 pixels by more than 8;
// top plan 5 pixels of 262,144; none more than 8 levels along a seam.
void expectTiledEqualsWhole(const TiledComparison& c) {
    ASSERT_GT(c.inked, c.all.pixels / 10) << "the frame shows the city";
    EXPECT_LE(double(c.all.differing), 0.003 * double(c.all.pixels));
    EXPECT_LE(double(c.seams.differing), 0.003 * double(c.seams.pixels));
    EXPECT_LE(double(c.all.over8), 0.0001 * double(c.all.pixels));
    EXPECT_LE(double(c.seams.over8), 0.0005 * double(c.seams.pixels));
}

class TiledRender : public test::GpuTest {};

TEST_F(TiledRender, SixteenTilesEqualTheWholeImageBirdseyeWithStrokesShadowsAndHatching) {
    static const test::SmallCity city(300, 7);
    const render::Camera cam =
        render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(city.city), 1.0f);
    // architect: strokes, hatched ground shadows, the shadow map, windows.
    const render::Style style = render::loadStyle("architect");
    const TiledComparison c = renderTiled(city, cam, style, 1024, 4);
    report("birdseye architect 1024 as 4x4", c);
    expectTiledEqualsWhole(c);
}

TEST_F(TiledRender, SixteenTilesEqualTheWholeImageDefaultStyleWithFog) {
    static const test::SmallCity city(300, 7);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(city.city), 1.0f);
    const render::Style style = render::loadStyle(render::kDefaultStyle);
    const TiledComparison c = renderTiled(city, cam, style, 1024, 4);
    report("oblique default 1024 as 4x4", c);
    expectTiledEqualsWhole(c);
}

TEST_F(TiledRender, SixteenTilesEqualTheWholeImageOrthographicPlan) {
    static const test::SmallCity city(300, 7);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Top, render::framingOf(city.city), 1.0f);
    const render::Style style = render::loadStyle("plan");
    const TiledComparison c = renderTiled(city, cam, style, 512, 4);
    report("top plan 512 as 4x4", c);
    expectTiledEqualsWhole(c);
}

}  // namespace
