// Ground shadows on lavapipe (validation on), measured on the image against
// the CPU's shadow geometry: a box's shadow is the CPU polygon (IoU) for
// world and camera-relative lights, never darkens a face, darkens overlaps once; hatching has the style's spacing and
// angle, lies only inside the shadow and stays on the ground as the camera
// pans; soft penumbras widen with the distance from the building; and
// culling keeps shadows whose casters are out of view.
#include "shadow_test_util.hpp"

#include <glm/trigonometric.hpp>

using namespace vedute;

namespace {

using namespace test;

constexpr double kPi = 3.14159265358979323846;

class Shadows : public test::GpuTest {};

// How well one box's shadow on the image matches the CPU polygon for the
// style's light as this camera sees it: the IoU of the shadowed ground
// pixels (the roof hides the footprint), and how many pixels the CPU expects.
struct Agreement {
    double iou = 0.0;
    size_t expected = 0;
};
Agreement boxShadowAgreement(const city::Building& box, const render::Style& style, const render::Camera& cam,
                             uint32_t W, uint32_t H) {
    const Frame f = render1(boxesOnGround({box}), cam, style, W, H);
    const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(style.light, cam));
    const std::vector<glm::vec2> shadow = boxShadow(box, off);
    glm::vec3 lit(-1.0f);  // a corner well away from the shadow: lit ground
    for (glm::ivec2 c : {glm::ivec2(2, 2), glm::ivec2(W - 3, 2), glm::ivec2(2, H - 3), glm::ivec2(W - 3, H - 3)})
        if (polygonDistance(shadow, groundAt(cam, W, H, float(c.x), float(c.y))) > 3.0f) lit = rgb(f.img, c.x, c.y);
    EXPECT_GE(lit.r, 0.0f) << "a corner of the view is lit";
    const glm::vec3 dark = lit * (1.0f - style.shadows.opacity);
    size_t both = 0, either = 0;
    Agreement a;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const glm::vec2 g = groundAt(cam, W, H, float(x), float(y));
            const bool want = polygonDistance(shadow, g) < 0.0f && !inFootprint(box, g);
            const bool got = difference(rgb(f.img, int(x), int(y)), dark) < 0.01f;
            both += want && got;
            either += want || got;
            a.expected += want;
        }
    a.iou = either ? double(both) / double(either) : 0.0;
    return a;
}

TEST_F(Shadows, ABoxShadowMatchesTheCpuPolygon) {
    const uint32_t W = 240, H = 200;
    const city::Building box = test::boxBuilding({0, 0}, {20, 14}, 16.0f);
    const render::Style style = shadowStyle(render::ShadowType::Hard, 225.0f, 40.0f);  // light from the south-west
    const render::Camera cam = topCamera({8, 8}, H, 0.4f);
    const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(style.light, cam));
    ASSERT_GT(off.x, 0.5f);  // toward the north-east
    ASSERT_GT(off.y, 0.5f);
    const Agreement a = boxShadowAgreement(box, style, cam, W, H);
    ASSERT_GT(a.expected, 1000u) << "the shadow is in view";
    EXPECT_GE(a.iou, 0.95);
}

TEST_F(Shadows, FollowTheLightWorldAndCameraRelative) {
    const uint32_t W = 240, H = 240;
    const city::Building box = test::boxBuilding({0, 0}, {12, 12}, 14.0f);
    render::Camera cam = topCamera({0, 0}, H, 0.4f);
    for (float azimuth : {60.0f, 160.0f, 300.0f}) {  // world: three directions, three elevations
        render::Style style = shadowStyle(render::ShadowType::Hard, azimuth, 30.0f + azimuth / 10.0f);
        const Agreement a = boxShadowAgreement(box, style, cam, W, H);
        EXPECT_GT(a.expected, 500u) << azimuth;
        EXPECT_GE(a.iou, 0.95) << "world azimuth " << azimuth;
    }
    // Camera-relative: the same style, the view turned; the shadow turns with it.
    render::Style style = shadowStyle(render::ShadowType::Hard, 300.0f, 40.0f);
    style.light.space = render::LightSpace::Camera;
    glm::vec2 first(0.0f);
    for (glm::vec3 up : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0)}) {
        cam.up = up;
        const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(style.light, cam));
        if (up.y > 0.0f) first = off;
        else EXPECT_LT(glm::dot(first, off), 0.1f * glm::dot(first, first)) << "the offset turned with the view";
        const Agreement a = boxShadowAgreement(box, style, cam, W, H);
        EXPECT_GE(a.iou, 0.95) << "camera-relative, up " << up.x << "," << up.y;
    }
}

