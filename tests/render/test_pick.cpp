// Picking (render/pick_pass.hpp) headless, lavapipe with validation: the
// object the pick pass reads back at a pixel is the one a CPU ray through
// the pixel's centre meets first (exact triangles, front faces, as the tone
// pass draws them), with GPU culling and occlusion and without; the ground
// gives nothing; the selection's highlight changes only that object's
// pixels (and, with strokes, its strokes' width around them), and nothing
// when nothing is selected.
#include "small_city.hpp"
#include "test_support.hpp"

#include "render/offscreen_target.hpp"
#include "render/pick_pass.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/scene_ray.hpp"
#include "render/style_file.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <cmath>
#include <limits>
#include <optional>

using namespace vedute;

namespace {

struct Scene : test::SmallCity {
    std::vector<render::Box> boxes;  // by object (all of mesh.buildings)
    Scene(uint32_t buildings, uint32_t seed) : SmallCity(buildings, seed) {
        for (const city::BuildingRange& b : mesh.buildings) {
            render::Box box{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
            for (uint32_t i = b.firstIndex; i < b.firstIndex + b.indexCount; ++i) {
                box.min = glm::min(box.min, mesh.vertices[mesh.indices[i]].pos);
                box.max = glm::max(box.max, mesh.vertices[mesh.indices[i]].pos);
            }
            boxes.push_back(box);
        }
    }
};

// The city the helpers below pick in: the small one, or a big one while a
// test sets `bigScene`.
Scene* bigScene = nullptr;
Scene& scene() {
    if (bigScene) return *bigScene;
    static Scene s(150, 5);
    return s;
}

constexpr uint32_t kW = 320, kH = 200;

// The ray through a pixel position (pixels from the top left) of the camera.
render::Ray rayThrough(const render::Camera& cam, glm::dvec2 px) {
    const glm::dmat4 inv = glm::inverse(glm::dmat4(cam.viewProjection(float(kW) / float(kH))));
    const glm::dvec2 ndc = px / glm::dvec2(kW, kH) * 2.0 - 1.0;
    const glm::dvec4 a = inv * glm::dvec4(ndc, 1.0, 1.0), b = inv * glm::dvec4(ndc, 0.5, 1.0);  // reversed Z: 1 near
    render::Ray r;
    r.origin = glm::dvec3(a) / a.w;
    r.dir = glm::normalize(glm::dvec3(b) / b.w - r.origin);
    return r;
}

// Moeller-Trumbore, front faces only (counter-clockwise seen from the ray's origin).
std::optional<double> hitFront(const render::Ray& r, glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2) {
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    if (glm::dot(glm::cross(e1, e2), r.dir) >= 0.0) return std::nullopt;  // back-facing or edge-on
    const glm::dvec3 pv = glm::cross(r.dir, e2);
    const double det = glm::dot(e1, pv), inv = 1.0 / det;
    const glm::dvec3 tv = r.origin - p0;
    const double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(r.dir, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return std::nullopt;
    const double t = glm::dot(e2, qv) * inv;
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

void nearestIn(const render::Ray& r, uint32_t first, uint32_t count, double& best, bool& found) {
    const city::CityMesh& m = scene().mesh;
    for (uint32_t i = first; i + 2 < first + count; i += 3) {
        const auto t = hitFront(r, m.vertices[m.indices[i]].pos, m.vertices[m.indices[i + 1]].pos,
                                m.vertices[m.indices[i + 2]].pos);
        if (t && *t < best) {
            best = *t;
            found = true;
        }
    }
}

// The CPU's answer: the object whose face the ray meets first; nullopt for
// the ground or nothing. Generalized stand-ins are not drawn (generalization off).
struct CpuHit {
    std::optional<uint32_t> object;
    std::optional<double> t;  // along the ray to the face met first (building or ground); nullopt: sky
};
CpuHit cpuPick(const render::Ray& r) {
    const Scene& s = scene();
    double best = std::numeric_limits<double>::max();
    bool ground = false;
    nearestIn(r, s.mesh.groundFirstIndex, s.mesh.groundIndexCount, best, ground);
    CpuHit hit;
    for (uint32_t o = 0; o < s.mesh.buildings.size(); ++o) {
        const city::BuildingRange& b = s.mesh.buildings[o];
        if (b.generalized || b.indexCount == 0) continue;
        const auto tb = render::hitBox(r, s.boxes[o]);
        if (!tb || *tb >= best) continue;
        bool found = false;
        nearestIn(r, b.firstIndex, b.indexCount, best, found);
        if (found) hit.object = o;
    }
    if (best < std::numeric_limits<double>::max()) hit.t = best;
    return hit;
}

// The same answer at the pixel's centre and a quarter pixel around it: far
// from any face's border, where float rounding cannot decide.
std::optional<CpuHit> cpuPickClear(const render::Camera& cam, glm::uvec2 p) {
    const glm::dvec2 c = glm::dvec2(p) + 0.5;
    const CpuHit h = cpuPick(rayThrough(cam, c));
    for (glm::dvec2 d : {glm::dvec2(0.25, 0.25), glm::dvec2(-0.25, 0.25), glm::dvec2(0.25, -0.25), glm::dvec2(-0.25, -0.25)})
        if (cpuPick(rayThrough(cam, c + d)).object != h.object) return std::nullopt;
    return h;
}

render::Style plainStyle(const char* name) {
    render::Style s = render::loadStyle(name);
    s.edges.lod.generalizeDistance = 0.0f;  // every building drawn as itself (the CPU casts against buildings)
    s.heightScale = {};
    return s;
}

struct Stage {
    render::OffscreenTarget target{test::gpu(), kW, kH, VK_SAMPLE_COUNT_1_BIT};
    render::Renderer renderer{test::gpu(), target.formats()};
    render::Picker picker{renderer};
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOf(scene().city),
                                              float(kW) / float(kH));
    std::optional<render::PickHit> pick(glm::uvec2 p, const render::Style& style) {
        picker.pick(p);
        renderer.renderOffscreen(target, scene().buffers, cam, style);
        return picker.take();
    }
    std::vector<float> render(const render::Style& style) {
        renderer.renderOffscreen(target, scene().buffers, cam, style);
        return target.read().pixels;
    }
};

class Pick : public test::GpuTest, public ::testing::WithParamInterface<bool> {};

TEST_P(Pick, TheObjectAtAPixelIsTheOneTheCpuRayMeetsFirst) {
    Stage st;
    st.renderer.settings().culling = GetParam();  // GPU-driven with occlusion, or every object directly
    const render::Style style = plainStyle("panorama");
    int buildings = 0, ground = 0;
    for (uint32_t y = 5; y < kH; y += 19)
        for (uint32_t x = 7; x < kW; x += 23) {
            const auto cpu = cpuPickClear(st.cam, {x, y});
            if (!cpu) continue;
            const auto hit = st.pick({x, y}, style);
            ASSERT_TRUE(hit.has_value()) << "the frame answered";
            EXPECT_EQ(hit->pixel, glm::uvec2(x, y));
            EXPECT_GT(hit->gpuMs, 0.0) << "the pass ran, timed";
            EXPECT_EQ(hit->object, cpu->object) << "at " << x << "," << y;
            (cpu->object ? buildings : ground) += 1;
        }
    EXPECT_GE(buildings, 20) << "the lattice meets buildings";
    EXPECT_GE(ground, 5) << "and the ground between them (nothing picked there)";
}

INSTANTIATE_TEST_SUITE_P(Culling, Pick, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "GpuDriven" : "Direct"; });

// The hit's point (the pass's depth read back, unprojected) is where the
// CPU ray through the pixel's centre meets the visible face, building or
// ground, within pointTolerance. Nothing drawn at a pixel: no point.
class PickPoint : public test::GpuTest {};

// How far the picked point may be from the CPU's: 1e-5 of the distance
// (float depth and matrices) and a millimetre.
double pointTolerance(double distance) { return 1e-5 * distance + 1e-3; }

TEST_F(PickPoint, IsWhereTheRayMeetsTheVisibleFace) {
    Stage st;
    const render::Style style = plainStyle("panorama");
    int faces = 0, sky = 0;
    double worst = 0.0;
    for (uint32_t y = 3; y < kH; y += 17)
        for (uint32_t x = 5; x < kW; x += 21) {
            const auto cpu = cpuPickClear(st.cam, {x, y});
            if (!cpu) continue;
            const auto hit = st.pick({x, y}, style);
            ASSERT_TRUE(hit.has_value());
            const render::Ray r = rayThrough(st.cam, glm::dvec2(x, y) + 0.5);
            if (!cpu->t) {
                EXPECT_FALSE(hit->point.has_value()) << "sky at " << x << "," << y;
                ++sky;
                continue;
            }
            ASSERT_TRUE(hit->point.has_value()) << "a face at " << x << "," << y;
            const glm::dvec3 want = r.at(*cpu->t);
            const double err = glm::length(*hit->point - want);
            EXPECT_LE(err, pointTolerance(*cpu->t)) << "at " << x << "," << y << ", " << *cpu->t << " m away";
            worst = std::max(worst, err / *cpu->t);
            ++faces;
        }
    EXPECT_GE(faces, 40);
    std::printf("picked points: %d faces, worst error %.2g of the distance; %d sky pixels\n", faces, worst, sky);
}

// The same on a big generated city, when asked: VEDUTE_PICK_CITY=N
// buildings (a million take minutes to generate and draw on lavapipe, so
// the suite skips it), seen from street level with GPU-driven culling and
// occlusion: every clear pixel of a lattice picks the object the CPU ray
// meets first, at the point where it meets it.
TEST_F(PickPoint, OnABigCityWhenAsked) {
    const char* n = std::getenv("VEDUTE_PICK_CITY");
    if (!n) GTEST_SKIP() << "set VEDUTE_PICK_CITY=1000000 to pick in the million-building city";
    Scene big(uint32_t(std::stoul(n)), 1);
    bigScene = &big;
    struct Reset {
        ~Reset() { bigScene = nullptr; }
    } reset;
    Stage st;
    st.renderer.settings().culling = true;
    st.cam = render::presetCamera(render::CameraPreset::Street, render::framingOf(big.city), float(kW) / float(kH));
    const render::Style style = plainStyle("panorama");
    int buildings = 0, checked = 0;
    double worstMs = 0.0, worstMm = 0.0;
    for (uint32_t y = 4; y < kH; y += 24)
        for (uint32_t x = 6; x < kW; x += 32) {
            const auto cpu = cpuPickClear(st.cam, {x, y});
            if (!cpu) continue;
            const auto hit = st.pick({x, y}, style);
            ASSERT_TRUE(hit.has_value());
            EXPECT_EQ(hit->object, cpu->object) << "at " << x << "," << y;
            ASSERT_EQ(hit->point.has_value(), cpu->t.has_value()) << "at " << x << "," << y;
            if (cpu->t) {
                const glm::dvec3 want = rayThrough(st.cam, glm::dvec2(x, y) + 0.5).at(*cpu->t);
                const double err = glm::length(*hit->point - want);
                // Looser than in the small city, probably as the pass's stretched projection puts
                // the big city's long triangles (streets a kilometre long) far outside
                // its 1 x 1 viewport, and lavapipe clips and interpolates their depth in
                // float (measured: up to 2.2 mm, 5 to 30 m away).
                EXPECT_LE(err, 1e-4 * *cpu->t + 3e-3) << "at " << x << "," << y << ", " << *cpu->t << " m away";
                worstMm = std::max(worstMm, err * 1000.0);
            }
            buildings += cpu->object.has_value();
            ++checked;
            worstMs = std::max(worstMs, hit->gpuMs);
        }
    EXPECT_GE(buildings, 10);
    std::printf("%s buildings: %d pixels checked (%d on buildings), points within %.2f mm, pick pass at most %.1f ms GPU\n",
                n, checked, buildings, worstMm, worstMs);
}

class Highlight : public test::GpuTest {};

TEST_F(Highlight, FramesWithoutARequestAnswerNothingAndOutsideIsNothing) {
    Stage st;
    const render::Style style = plainStyle("panorama");
    st.render(style);
    EXPECT_FALSE(st.picker.take().has_value());
    const auto outside = st.pick({kW, 0}, style);
    ASSERT_TRUE(outside.has_value());
    EXPECT_FALSE(outside->object.has_value());
}

// The selected object's pixels (CPU: the centre ray meets it), grown by
// `grow` pixels; the changed pixels must lie inside, and cover the mask.
void expectHighlightOnly(const char* styleName, bool strokes) {
    Stage st;
    render::Style style = plainStyle(styleName);
    style.edges.enabled = strokes;
    style.edges.hiddenEnabled = false;  // hidden strokes would show the object where it is hidden
    ASSERT_FALSE(style.edges.worldUnits) << "widths in pixels";
    style.edges.relativeLength = false;  // overshoot in pixels, bounded: the grown mask below
    style.edges.overshoot = {2.0f, 1.0f};
    // The object at the image's centre.
    const auto centre = cpuPickClear(st.cam, {kW / 2, kH / 2});
    ASSERT_TRUE(centre && centre->object) << "a building at the centre";
    const uint32_t object = *centre->object;
    std::vector<uint8_t> mask(kW * kH);
    size_t maskCount = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            mask[y * kW + x] = cpuPick(rayThrough(st.cam, glm::dvec2(x, y) + 0.5)).object == object;
            maskCount += mask[y * kW + x];
        }
    ASSERT_GT(maskCount, 50u);
    const std::vector<float> before = st.render(style);
    st.picker.select(object);
    const std::vector<float> after = st.render(style);
    // Strokes: half the widest stroke (drawn 1.75 times as wide), the longest overshoot, a pixel of rounding.
    float widest = 0.0f;
    for (const auto& c : style.edges.classes) widest = std::max(widest, c.width);
    const int grow = strokes ? int(std::ceil(0.5f * 1.75f * widest * (1.0f + style.edges.widthSpread) +
                                             std::abs(style.edges.overshoot.mean) +
                                             style.edges.overshoot.spread)) + 1
                             : 1;
    size_t changedInMask = 0, changedOutside = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            const size_t i = (y * kW + x) * 4;
            if (std::equal(before.begin() + i, before.begin() + i + 4, after.begin() + i)) continue;
            if (mask[y * kW + x]) {
                ++changedInMask;
                continue;
            }
            bool near = false;
            for (int dy = -grow; dy <= grow && !near; ++dy)
                for (int dx = -grow; dx <= grow && !near; ++dx) {
                    const int u = int(x) + dx, v = int(y) + dy;
                    near = u >= 0 && v >= 0 && u < int(kW) && v < int(kH) && mask[size_t(v) * kW + size_t(u)];
                }
            if (!near) ++changedOutside;
        }
    EXPECT_EQ(changedOutside, 0u) << "pixels changed away from object " << object << " (grown by " << grow << " px)";
    EXPECT_GE(changedInMask, maskCount * 9 / 10) << "the object's pixels are tinted";
    st.picker.select(std::nullopt);
    EXPECT_TRUE(st.render(style) == before) << "deselected: the frame as before";
}

TEST_F(Highlight, TintsOnlyTheSelectedObjectsFaces) { expectHighlightOnly("panorama", false); }
TEST_F(Highlight, AndItsStrokesWithinTheirWidth) { expectHighlightOnly("ink", true); }

}  // namespace
