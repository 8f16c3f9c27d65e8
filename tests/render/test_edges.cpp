// The edge pass on lavapipe with validation on: visible and hidden edges of
// a box, stroke width, overshoot, the start/middle/end segments, determinism
// and frame-to-frame stability of the jitter.
#include "edge_test_util.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/style_file.hpp"
#include "render/edge_buffer.hpp"
#include "baselines/baseline.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <array>
#include <cmath>
#include <vector>

using namespace vedute;
using test::isMagenta;
using test::projectPx;

namespace {

constexpr uint32_t W = 320, H = 240;

city::CityMesh boxMesh() {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {20, 20}, 16.0f), 0, m);
    return m;
}

render::Camera boxCamera() {
    render::Camera cam;
    cam.eye = {70.0f, -40.0f, 55.0f};  // south-east-ish, above: sees the roof, south and east walls
    cam.target = {0.0f, 0.0f, 6.0f};
    cam.fovYDeg = 30.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 500.0f;
    return cam;
}

// An edge of a convex solid is visible iff one of its faces faces the eye.
bool visibleEdge(const city::MeshEdge& e, glm::vec3 eye) {
    glm::vec3 mid = 0.5f * (e.p0 + e.p1);
    return glm::dot(e.n0, eye - mid) > 0.0f || glm::dot(e.n1, eye - mid) > 0.0f;
}

class Edges : public test::GpuTest {};

TEST_F(Edges, VisibleEdgesCarryStrokesHiddenOnesDoNot) {
    city::CityMesh mesh = boxMesh();
    ASSERT_EQ(mesh.edges.size(), 12u);
    render::Camera cam = boxCamera();
    auto img = test::renderMesh(mesh, cam, test::exactEdgeStyle(3.0f, "vis"), W, H);
    int visible = 0, hidden = 0, hiddenChecked = 0;
    std::vector<std::pair<glm::vec2, glm::vec2>> visibleSegments;
    for (const auto& e : mesh.edges)
        if (visibleEdge(e, cam.eye)) visibleSegments.push_back({projectPx(cam, e.p0, W, H), projectPx(cam, e.p1, W, H)});
    for (const auto& e : mesh.edges) {
        bool vis = visibleEdge(e, cam.eye);
        (vis ? visible : hidden)++;
        for (float t : {0.25f, 0.5f, 0.75f}) {
            glm::vec2 p = projectPx(cam, glm::mix(e.p0, e.p1, t), W, H);
            if (vis) {
                EXPECT_TRUE(isMagenta(img, p)) << city::edgeClassName(e.cls) << " at t=" << t << " should carry a stroke";
            } else {
                // Skip samples that happen to lie on a visible edge's stroke.
                bool nearVisible = false;
                for (const auto& s : visibleSegments) nearVisible |= test::distanceToSegment(p, s.first, s.second) < 4.0f;
                if (!nearVisible) {
                    ++hiddenChecked;
                    EXPECT_FALSE(isMagenta(img, p)) << city::edgeClassName(e.cls) << " at t=" << t << " is hidden";
                }
            }
        }
    }
    EXPECT_EQ(visible, 9);
    EXPECT_EQ(hidden, 3);
    EXPECT_GE(hiddenChecked, 4);  // the hidden edges were really looked at
}

// Slab test: does the segment eye->p pass through the box [lo, hi] before p?
bool occludedBy(glm::vec3 eye, glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
    glm::vec3 d = p - eye;
    float t0 = 0.0f, t1 = 0.98f;  // stop short of p itself
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-9f) {
            if (eye[i] < lo[i] || eye[i] > hi[i]) return false;
            continue;
        }
        float a = (lo[i] - eye[i]) / d[i], b = (hi[i] - eye[i]) / d[i];
        t0 = std::max(t0, std::min(a, b));
        t1 = std::min(t1, std::max(a, b));
    }
    return t0 <= t1;
}