TEST_F(Shadows, NeverDarkenABuildingFace) {
    // A low box inside a tall one's shadow: its walls and roof stay as they are.
    const uint32_t W = 240, H = 180;
    const city::Building tall = test::boxBuilding({0, 0}, {10, 10}, 40.0f);
    const city::Building low = test::boxBuilding({16, 16}, {8, 8}, 5.0f);
    const city::CityMesh mesh = boxesOnGround({tall, low});
    render::Camera cam;
    cam.eye = {90.0f, -30.0f, 50.0f};
    cam.target = {14.0f, 14.0f, 2.0f};
    cam.fovYDeg = 35.0f;
    cam.farPlane = 1000.0f;
    render::Style on = shadowStyle(render::ShadowType::Hard, 225.0f, 45.0f), off = on;
    off.shadows.type = render::ShadowType::None;
    const Frame a = render1(mesh, cam, on, W, H), b = render1(mesh, cam, off, W, H);
    const glm::vec3 ground = on.palette[int(render::PaletteRow::Street)][2];  // lit: dot(up, L) = sin 45
    size_t shadowed = 0, faces = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const glm::vec3 before = rgb(b.img, int(x), int(y)), after = rgb(a.img, int(x), int(y));
            const bool isGround = difference(before, ground) < 2e-3f;
            const bool sky = difference(before, on.sky) < 2e-3f;
            if (!isGround && !sky) ++faces;
            if (difference(before, after) == 0.0f) continue;
            ++shadowed;
            EXPECT_TRUE(isGround) << "pixel " << x << "," << y << " is a face, darkened by a ground shadow";
            if (!isGround) return;
        }
    EXPECT_GT(shadowed, 500u);
    EXPECT_GT(faces, 2000u);
}

TEST_F(Shadows, OverlappingShadowsDarkenOnce) {
    const uint32_t W = 240, H = 200;
    const float mpp = 0.4f;
    const city::Building a = test::boxBuilding({-10, 0}, {8, 8}, 24.0f), b = test::boxBuilding({4, 0}, {8, 8}, 24.0f);
    for (render::ShadowType type : {render::ShadowType::Hard, render::ShadowType::Soft}) {
        render::Style style = shadowStyle(type, 250.0f, 40.0f);
        const render::Camera cam = topCamera({10, 0}, H, mpp);
        const Frame f = render1(boxesOnGround({a, b}), cam, style, W, H);
        const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(style.light, cam));
        const std::vector<glm::vec2> sa = boxShadow(a, off), sb = boxShadow(b, off);
        const glm::vec3 dark = rgb(f.img, 2, 2) * (1.0f - style.shadows.opacity);
        size_t overlap = 0, single = 0;
        float darkest = 1.0f;
        for (uint32_t y = 0; y < H; ++y)
            for (uint32_t x = 0; x < W; ++x) {
                const glm::vec2 g = groundAt(cam, W, H, float(x), float(y));
                if (inFootprint(a, g) || inFootprint(b, g)) continue;
                const float da = polygonDistance(sa, g), db = polygonDistance(sb, g);
                const glm::vec3 c = rgb(f.img, int(x), int(y));
                darkest = std::min(darkest, c.g);
                if (da < -1.0f && db < -1.0f) {
                    ++overlap;
                    EXPECT_LT(difference(c, dark), 2e-3f) << "overlap at " << x << "," << y;
                } else if (da < -1.0f || db < -1.0f) {
                    ++single;
                }
            }
        EXPECT_GT(overlap, 200u) << "the two shadows overlap";
        EXPECT_GT(single, 1000u);
        EXPECT_GE(darkest, dark.g - 2e-3f) << "no ground pixel darker than one shadow";
    }
}


// Connected runs of marked pixels (4-neighbours): each one's pixels.
std::vector<std::vector<glm::ivec2>> components(const std::vector<uint8_t>& marked, int w, int h) {
    std::vector<int> label(marked.size(), -1);
    std::vector<std::vector<glm::ivec2>> out;
    for (int start = 0; start < w * h; ++start) {
        if (!marked[size_t(start)] || label[size_t(start)] >= 0) continue;
        std::vector<glm::ivec2> run, stack{{start % w, start / w}};
        label[size_t(start)] = int(out.size());
        while (!stack.empty()) {
            glm::ivec2 p = stack.back();
            stack.pop_back();
            run.push_back(p);
            for (glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)}) {
                glm::ivec2 q = p + d;
                if (q.x < 0 || q.y < 0 || q.x >= w || q.y >= h) continue;
                const size_t k = size_t(q.y) * size_t(w) + size_t(q.x);
                if (marked[k] && label[k] < 0) {
                    label[k] = int(out.size());
                    stack.push_back(q);
                }
            }
        }
        out.push_back(std::move(run));
    }
    return out;
}

