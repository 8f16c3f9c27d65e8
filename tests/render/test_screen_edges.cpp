// Issue 6c baseline: screen-space edge detection from the depth buffer. On a
// box standing on a ground plane the detected pixels lie on the box's
// projected visible edges (silhouette and creases, within 2 px), cover them,
// and leave the faces' interiors and the (grazing) ground untouched.
#include "edge_test_util.hpp"

#include "city/mesh.hpp"
#include "baselines/baseline.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <algorithm>
#include <vector>

using namespace vedute;
using test::projectPx;

namespace {

constexpr uint32_t W = 320, H = 240;

city::CityMesh boxOnGround() {
    city::CityMesh m;
    const float g = 500.0f;  // far past the frame: no ground outline in view
    const glm::vec3 corners[4] = {{-g, -g, 0}, {g, -g, 0}, {g, g, 0}, {-g, g, 0}};
    for (const auto& p : corners)
        m.vertices.push_back({p, {0, 0, 1}, city::SurfaceClass::Street, false, city::kNoBuilding});
    m.indices = {0, 1, 2, 0, 2, 3};
    m.groundFirstIndex = 0;
    m.groundIndexCount = 6;
    city::meshBuilding(test::boxBuilding({0, 0}, {20, 20}, 16.0f), 0, m);
    return m;
}

render::Camera boxCamera() {
    render::Camera cam;
    cam.eye = {70.0f, -40.0f, 55.0f};
    cam.target = {0.0f, 0.0f, 6.0f};
    cam.fovYDeg = 30.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 800.0f;
    return cam;
}

bool visibleEdge(const city::MeshEdge& e, glm::vec3 eye) {
    glm::vec3 mid = 0.5f * (e.p0 + e.p1);
    return glm::dot(e.n0, eye - mid) > 0.0f || glm::dot(e.n1, eye - mid) > 0.0f;
}

bool differs(const image::ImageRGBA& a, const image::ImageRGBA& b, uint32_t x, uint32_t y) {
    const float *p = a.at(x, y), *q = b.at(x, y);
    return p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
}

class ScreenEdges : public test::GpuTest {};

TEST_F(ScreenEdges, OutlinesTheBoxAndNothingElse) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = boxOnGround();
    render::SceneBuffers scene(ctx, mesh);
    render::Camera cam = boxCamera();
    std::vector<std::pair<glm::vec2, glm::vec2>> segments;  // the box's visible edges on screen
    for (const auto& e : mesh.edges)
        if (visibleEdge(e, cam.eye)) segments.push_back({projectPx(cam, e.p0, W, H), projectPx(cam, e.p1, W, H)});
    ASSERT_EQ(segments.size(), 9u);
    render::Style plain = test::testStyle();
    render::Style style = plain;
    style.edges.enabled = true;
    for (auto& k : style.edges.classes) k = {true, 1.0f, glm::vec3(1.0f, 0.0f, 1.0f), 1.0f, 1.0f};