TEST_F(Edges, EdgesBehindOtherBuildingsAreHiddenByTheDepthTest) {
    city::CityMesh mesh = boxMesh();
    // A tall, thin tower between the camera and the box.
    const glm::vec2 c(32.0f, -18.0f);
    city::Building tower = test::boxBuilding(c, {8, 8}, 45.0f);
    const size_t boxEdges = mesh.edges.size();
    city::meshBuilding(tower, 1, mesh);
    const glm::vec3 lo(c - glm::vec2(4.0f), 0.0f), hi(c + glm::vec2(4.0f), 45.0f);
    render::Camera cam = boxCamera();
    auto img = test::renderMesh(mesh, cam, test::exactEdgeStyle(3.0f, "occl"), W, H);
    std::vector<std::pair<glm::vec2, glm::vec2>> towerSegments;
    for (size_t i = boxEdges; i < mesh.edges.size(); ++i)
        towerSegments.push_back({projectPx(cam, mesh.edges[i].p0, W, H), projectPx(cam, mesh.edges[i].p1, W, H)});
    int occluded = 0, shown = 0;
    for (size_t i = 0; i < boxEdges; ++i) {
        const auto& e = mesh.edges[i];
        if (!visibleEdge(e, cam.eye)) continue;
        for (int k = 1; k < 20; ++k) {
            glm::vec3 p = glm::mix(e.p0, e.p1, float(k) / 20.0f);
            glm::vec2 px = projectPx(cam, p, W, H);
            bool nearTowerStroke = false;
            for (const auto& s : towerSegments) nearTowerStroke |= test::distanceToSegment(px, s.first, s.second) < 4.0f;
            if (nearTowerStroke) continue;
            if (occludedBy(cam.eye, p, lo, hi)) {
                ++occluded;
                EXPECT_FALSE(isMagenta(img, px)) << "edge point behind the tower drawn: " << city::edgeClassName(e.cls);
            } else {
                ++shown;
                EXPECT_TRUE(isMagenta(img, px)) << "unoccluded edge point missing: " << city::edgeClassName(e.cls);
            }
        }
    }
    EXPECT_GE(occluded, 5);  // the tower really hides part of the box's edges
    EXPECT_GE(shown, 20);
}

TEST_F(Edges, StrokeWidthMatchesTheRequestedPixels) {
    city::CityMesh mesh = boxMesh();
    render::Camera cam = boxCamera();
    // The south roof outline: roof on one side, south wall on the other.
    const city::MeshEdge* edge = nullptr;
    for (const auto& e : mesh.edges)
        if (e.cls == city::EdgeClass::RoofOutline && e.p0.y < -9.0f && e.p1.y < -9.0f) edge = &e;
    ASSERT_NE(edge, nullptr);
    glm::vec2 a = projectPx(cam, edge->p0, W, H), b = projectPx(cam, edge->p1, W, H);
    glm::vec2 dir = glm::normalize(b - a), perp(-dir.y, dir.x);
    for (float width : {2.0f, 4.0f, 7.0f}) {
        auto img = test::renderMesh(mesh, cam, test::exactEdgeStyle(width, "width"), W, H);
        for (float t : {0.35f, 0.5f, 0.65f}) {
            float measured = test::runLength(img, glm::mix(a, b, t), perp);
            EXPECT_NEAR(measured, width, 1.0f) << "requested " << width << " px at t=" << t;
        }
    }
}

TEST_F(Edges, OvershootExtendsPastTheCornerByTheLengthParameter) {
    city::CityMesh mesh = boxMesh();
    render::Camera cam = boxCamera();
    // The south-east vertical corner: its bottom end overshoots onto the empty background.
    glm::vec3 bottom(10, -10, 0), top(10, -10, 16);
    glm::vec2 pb = projectPx(cam, bottom, W, H), pt = projectPx(cam, top, W, H);
    glm::vec2 down = glm::normalize(pb - pt);
    for (float over : {4.0f, 9.0f}) {
        render::Style s = test::exactEdgeStyle(3.0f, "over");
        s.edges.overshoot = {over, 0.0f};
        auto img = test::renderMesh(mesh, cam, s, W, H);
        float beyond = 0.0f;
        while (beyond < 40.0f && isMagenta(img, pb + down * (beyond + 0.125f))) beyond += 0.125f;
        EXPECT_NEAR(beyond, over, 1.0f) << "overshoot " << over;
    }
    // A negative length parameter stops the stroke short of the corner.
    render::Style s = test::exactEdgeStyle(3.0f, "short");
    s.edges.overshoot = {-6.0f, 0.0f};
    auto img = test::renderMesh(mesh, cam, s, W, H);
    EXPECT_FALSE(isMagenta(img, pb - down * 3.0f));
    EXPECT_TRUE(isMagenta(img, pb - down * 9.0f));
}