// A stripe's direction: the principal axis of its pixels, in degrees
// counter-clockwise from the image's x axis with y pointing up (north), in [0, 180).
double stripeAngleDeg(const std::vector<glm::ivec2>& run, glm::dvec2& centroid) {
    centroid = glm::dvec2(0.0);
    for (glm::ivec2 p : run) centroid += glm::dvec2(p.x, -p.y);
    centroid /= double(run.size());
    double sxx = 0, syy = 0, sxy = 0;
    for (glm::ivec2 p : run) {
        glm::dvec2 d = glm::dvec2(p.x, -p.y) - centroid;
        sxx += d.x * d.x;
        syy += d.y * d.y;
        sxy += d.x * d.y;
    }
    double a = 0.5 * std::atan2(2.0 * sxy, sxx - syy) * 180.0 / kPi;
    return a < 0.0 ? a + 180.0 : a;
}

struct HatchScene {
    static constexpr uint32_t W = 320, H = 240;
    static constexpr float kMpp = 0.25f;
    city::Building box = test::boxBuilding({0, 0}, {16, 16}, 30.0f);
    city::CityMesh mesh = boxesOnGround({box});
    render::Style style = [] {
        render::Style s = shadowStyle(render::ShadowType::Hatched, 235.0f, 45.0f);  // no side on a pixel diagonal
        s.shadows.opacity = 1.0f;
        s.shadows.hatch = {30.0f, 4.0f, 1.0f, false};  // 16 px apart, 4 px wide at 0.25 m a pixel
        return s;
    }();
};

TEST_F(Shadows, HatchLinesHaveTheStylesSpacingAndAngleInsideTheShadowOnly) {
    HatchScene h;
    const render::Camera cam = topCamera({18, 18}, h.H, h.kMpp);
    const Frame f = render1(h.mesh, cam, h.style, h.W, h.H);
    const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(h.style.light, cam));
    const std::vector<glm::vec2> shadow = boxShadow(h.box, off);
    const glm::vec3 lit = rgb(f.img, int(h.W) - 3, int(h.H) - 3);  // south-east: lit ground
    std::vector<uint8_t> line(size_t(h.W) * h.H, 0);
    size_t outside = 0, inside = 0;
    for (uint32_t y = 0; y < h.H; ++y)
        for (uint32_t x = 0; x < h.W; ++x) {
            const glm::vec2 g = groundAt(cam, h.W, h.H, float(x), float(y));
            if (inFootprint(h.box, g)) continue;  // the roof
            const glm::vec3 c = rgb(f.img, int(x), int(y));
            const bool dark = difference(c, lit) > 0.5f * difference(lit, glm::vec3(0.0f));  // over half covered
            const bool any = difference(c, lit) > 0.0f;
            const float d = polygonDistance(shadow, g);
            if (any && d > 0.75f * h.kMpp) ++outside;  // beyond the shadow (and its anti-aliased pixel)
            if (d < -2.0f * h.kMpp) {
                inside += 1;
                line[size_t(y) * h.W + x] = dark;
            }
        }
    EXPECT_EQ(outside, 0u) << "hatching outside the shadow";
    ASSERT_GT(inside, 5000u);
    std::vector<double> angles, across;
    const double normal = (30.0 + 90.0) * kPi / 180.0;
    for (const auto& run : components(line, int(h.W), int(h.H))) {
        if (run.size() < 150) continue;  // a stripe, not a clipped corner
        glm::dvec2 c;
        angles.push_back(stripeAngleDeg(run, c));
        across.push_back(c.x * std::cos(normal) + c.y * std::sin(normal));
    }
    ASSERT_GE(angles.size(), 4u) << "several stripes in the shadow";
    std::sort(angles.begin(), angles.end());
    EXPECT_NEAR(angles[angles.size() / 2], 30.0, 2.0) << "the lines' angle";
    // Neighbouring lines lie one spacing apart (16 px), across the lines; a
    // line the roof cuts in two is one line (its pieces lie within a few px).
    const double spacingPx = h.style.shadows.hatch.spacing / h.kMpp;
    std::sort(across.begin(), across.end());
    std::vector<double> lineAt;
    for (double a : across)
        if (lineAt.empty() || a - lineAt.back() > 0.25 * spacingPx) lineAt.push_back(a);
    ASSERT_GE(lineAt.size(), 4u);
    std::vector<double> gaps;
    for (size_t i = 1; i < lineAt.size(); ++i) gaps.push_back(lineAt[i] - lineAt[i - 1]);
    std::sort(gaps.begin(), gaps.end());
    EXPECT_NEAR(gaps.front(), spacingPx, 1.0);
    EXPECT_NEAR(gaps[gaps.size() / 2], spacingPx, 1.0);
    EXPECT_NEAR(gaps.back(), spacingPx, 1.0) << "no line missing";
}

