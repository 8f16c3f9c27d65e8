// Procedural windows on lavapipe (validation on): near, a wall of N floors
// shows N rows of windows (and one column per bay); far, none are drawn
// (the frame equals the one without windows, pixel for pixel); in between,
// a slow dolly passes through single windows, floor bands and nothing with
// no jump between two adjacent frames (with the fade band off, the same
// measure sees the jump). Objects with windows of their own get none.
#include "test_support.hpp"

#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace vedute;

namespace {

constexpr uint32_t W = 320, H = 240;

// A 20 m x 12 m box, 15 m tall; its south wall faces the camera.
city::CityMesh box(float floorHeight) {
    city::Building b = test::boxBuilding({0, 0}, {20, 12}, 15.0f);
    b.floorHeight = floorHeight;
    city::CityMesh m;
    city::meshBuilding(b, 0, m);
    return m;
}

render::Style windowStyle() {
    render::Style s = test::testStyle();
    s.light = {200.0f, 30.0f, render::LightSpace::World};  // the south wall lit
    s.windows.enabled = true;
    return s;
}

// Looking north at the south wall (y = -6) from `distance` metres, level with its middle.
render::Camera facing(float distance) {
    render::Camera cam;
    cam.eye = {0.0f, -6.0f - distance, 7.5f};
    cam.target = {0.0f, 0.0f, 7.5f};
    cam.fovYDeg = 40.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 2000.0f;
    return cam;
}

glm::vec2 project(const render::Camera& cam, glm::vec3 p) { return test::toPixel(cam, p, W, H); }

// Renders several frames of one scene with one renderer.
struct Bench {
    render::SceneBuffers scene;
    render::OffscreenTarget target;
    render::Renderer renderer;
    explicit Bench(const city::CityMesh& m)
        : scene(test::gpu(), m), target(test::gpu(), W, H, VK_SAMPLE_COUNT_1_BIT), renderer(test::gpu(), target.formats()) {}
    image::ImageRGBA render(const render::Camera& cam, const render::Style& s) {
        renderer.renderOffscreen(target, scene, cam, s);
        return target.read();
    }
};

// How far a pixel lies from the wall's tone toward the window's (0 wall, 1 window).
struct WindowShare {
    glm::vec3 wall, window;
    explicit WindowShare(const render::Style& s) {
        const glm::vec3 L = render::lightDirection(s.light, facing(10.0f));
        const float d = glm::dot(glm::vec3(0, -1, 0), L);
        const int tone = d < s.tone.darkBelow ? 0 : (d < s.tone.lightAbove ? 1 : 2);
        wall = s.palette[int(render::PaletteRow::Wall)][tone];
        window = s.palette[int(render::PaletteRow::Window)][tone];
    }
    float operator()(const float* px) const {
        const glm::vec3 d = window - wall;
        return glm::dot(glm::vec3(px[0], px[1], px[2]) - wall, d) / glm::dot(d, d);
    }
};

// Runs of window pixels (share > 0.5) along a line of pixels.
int runs(const std::vector<float>& share) {
    int n = 0;
    bool in = false;
    for (float t : share) {
        const bool w = t > 0.5f;
        if (w && !in) ++n;
        in = w;
    }
    return n;
}

std::vector<float> column(const image::ImageRGBA& img, const WindowShare& share, int x, int y0, int y1) {
    std::vector<float> out;
    for (int y = y0; y <= y1; ++y) out.push_back(share(img.at(x, y)));
    return out;
}

std::vector<float> row(const image::ImageRGBA& img, const WindowShare& share, int y, int x0, int x1) {
    std::vector<float> out;
    for (int x = x0; x <= x1; ++x) out.push_back(share(img.at(x, y)));
    return out;
}

size_t differingPixels(const image::ImageRGBA& a, const image::ImageRGBA& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
    return n;
}

class Windows : public test::GpuTest {};

TEST_F(Windows, ANearWallOfNFloorsShowsNRows) {
    struct Case {
        float floorHeight;  // the building's (0: unknown, the style's)
        float styleFloor;
        int rows;
    };
    const Case cases[] = {{3.0f, 3.0f, 5}, {2.5f, 3.0f, 6}, {0.0f, 5.0f, 3}, {0.0f, 3.0f, 5}};
    const render::Camera cam = facing(28.0f);
    const glm::vec2 lo = project(cam, {-10, -6, 0}), hi = project(cam, {10, -6, 15});
    const int x0 = int(std::min(lo.x, hi.x)) + 2, x1 = int(std::max(lo.x, hi.x)) - 2;
    const int y0 = int(std::min(lo.y, hi.y)) + 1, y1 = int(std::max(lo.y, hi.y)) - 1;
    ASSERT_GT(y1 - y0, 100);  // a floor is well over windows_px on screen
    for (const Case& c : cases) {
        render::Style s = windowStyle();
        s.windows.floorHeight = c.styleFloor;
        Bench bench(box(c.floorHeight));
        const image::ImageRGBA img = bench.render(cam, s);
        const WindowShare share(s);
        // Bays: round(20 / 3) = 7 of 20/7 m; the middle one is centred on x = 0.
        const int mid = int(project(cam, {0, -6, 7.5f}).x);
        EXPECT_EQ(runs(column(img, share, mid, y0, y1)), c.rows) << "floor height " << c.floorHeight;
        // Along the middle of the lowest floor's windows: one per bay.
        const float fh = 15.0f / float(c.rows);
        const float z = (s.windows.sill + 0.5f * s.windows.height) * fh;
        const int y = int(project(cam, {0, -6, z}).y);
        EXPECT_EQ(runs(row(img, share, y, x0, x1)), 7) << "floor height " << c.floorHeight;
        // Between two columns the wall keeps its own tone.
        EXPECT_NEAR(share(img.at(int(project(cam, {20.0f / 14.0f, -6, z}).x), y)), 0.0f, 0.02f);
    }
}

TEST_F(Windows, FarWallsShowNoWindowsAndOwnWindowsSkipThem) {
    Bench bench(box(3.0f));
    render::Style on = windowStyle(), off = on;
    off.windows.enabled = false;
    // 400 m away a floor is ~2.5 px, below bands_px: exactly the frame without windows.
    const render::Camera far = facing(400.0f);
    EXPECT_EQ(differingPixels(bench.render(far, on), bench.render(far, off)), 0u);
    // Near, the windows show (the check above can fail).
    const render::Camera near = facing(28.0f);
    EXPECT_GT(differingPixels(bench.render(near, on), bench.render(near, off)), 2000u);

    // An object with window surfaces of its own (here: its hidden bottom face) gets none.
    city::CityMesh own = box(3.0f);
    for (auto& v : own.vertices)
        if (v.surface == city::SurfaceClass::Ground) v.surface = city::SurfaceClass::Window;
    Bench ownBench(own);
    EXPECT_EQ(differingPixels(ownBench.render(near, on), ownBench.render(near, off)), 0u);
}

// Over the wall's inside: the mean window share (what bands fade) and the
// mean distance of each pixel from its pixel row's mean (the columns of
// single windows, which bands do not have).
struct WallLook {
    float share = 0.0f, columns = 0.0f;
};

WallLook look(const image::ImageRGBA& img, const render::Camera& cam, const WindowShare& share) {
    const glm::vec2 lo = project(cam, {-10, -6, 0}), hi = project(cam, {10, -6, 15});
    const int x0 = int(std::ceil(std::min(lo.x, hi.x))) + 1, x1 = int(std::floor(std::max(lo.x, hi.x))) - 2;
    const int y0 = int(std::ceil(std::min(lo.y, hi.y))) + 1, y1 = int(std::floor(std::max(lo.y, hi.y))) - 2;
    WallLook l;
    int n = 0;
    for (int y = y0; y <= y1; ++y) {
        const std::vector<float> r = row(img, share, y, x0, x1);
        float mean = 0.0f;
        for (float t : r) mean += t;
        mean /= float(r.size());
        for (float t : r) {
            l.share += t;
            l.columns += std::abs(t - mean);
            ++n;
        }
    }
    l.share /= float(n);
    l.columns /= float(n);
    return l;
}

// A dolly from 50 m to 300 m, 3 % farther each frame: the largest change
// of either measure between adjacent frames, as a fraction of its range
// over the dolly, and whether some frames lie well inside each range.
struct Dolly {
    float shareJump = 0.0f, columnJump = 0.0f;
    bool shareBetween = false, columnsBetween = false;
};

Dolly dolly(Bench& bench, const render::Style& s) {
    const WindowShare share(s);
    std::vector<WallLook> looks;
    for (float d = 50.0f; d <= 300.0f; d *= 1.03f) looks.push_back(look(bench.render(facing(d), s), facing(d), share));
    float maxShare = 0.0f, maxColumns = 0.0f;
    for (const WallLook& l : looks) {
        maxShare = std::max(maxShare, l.share);
        maxColumns = std::max(maxColumns, l.columns);
    }
    Dolly out;
    for (size_t k = 0; k < looks.size(); ++k) {
        const WallLook& l = looks[k];
        out.shareBetween |= l.share > 0.25f * maxShare && l.share < 0.75f * maxShare;
        out.columnsBetween |= l.columns > 0.25f * maxColumns && l.columns < 0.75f * maxColumns;
        if (k == 0) continue;
        out.shareJump = std::max(out.shareJump, std::abs(l.share - looks[k - 1].share) / maxShare);
        out.columnJump = std::max(out.columnJump, std::abs(l.columns - looks[k - 1].columns) / maxColumns);
    }
    // The dolly starts with single windows and ends with none.
    EXPECT_GT(looks.front().columns, 0.5f * maxColumns);
    EXPECT_LT(looks.back().share, 0.02f * maxShare);
    return out;
}

TEST_F(Windows, ASlowDollyFadesBetweenTheLevelsWithoutAPop) {
    Bench bench(box(3.0f));
    render::Style s = windowStyle();  // windows from 12 px, bands from 4 px, 4 px fades
    const Dolly faded = dolly(bench, s);
    EXPECT_TRUE(faded.shareBetween) << "no frame between floor bands and nothing";
    EXPECT_TRUE(faded.columnsBetween) << "no frame between single windows and bands";
    // The fade bands span ~10 and ~23 frames: no frame changes by a quarter of a range.
    EXPECT_LT(faded.shareJump, 0.25f);
    EXPECT_LT(faded.columnJump, 0.25f);
    // Without fade bands the same measure sees the pops.
    s.windows.fadePx = 0.0f;
    const Dolly popping = dolly(bench, s);
    EXPECT_GT(popping.shareJump, 0.5f);
    EXPECT_GT(popping.columnJump, 0.5f);
}

}  // namespace