// One long horizontal edge in front of the camera.
city::CityMesh lineMesh(const std::vector<float>& heights) {
    city::CityMesh m;
    for (size_t i = 0; i < heights.size(); ++i)
        m.edges.push_back({{-100, 0, heights[i]}, {100, 0, heights[i]}, {0, -1, 0}, {0, 0, 1},
                           city::EdgeClass::RoofOutline, 1.0f, uint32_t(i)});
    return m;
}

render::Camera frontCamera(glm::vec3 eye = {0, -150, 0}) {
    render::Camera cam;
    cam.eye = eye;
    cam.target = eye + glm::vec3(0, 150, 0);
    cam.fovYDeg = 40.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 1000.0f;
    return cam;
}

TEST_F(Edges, StartMiddleAndEndTexturesLandInPlaceAndTheMiddleRepeats) {
    const uint32_t w = 600, h = 200;
    render::Style s = test::exactEdgeStyle(6.0f, "segments");
    for (auto& k : s.edges.classes) k.color = glm::vec3(1.0f);  // the textures' own colours
    s.edges.capLengthPx = 20.0f;
    s.edges.periodPx = 40.0f;
    render::StrokeImage middle = render::solidStroke(0, 255, 0);
    for (uint32_t y = 0; y < middle.height; ++y)  // a gap over the first quarter of each period
        for (uint32_t x = 0; x < middle.width / 4; ++x) middle.at(x, y)[3] = 0;
    test::useStrokeFiles(s.edges, render::solidStroke(255, 0, 0), middle, render::solidStroke(0, 0, 255), "seg");
    render::Camera cam = frontCamera();
    auto img = test::renderMesh(lineMesh({0.0f}), cam, s, w, h);
    glm::vec2 a = projectPx(cam, {-100, 0, 0}, w, h), b = projectPx(cam, {100, 0, 0}, w, h);
    ASSERT_LT(a.x, b.x);
    const uint32_t row = uint32_t(a.y);
    auto kind = [&](uint32_t x) {
        const float* p = img.at(x, row);
        if (p[0] > 0.9f && p[1] < 0.1f && p[2] < 0.1f) return 'R';
        if (p[1] > 0.9f && p[0] < 0.1f && p[2] < 0.1f) return 'G';
        if (p[2] > 0.9f && p[0] < 0.1f && p[1] < 0.1f) return 'B';
        return '.';
    };
    std::string line;
    for (uint32_t x = 0; x < w; ++x) line += kind(x);
    size_t first = line.find_first_not_of('.'), last = line.find_last_not_of('.');
    ASSERT_NE(first, std::string::npos);
    // The stroke spans the projected edge (no overshoot), red start cap first, blue end cap last.
    EXPECT_NEAR(double(first), a.x, 1.5);
    EXPECT_NEAR(double(last), b.x, 1.5);
    std::string strokeText = line.substr(first, last - first + 1);
    EXPECT_EQ(strokeText.substr(2, 16), std::string(16, 'R')) << strokeText;
    EXPECT_EQ(strokeText.substr(strokeText.size() - 18, 16), std::string(16, 'B')) << strokeText;
    // Green runs start every 40 px (the gap is the first 10 px of each period).
    std::vector<size_t> starts;
    for (size_t i = 1; i < strokeText.size(); ++i)
        if (strokeText[i] == 'G' && strokeText[i - 1] != 'G') starts.push_back(i);
    ASSERT_GE(starts.size(), 4u) << strokeText;
    for (size_t i = 1; i + 1 < starts.size(); ++i) EXPECT_NEAR(double(starts[i] - starts[i - 1]), 40.0, 1.0) << strokeText;
    EXPECT_NEAR(double(starts[0]), 20.0 + 10.0, 1.5) << strokeText;  // after the cap and the first gap
}