    for (uint32_t msaa : {1u, 4u}) {
        render::OffscreenTarget target(ctx, W, H, render::supportedSamples(ctx, msaa));
        render::Renderer renderer(ctx, target.formats());
        renderer.renderOffscreen(target, scene, cam, plain);
        auto faces = target.read();
        baselines::install("screen-edges", renderer);
        render::FrameStats st = renderer.renderOffscreen(target, scene, cam, style);
        auto edges = target.read();
        const std::string what = "msaa " + std::to_string(msaa);
        bool timed = false;
        for (const auto& p : st.passes) {
            EXPECT_NE(p.name, "edges") << what << ": the stroke pass ran too";
            timed |= p.name == "screen_edges";
        }
        EXPECT_TRUE(timed) << what;

        // Every detected pixel lies on a visible edge (its centre within 2 px).
        size_t detected = 0, stray = 0;
        for (uint32_t y = 0; y < H; ++y)
            for (uint32_t x = 0; x < W; ++x) {
                if (!differs(faces, edges, x, y)) continue;
                ++detected;
                glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
                float d = 1e9f;
                for (const auto& s : segments) d = std::min(d, test::distanceToSegment(c, s.first, s.second));
                if (d > 2.0f) {
                    if (stray < 5) ADD_FAILURE() << what << ": edge pixel at " << x << "," << y << " is " << d << " px off";
                    ++stray;
                }
            }
        EXPECT_EQ(stray, 0u) << what;
        EXPECT_GT(detected, 200u) << what;
        // Every visible edge is found along its length (a detected pixel within 2 px).
        for (const auto& s : segments) {
            int found = 0, samples = 0;
            for (int k = 1; k < 20; ++k) {
                glm::vec2 p = glm::mix(s.first, s.second, float(k) / 20.0f);
                ++samples;
                bool hit = false;
                for (int dy = -2; dy <= 2 && !hit; ++dy)
                    for (int dx = -2; dx <= 2 && !hit; ++dx) {
                        int x = int(p.x) + dx, y = int(p.y) + dy;
                        if (x < 0 || y < 0 || x >= int(W) || y >= int(H)) continue;
                        if (!differs(faces, edges, uint32_t(x), uint32_t(y))) continue;
                        hit = test::distanceToSegment({x + 0.5f, y + 0.5f}, s.first, s.second) <= 2.0f;
                    }
                found += hit;
            }
            EXPECT_GE(found, samples - 1) << what << ": edge from " << s.first.x << "," << s.first.y << " to "
                                          << s.second.x << "," << s.second.y << " found at " << found << "/" << samples;
        }
        // Face interiors (the visible faces' centres) and the ground far from the box are untouched.
        for (glm::vec3 p : {glm::vec3(0, 0, 16), glm::vec3(10, 0, 8), glm::vec3(0, -10, 8), glm::vec3(15, -15, 0),
                            glm::vec3(25, 0, 0), glm::vec3(-60, 40, 0), glm::vec3(-50, 0, 0), glm::vec3(-20, -15, 0)}) {
            glm::vec2 px = projectPx(cam, p, W, H);
            ASSERT_TRUE(px.x >= 0 && px.y >= 0 && px.x < W && px.y < H);
            EXPECT_FALSE(differs(faces, edges, uint32_t(px.x), uint32_t(px.y))) << what << " at " << px.x << "," << px.y;
        }
    }
}

TEST_F(ScreenEdges, OrthographicPlanOutlinesTheRoof) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = boxOnGround();
    render::SceneBuffers scene(ctx, mesh);
    render::Camera cam;
    cam.orthographic = true;
    cam.orthoHeight = 60.0f;
    cam.eye = {0, 0, 100};
    cam.target = {0, 0, 0};
    cam.up = {0, 1, 0};
    cam.nearPlane = 1.0f;
    cam.farPlane = 300.0f;
    render::Style plain = test::testStyle();
    render::Style style = plain;
    style.edges.enabled = true;
    for (auto& k : style.edges.classes) k = {true, 1.0f, glm::vec3(1.0f, 0.0f, 1.0f), 1.0f, 1.0f};
    render::OffscreenTarget target(ctx, W, H, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.renderOffscreen(target, scene, cam, plain);
    auto faces = target.read();
    baselines::install("screen-edges", renderer);
    renderer.renderOffscreen(target, scene, cam, style);
    auto edges = target.read();
    // The roof square spans +-10 m: 40 px at 4 px per metre around the centre.
    const glm::vec2 lo = projectPx(cam, {-10, -10, 16}, W, H), hi = projectPx(cam, {10, 10, 16}, W, H);
    const float x0 = std::min(lo.x, hi.x), x1 = std::max(lo.x, hi.x), y0 = std::min(lo.y, hi.y), y1 = std::max(lo.y, hi.y);
    size_t detected = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            if (!differs(faces, edges, x, y)) continue;
            ++detected;
            float cx = x + 0.5f, cy = y + 0.5f;
            float d = std::min({std::abs(cx - x0), std::abs(cx - x1), std::abs(cy - y0), std::abs(cy - y1)});
            bool inside = cx > x0 - 2 && cx < x1 + 2 && cy > y0 - 2 && cy < y1 + 2;
            EXPECT_TRUE(inside && d <= 2.0f) << "pixel " << x << "," << y;
        }
    EXPECT_GT(detected, size_t(1.8f * (x1 - x0 + y1 - y0)));  // >= 90 % of the perimeter
}

}  // namespace