TEST_F(Shadows, HatchingStaysOnTheGroundWhenTheCameraPans) {
    HatchScene h;
    const int shift = 13;  // pixels; not a multiple of the 16-pixel spacing
    const render::Camera a = topCamera({18, 18}, h.H, h.kMpp);
    const render::Camera b = topCamera({18.0f + float(shift) * h.kMpp, 18}, h.H, h.kMpp);
    const Frame fa = render1(h.mesh, a, h.style, h.W, h.H), fb = render1(h.mesh, b, h.style, h.W, h.H);
    size_t compared = 0, differing = 0, screenAnchored = 0;
    for (uint32_t y = 0; y < h.H; ++y)
        for (uint32_t x = uint32_t(shift); x < h.W; ++x) {
            // The camera moved east: the ground at pixel x of a is at pixel x - shift of b.
            const glm::vec3 ca = rgb(fa.img, int(x), int(y));
            differing += difference(ca, rgb(fb.img, int(x) - shift, int(y))) > 0.02f;
            screenAnchored += difference(ca, rgb(fb.img, int(x), int(y))) > 0.02f;
            ++compared;
        }
    EXPECT_LT(double(differing), 0.002 * double(compared)) << "the hatching moved on the ground";
    EXPECT_GT(double(screenAnchored), 0.02 * double(compared)) << "the pan moves the picture (the test can fail)";
}

// Width of the penumbra beside the shadow's straight side y = side (metres,
// the side runs east), measured down column x: from the side outward, how far
// the ground stays darker than lit.
float penumbraAt(const Frame& f, const render::Camera& cam, uint32_t w, uint32_t h, uint32_t x, float side, float mpp) {
    const glm::vec3 lit = rgb(f.img, int(x), 1);  // the north edge: lit
    float last = side;
    for (uint32_t y = 0; y < h; ++y) {
        const glm::vec2 g = groundAt(cam, w, h, float(x), float(y));
        if (g.y > side && difference(rgb(f.img, int(x), int(y)), lit) > 0.004f) last = std::max(last, g.y + 0.5f * mpp);
    }
    return last - side;
}

TEST_F(Shadows, SoftPenumbraWidensWithDistanceFromTheBuilding) {
    const uint32_t W = 320, H = 240;
    const float mpp = 0.25f;
    const city::Building box = test::boxBuilding({0, 0}, {10, 10}, 60.0f);
    render::Style style = shadowStyle(render::ShadowType::Soft, 270.0f, 45.0f);  // from the west: shadow runs east
    style.shadows.softnessDeg = 8.0f;
    const render::Camera cam = topCamera({36, 10}, H, mpp);
    const Frame f = render1(boxesOnGround({box}), cam, style, W, H);
    const float k = render::shadowPenumbraPerMetre(style.shadows, render::lightDirection(style.light, cam));
    auto column = [&](float worldX) {
        return uint32_t(std::lround((worldX - (cam.eye.x - 0.5f * float(W) * mpp)) / mpp - 0.5f));
    };
    // The north side of the shadow is y = 5; 8 m and 40 m east of the east wall (x = 5).
    const float nearW = penumbraAt(f, cam, W, H, column(13.0f), 5.0f, mpp);
    const float farW = penumbraAt(f, cam, W, H, column(45.0f), 5.0f, mpp);
    EXPECT_GT(nearW, 2.0f * mpp) << "a penumbra near the building";
    EXPECT_GT(farW, 3.0f * nearW) << "wider far from the building";
    // The model: k x the height of the casting point (= the distance from the wall at 45 degrees).
        EXPECT_NEAR(farW, k * 40.0f, 0.3f * k * 40.0f);
    EXPECT_NEAR(nearW, k * 8.0f, 0.3f * k * 8.0f + mpp);
}

}  // namespace