// Fitted screen angle (degrees) of the stroke nearest row `y0`.
float strokeAngle(const image::ImageRGBA& img, float y0, float halfBand) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
    for (uint32_t x = 0; x < img.width; ++x) {
        double sum = 0, cnt = 0;
        for (int y = int(y0 - halfBand); y <= int(y0 + halfBand); ++y) {
            if (y < 0 || y >= int(img.height)) continue;
            if (isMagenta(img, {float(x) + 0.5f, float(y) + 0.5f})) { sum += y; ++cnt; }
        }
        if (cnt == 0) continue;
        double yc = sum / cnt;
        sx += x; sy += yc; sxx += double(x) * x; sxy += x * yc; ++n;
    }
    if (n < 10) return 1000.0f;
    double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return float(std::atan(slope) * 180.0 / 3.14159265358979);
}

render::Style jitteredLineStyle(uint32_t seed) {
    render::Style s = test::exactEdgeStyle(3.0f, "jitter");
    s.edges.tiltDeg = {0.0f, 8.0f};
    s.edges.overshoot = {0.0f, 10.0f};
    s.edges.seed = seed;
    return s;
}

TEST_F(Edges, JitterIsStableAcrossCameraMovesAndFollowsTheSeed) {
    const uint32_t w = 600, h = 400;
    const std::vector<float> heights = {-30.0f, -10.0f, 10.0f, 30.0f};
    city::CityMesh mesh = lineMesh(heights);
    render::Camera camA = frontCamera({0, -150, 0});
    render::Camera camB = frontCamera({0.6f, -150.0f, 0.4f});  // a small move between two frames
    auto imgA = test::renderMesh(mesh, camA, jitteredLineStyle(1), w, h);
    auto imgB = test::renderMesh(mesh, camB, jitteredLineStyle(1), w, h);
    auto imgC = test::renderMesh(mesh, camA, jitteredLineStyle(2), w, h);
    float maxSeedChange = 0.0f;
    for (float z : heights) {
        float yA = projectPx(camA, {0, 0, z}, w, h).y, yB = projectPx(camB, {0, 0, z}, w, h).y;
        float angA = strokeAngle(imgA, yA, 30.0f), angB = strokeAngle(imgB, yB, 30.0f);
        float angC = strokeAngle(imgC, yA, 30.0f);
        ASSERT_LT(std::abs(angA), 45.0f) << "no stroke found near row " << yA;
        EXPECT_NEAR(angA, angB, 0.3f) << "tilt of the edge at z=" << z << " changed with a small camera move";
        maxSeedChange = std::max(maxSeedChange, std::abs(angA - angC));
    }
    EXPECT_GT(maxSeedChange, 1.0f) << "a different seed should tilt the strokes differently";
}

TEST_F(Edges, SameSeedSameImageOtherSeedOtherImage) {
    city::GeneratorConfig cfg;
    cfg.buildings = 300;
    cfg.seed = 4;
    city::City c = city::generateCity(cfg);
    city::CityMesh mesh = city::meshCity(c);
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(c), 4.0f / 3.0f);
    render::Style s = test::testStyle();
    s.edges = render::loadStyle("panorama").edges;  // the shipped jittered ink strokes
    ASSERT_TRUE(s.edges.enabled);
    auto a = test::renderMesh(mesh, cam, s, 200, 150);
    auto b = test::renderMesh(mesh, cam, s, 200, 150);
    EXPECT_EQ(a.pixels, b.pixels);
    s.edges.seed += 1;
    auto d = test::renderMesh(mesh, cam, s, 200, 150);
    size_t differing = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != d.pixels[i];
    EXPECT_GT(differing, 100u);
}

TEST(EdgeBuffer, SeedsDependOnlyOnBuildingAndIndex) {
    city::CityMesh one = boxMesh();
    city::CityMesh two;
    city::meshBuilding(test::boxBuilding({55, 55}, {10, 10}, 5.0f), 0, two);  // another building first ...
    auto box = boxMesh();
    for (auto e : box.edges) { e.building = 1; two.edges.push_back(e); }
    auto p1 = render::packEdges(one), p2 = render::packEdges(two);
    ASSERT_EQ(p2.size(), p1.size() + 12);
    // Building 0 of `one` and building 1 of `two` get different seeds; the
    // seeds of a building don't depend on its neighbours' edge counts.
    EXPECT_EQ(p1[0].seed, render::edgeSeed(0, 0));
    EXPECT_EQ(p2[12].seed, render::edgeSeed(1, 0));
    EXPECT_NE(render::edgeSeed(0, 0), render::edgeSeed(1, 0));
    EXPECT_NE(render::edgeSeed(0, 0), render::edgeSeed(0, 1));
    EXPECT_EQ(p1[3].classFlags & EDGE_CLASS_MASK, uint32_t(one.edges[3].cls));
}

}  // namespace

namespace {

TEST_F(Edges, PreExpandedBaselineDrawsTheSameImage) {
    city::GeneratorConfig cfg;
    cfg.buildings = 200;
    cfg.seed = 9;
    city::City c = city::generateCity(cfg);
    city::CityMesh mesh = city::meshCity(c);
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, mesh, true);
    render::OffscreenTarget target(ctx, 160, 120, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(c), 4.0f / 3.0f);
    render::Style s = render::loadStyle("pencil");
    renderer.renderOffscreen(target, scene, cam, s);
    auto pulled = target.read();
    baselines::install("expanded", renderer);
    render::FrameStats st = renderer.renderOffscreen(target, scene, cam, s);
    auto expanded = target.read();
    EXPECT_EQ(st.edgesSubmitted, scene.directEdgeCount());
    EXPECT_LT(scene.directEdgeCount(), mesh.edges.size());  // the generalized prisms come last
    EXPECT_EQ(pulled.pixels, expanded.pixels);
}

}  // namespace

namespace {

TEST_F(Edges, WorldUnitWidthsFollowTheDistance) {
    const uint32_t w = 600, h = 200;
    render::Camera cam = frontCamera();  // 150 m from the edge
    for (float metres : {1.0f, 2.0f}) {
        render::Style s = test::exactEdgeStyle(metres, "world");
        s.edges.worldUnits = true;
        auto img = test::renderMesh(lineMesh({0.0f}), cam, s, w, h);
        const float f = 0.5f * float(h) / std::tan(0.5f * cam.fovYDeg * 3.14159265f / 180.0f);
        const float expectPx = metres * f / 150.0f;
        glm::vec2 mid = projectPx(cam, {0, 0, 0}, w, h);
        EXPECT_NEAR(test::runLength(img, mid, {0, 1}), expectPx, 1.0f) << metres << " m";
    }
}

TEST_F(Edges, EdgesSeenEndOnBecomeDotsNotSliversOrBlowUps) {
    const uint32_t w = 200, h = 200;
    city::CityMesh m;
    m.edges.push_back({{0, 0, 0}, {0, 0, 10}, {1, 0, 0}, {0, 1, 0}, city::EdgeClass::VerticalCorner, 1.0f, 0});
    for (bool ortho : {false, true}) {
        render::Camera cam;
        cam.eye = {0.0f, 0.0f, 60.0f};  // straight down the edge
        cam.target = {0, 0, 0};
        cam.up = {0, 1, 0};
        cam.orthographic = ortho;
        cam.orthoHeight = 40.0f;
        cam.nearPlane = 1.0f;
        cam.farPlane = 200.0f;
        render::Style s = test::exactEdgeStyle(5.0f, "endon");
        auto img = test::renderMesh(m, cam, s, w, h);
        int covered = 0;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) covered += isMagenta(img, {x + 0.5f, y + 0.5f});
        EXPECT_GE(covered, 9) << (ortho ? "orthographic" : "perspective") << ": the edge vanished";
        EXPECT_LE(covered, 64) << (ortho ? "orthographic" : "perspective") << ": the quad exploded";
        EXPECT_TRUE(isMagenta(img, {100.0f, 100.0f}));
    }
}

}  // namespace
