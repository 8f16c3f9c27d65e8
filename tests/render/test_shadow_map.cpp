// The shadow map (ShadowMapStyle): a low box in a tall box's shadow shows
// its lit faces in the palette's dark tone, and lit tones once it stands
// outside the shadow (no self-shadowing); the light's view covers what the
// camera sees; the style section's values are checked.
#include "test_support.hpp"

#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/light_view.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/pipeline_stats.hpp"
#include "render/style_file.hpp"

#include <glm/geometric.hpp>
#include <glm/common.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace vedute;

namespace {

constexpr uint32_t kW = 320, kH = 240;

// A tall box at the origin and a low one whose west face looks at it.
city::CityMesh tallAndLow(glm::vec2 lowCentre) {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {10, 10}, 40.0f), 0, m);
    city::meshBuilding(test::boxBuilding(lowCentre, {10, 10}, 6.0f), 1, m);
    return m;
}

// From the south-west, above: the low box's west face and roof in view.
render::Camera cameraOn(glm::vec2 low) {
    render::Camera cam;
    cam.eye = {low.x - 30.0f, low.y - 50.0f, 22.0f};
    cam.target = {low.x - 5.0f, low.y, 3.0f};
    cam.fovYDeg = 40.0f;
    cam.nearPlane = 1.0f;
    cam.farPlane = 500.0f;
    return cam;
}

// Light from the west (the tall box's side), 35 degrees up: the tall box's
// shadow covers the low box 15 m east of it entirely (it rises 10.5 m over
// 15 m; the tall box is 40 m).
render::Style shadowStyle(bool mapOn) {
    render::Style s = test::testStyle();
    s.light = {270.0f, 35.0f, render::LightSpace::World};
    s.tone = {3, 0.1f, 0.5f};
    s.shadowMap.enabled = mapOn;
    s.shadowMap.resolution = 1024;
    return s;
}

glm::ivec2 project(const render::Camera& cam, glm::vec3 p) {
    return glm::ivec2(glm::floor(test::toPixel(cam, p, kW, kH)));
}

// How many of a face's sample points (a grid inside it, away from its
// edges) show the given colour; the grid has `total` points.
struct FaceSamples {
    int matching = 0, total = 0;
};
FaceSamples countFace(const image::ImageRGBA& img, const render::Camera& cam, glm::vec3 origin, glm::vec3 u,
                      glm::vec3 v, glm::vec3 colour) {
    FaceSamples s;
    for (int i = 1; i <= 5; ++i)
        for (int j = 1; j <= 5; ++j) {
            glm::vec3 p = origin + u * (float(i) / 6.0f) + v * (float(j) / 6.0f);
            glm::ivec2 px = project(cam, p);
            if (px.x < 0 || px.y < 0 || px.x >= int(kW) || px.y >= int(kH)) continue;
            ++s.total;
            const float* c = img.at(uint32_t(px.x), uint32_t(px.y));
            if (std::abs(c[0] - colour.r) < 2e-3f && std::abs(c[1] - colour.g) < 2e-3f &&
                std::abs(c[2] - colour.b) < 2e-3f)
                ++s.matching;
        }
    return s;
}

class ShadowMap : public test::GpuTest {};

// The low box's west wall (x = low.x - 5) and roof (z = 6). farBox: one
// more box 1.5 km north, so that the scene reaches to the far plane and the
// view needs several cascades.
void expectLowBoxTones(glm::vec2 low, bool mapOn, int wallTone, int roofTone, bool farBox = false) {
    const render::Style style = shadowStyle(mapOn);
    const render::Camera cam = cameraOn(low);
    city::CityMesh mesh = tallAndLow(low);
    if (farBox) city::meshBuilding(test::boxBuilding({0, 1500}, {10, 10}, 20.0f), 2, mesh);
    const int needed = render::cascadesNeeded(cam, float(kW) / float(kH), kH, render::lightDirection(style.light, cam),
                                              mesh.boundsMin, mesh.boundsMax, style.shadowMap.distance,
                                              style.shadowMap.resolution, style.shadowMap.cascades);
    EXPECT_EQ(needed, farBox ? style.shadowMap.cascades : 1);
    const image::ImageRGBA img = test::renderMesh(mesh, cam, style, kW, kH);
    const glm::vec3 wall = style.palette[int(render::PaletteRow::Wall)][wallTone];
    const glm::vec3 roof = style.palette[int(render::PaletteRow::Roof)][roofTone];
    FaceSamples w = countFace(img, cam, {low.x - 5, low.y - 5, 0}, {0, 10, 0}, {0, 0, 6}, wall);
    FaceSamples r = countFace(img, cam, {low.x - 5, low.y - 5, 6}, {10, 0, 0}, {0, 10, 0}, roof);
    ASSERT_EQ(w.total, 25);
    ASSERT_EQ(r.total, 25);
    EXPECT_EQ(w.matching, 25) << "west wall, tone " << wallTone;
    EXPECT_EQ(r.matching, 25) << "roof, tone " << roofTone;
}

TEST_F(ShadowMap, ALitFaceInAnotherBuildingsShadowTakesTheDarkTone) {
    const glm::vec2 inShadow{20.0f, 0.0f};
    // Lit by dot(N, L): west wall 0.82, roof 0.57, both the light tone without the map.
    expectLowBoxTones(inShadow, false, 2, 2);
    expectLowBoxTones(inShadow, true, 0, 0);
}

TEST_F(ShadowMap, AViewThatNeedsSeveralCascadesShadowsTheSame) {
    expectLowBoxTones({20.0f, 0.0f}, true, 0, 0, true);
    expectLowBoxTones({20.0f, -40.0f}, true, 2, 2, true);
}

TEST_F(ShadowMap, OutOfTheShadowItsFacesKeepTheirTones) {
    // 40 m south, out of the tall box's shadow (which falls east): nothing between it and the light.
    expectLowBoxTones({20.0f, -40.0f}, true, 2, 2);
}

// With occlusion culling the late cull finds faces the early one did not
// (not in view last frame); their casters join the map before the late
// faces are shaded, so they are shadowed in the frame they appear, not
// one frame later.
TEST_F(ShadowMap, FacesFirstDrawnByTheLateCullAreShadowedInThatFrame) {
    const glm::vec2 low{20.0f, 0.0f};
    const render::Style style = shadowStyle(true);
    const render::Camera cam = cameraOn(low);
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, tallAndLow(low));
    render::OffscreenTarget target(ctx, kW, kH, render::supportedSamples(ctx, 1));
    render::Renderer renderer(ctx, target.formats());
    render::Camera away = cam;  // both boxes behind it
    away.target = cam.eye + (cam.eye - cam.target);
    renderer.renderOffscreen(target, scene, away, style);
    const render::FrameStats s = renderer.renderOffscreen(target, scene, cam, style);
    ASSERT_TRUE(s.occlusion);
    EXPECT_EQ(s.cull.lateFaceDraws, 2u);  // nothing was visible last frame
    const image::ImageRGBA img = target.read();
    const glm::vec3 wall = style.palette[int(render::PaletteRow::Wall)][0];
    const glm::vec3 roof = style.palette[int(render::PaletteRow::Roof)][0];
    EXPECT_EQ(countFace(img, cam, {low.x - 5, low.y - 5, 0}, {0, 10, 0}, {0, 0, 6}, wall).matching, 25);
    EXPECT_EQ(countFace(img, cam, {low.x - 5, low.y - 5, 6}, {10, 0, 0}, {0, 10, 0}, roof).matching, 25);
}

// A cascade draws only casters whose shadow can fall on a face the main
// view draws: a box off to the side, inside the light's view but
// shadowing nothing in view, is left out of the map.
TEST_F(ShadowMap, CastersAboveNothingDrawnAreLeftOut) {
    const glm::vec2 low{20.0f, 0.0f};
    render::Style style = shadowStyle(true);
    style.shadowMap.cascades = 1;  // each object drawn once at most
    const render::Camera cam = cameraOn(low);
    city::CityMesh mesh = tallAndLow(low);
    // South-east of the low box, out of view but inside the box of the view's frustum
    // (so in the light's view); its shadow falls east, away from everything.
    city::meshBuilding(test::boxBuilding({low.x + 10.0f, low.y - 35.0f}, {10, 10}, 30.0f), 2, mesh);
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, kW, kH, render::supportedSamples(ctx, 1));
    render::Renderer renderer(ctx, target.formats());
    const render::FrameStats s = renderer.renderOffscreen(target, scene, cam, style);
    EXPECT_EQ(s.cull.faceDraws, 2u);  // the main view draws the two boxes
    const uint64_t twoBoxes = (mesh.buildings[0].indexCount + mesh.buildings[1].indexCount) / 3;
    EXPECT_EQ(vk::passCounts(s.pipeline, "shadow_map").inputAssemblyPrimitives, twoBoxes);
    const image::ImageRGBA img = target.read();
    const glm::vec3 wall = style.palette[int(render::PaletteRow::Wall)][0];
    EXPECT_EQ(countFace(img, cam, {low.x - 5, low.y - 5, 0}, {0, 10, 0}, {0, 0, 6}, wall).matching, 25);
}

// The tall box without its west wall (the side toward the light): an open
// shell, whose east wall the light reaches from behind (its back face).
// Degenerate triangles keep the index ranges.
city::CityMesh openTallAndLow(glm::vec2 low, bool closedShells) {
    city::CityMesh m = tallAndLow(low);
    const city::BuildingRange tall = m.buildings[0];
    for (uint32_t t = tall.firstIndex; t < tall.firstIndex + tall.indexCount; t += 3)
        if (m.vertices[m.indices[t]].normal.x < -0.5f) m.indices[t + 1] = m.indices[t + 2] = m.indices[t];
    m.closedShells = closedShells;
    return m;
}

TEST_F(ShadowMap, ClosedShellsCastByTheirLightFacingFacesOpenOnesByBoth) {
    const glm::vec2 low{20.0f, 0.0f};
    const render::Style style = shadowStyle(true);
    const render::Camera cam = cameraOn(low);
    const glm::vec3 wallLit = style.palette[int(render::PaletteRow::Wall)][2];
    const glm::vec3 wallDark = style.palette[int(render::PaletteRow::Wall)][0];
    const glm::vec3 west{low.x - 5, low.y - 5, 0};
    // A mesh that may be open (a loaded model's) is drawn two-sided: the
    // east wall's back face hides the low box from the light.
    const image::ImageRGBA open = test::renderMesh(openTallAndLow(low, false), cam, style, kW, kH);
    EXPECT_EQ(countFace(open, cam, west, {0, 10, 0}, {0, 0, 6}, wallDark).matching, 25);
    // Said to be closed, only the faces turned toward the light are drawn:
    // the east wall is not, and the light passes where the west wall would
    // be. (Culling the other side would keep the east wall and shade it.)
    const image::ImageRGBA closed = test::renderMesh(openTallAndLow(low, true), cam, style, kW, kH);
    EXPECT_EQ(countFace(closed, cam, west, {0, 10, 0}, {0, 0, 6}, wallLit).matching, 25);
    // And for a closed box both ways give the same image.
    city::CityMesh box = tallAndLow(low);
    const image::ImageRGBA culled = test::renderMesh(box, cam, style, kW, kH);
    box.closedShells = false;
    const image::ImageRGBA both = test::renderMesh(box, cam, style, kW, kH);
    EXPECT_EQ(culled.pixels, both.pixels);
}

TEST(LightView, CoversWhatTheCameraSeesAndEveryCasterBetween) {
    const glm::vec3 boxMin{-500, -400, 0}, boxMax{600, 500, 80};
    render::Camera cam;
    cam.eye = {-300, -450, 160};
    cam.target = {0, 0, 0};
    cam.nearPlane = 1.0f;
    cam.farPlane = 3000.0f;
    const float aspect = 16.0f / 9.0f;
    const glm::vec3 L = glm::normalize(glm::vec3(-0.4f, 0.3f, 0.6f));
    const render::LightView lv = render::fitLightView(cam, aspect, L, boxMin, boxMax, 0.0f, 0.0f);
    const glm::mat4 camVP = cam.viewProjection(aspect);
    int inside = 0;
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j)
            for (int k = 0; k <= 4; ++k) {
                glm::vec3 p = boxMin + (boxMax - boxMin) * glm::vec3(i / 20.0f, j / 20.0f, k / 4.0f);
                glm::vec4 c = camVP * glm::vec4(p, 1.0f);
                bool seen = c.w > 0 && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && c.z >= 0 && c.z <= c.w;
                if (!seen) continue;
                ++inside;
                // Every point the camera sees lies in the map, and so does every
                // point between it and the light inside the scene box.
                for (float t : {0.0f, 20.0f, 60.0f}) {
                    glm::vec3 q = p + L * t;
                    if (glm::any(glm::greaterThan(q, boxMax)) || glm::any(glm::lessThan(q, boxMin))) continue;
                    glm::vec4 m = lv.viewProj * glm::vec4(q, 1.0f);
                    EXPECT_LE(std::abs(m.x / m.w), 1.0001f) << p.x << "," << p.y << "," << p.z << " t=" << t;
                    EXPECT_LE(std::abs(m.y / m.w), 1.0001f);
                    EXPECT_GE(m.z / m.w, 0.0f);
                    EXPECT_LE(m.z / m.w, 1.0f);
                }
            }
    EXPECT_GT(inside, 100);
    // Cut at 300 m the map covers less ground: finer texels near the camera.
    const render::LightView near = render::fitLightView(cam, aspect, L, boxMin, boxMax, 0.0f, 300.0f);
    EXPECT_LT(near.camera.orthoHeight * near.aspect * near.camera.orthoHeight,
              lv.camera.orthoHeight * lv.aspect * lv.camera.orthoHeight);
}

TEST(LightView, CascadesSplitTheViewAndEachCoversItsSlice) {
    const glm::vec3 boxMin{-2000, -2000, 0}, boxMax{2000, 2000, 60};
    render::Camera cam;  // street level, looking along the city
    cam.eye = {0, -1900, 2};
    cam.target = {0, 0, 2};
    cam.nearPlane = 0.5f;
    cam.farPlane = 10000.0f;
    const float aspect = 1.5f;
    const std::vector<float> ends = render::cascadeEnds(cam, boxMin, boxMax, 0.0f, 3);
    ASSERT_EQ(ends.size(), 3u);
    EXPECT_LT(ends[0], ends[1]);
    EXPECT_LT(ends[1], ends[2]);
    EXPECT_NEAR(ends[2], 3900.0f, 1.0f);  // the box's far end, not the 10 km far plane
    EXPECT_LT(ends[0], 0.1f * ends[2]);   // the first slice is the fine one
    EXPECT_EQ(render::cascadeEnds(cam, boxMin, boxMax, 500.0f, 3).back(), 500.0f);
    render::Camera plan = cam;
    plan.orthographic = true;
    EXPECT_EQ(render::cascadeEnds(plan, boxMin, boxMax, 0.0f, 3).size(), 1u);

    const glm::vec3 L = glm::normalize(glm::vec3(0.5f, 0.2f, 0.5f));
    const glm::mat4 inverseVP = glm::inverse(cam.viewProjection(aspect));
    std::vector<float> texel;  // metres per texel at 1024 texels
    for (size_t k = 0; k < ends.size(); ++k) {
        const float lo = k == 0 ? 0.0f : ends[k - 1];
        const render::LightView lv = render::fitLightView(cam, aspect, L, boxMin, boxMax, lo, ends[k]);
        texel.push_back(lv.camera.orthoHeight * std::max(lv.aspect, 1.0f) / 1024.0f);
        // Points the camera sees in the slice (rays through a grid of the
        // image, at depths across it) that lie in the scene box.
        int checked = 0;
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; j <= 8; ++j) {
                glm::vec4 q = inverseVP * glm::vec4(i / 4.0f - 1.0f, j / 4.0f - 1.0f, 0.5f, 1.0f);
                glm::vec3 dir = glm::normalize(glm::vec3(q) / q.w - cam.eye);
                for (int d = 0; d <= 4; ++d) {
                    float depth = lo + (ends[k] - lo) * (0.02f + 0.96f * d / 4.0f);
                    glm::vec3 p = cam.eye + dir * (depth / glm::dot(dir, cam.forward()));
                    if (glm::any(glm::greaterThan(p, boxMax)) || glm::any(glm::lessThan(p, boxMin))) continue;
                    ++checked;
                    glm::vec4 m = lv.viewProj * glm::vec4(p, 1.0f);
                    EXPECT_LE(std::abs(m.x / m.w), 1.0001f) << "cascade " << k;
                    EXPECT_LE(std::abs(m.y / m.w), 1.0001f) << "cascade " << k;
                }
            }
        EXPECT_GT(checked, 0) << "cascade " << k;
    }
    EXPECT_LT(texel[0], texel[2] / 4.0f);  // near the eye the texels are far finer
}

// The texel of each cascade of a split, against a pixel's width where the
// cascade begins (at least the scene's nearest point): the rule
// cascadesNeeded() keeps, recomputed here from fitLightView.
std::vector<float> texelsPerPixel(const render::Camera& cam, float aspect, uint32_t height, glm::vec3 L,
                                  glm::vec3 boxMin, glm::vec3 boxMax, uint32_t res, int count) {
    float nearest = 1e30f;
    for (int k = 0; k < 8; ++k) {
        glm::vec3 c((k & 1) ? boxMax.x : boxMin.x, (k & 2) ? boxMax.y : boxMin.y, (k & 4) ? boxMax.z : boxMin.z);
        nearest = std::min(nearest, glm::dot(c - cam.eye, cam.forward()));
    }
    nearest = std::max(nearest, cam.nearPlane);
    const std::vector<float> ends = render::cascadeEnds(cam, boxMin, boxMax, 0.0f, count);
    std::vector<float> ratio;
    for (size_t k = 0; k < ends.size(); ++k) {
        const float lo = k == 0 ? 0.0f : ends[k - 1];
        const render::LightView lv = render::fitLightView(cam, aspect, L, boxMin, boxMax, lo, ends[k]);
        const float texel = lv.camera.orthoHeight * std::max(lv.aspect, 1.0f) / float(res);
        const float pixel = std::max(lo, nearest) * 2.0f * std::tan(glm::radians(cam.fovYDeg) / 2.0f) / float(height);
        ratio.push_back(texel / pixel);
    }
    return ratio;
}

TEST(LightView, TheViewChoosesHowManyCascadesItNeeds) {
    const glm::vec3 boxMin{-1000, -1000, 0}, boxMax{1000, 1000, 60};
    const float aspect = 1280.0f / 720.0f;
    const glm::vec3 L = glm::normalize(glm::vec3(-0.5f, 0.4f, 0.6f));
    const render::Framing framing = render::framingOfBox(boxMin, boxMax);
    // The bird's-eye view: the city's depth range is a few times its
    // nearest point; one 2048 map has texels under a pixel there.
    const render::Camera bird = render::presetCamera(render::CameraPreset::Birdseye, framing, aspect);
    const int birdCount = render::cascadesNeeded(bird, aspect, 720, L, boxMin, boxMax, 0.0f, 2048, 3);
    EXPECT_EQ(birdCount, 1);
    for (float r : texelsPerPixel(bird, aspect, 720, L, boxMin, boxMax, 2048, birdCount)) EXPECT_LE(r, 1.0f);
    // A quarter of the texels: the same view needs more cascades.
    const int coarse = render::cascadesNeeded(bird, aspect, 720, L, boxMin, boxMax, 0.0f, 512, 3);
    EXPECT_GT(coarse, 1);
    // The fewest that meet the rule: one fewer has a cascade whose texels
    // are wider than a pixel where it begins.
    if (coarse < 3) {
        for (float r : texelsPerPixel(bird, aspect, 720, L, boxMin, boxMax, 512, coarse)) EXPECT_LE(r, 1.0f);
        const std::vector<float> fewer = texelsPerPixel(bird, aspect, 720, L, boxMin, boxMax, 512, coarse - 1);
        EXPECT_GT(*std::max_element(fewer.begin(), fewer.end()), 1.0f);
    }
    // Street level (centimetres to kilometres): the style's most, 3 or 4.
    const render::Camera street = render::presetCamera(render::CameraPreset::Street, framing, aspect);
    EXPECT_EQ(render::cascadesNeeded(street, aspect, 720, L, boxMin, boxMax, 0.0f, 2048, 3), 3);
    EXPECT_EQ(render::cascadesNeeded(street, aspect, 720, L, boxMin, boxMax, 0.0f, 2048, 4), 4);
    // A plan view: one, as cascadeEnds gives it.
    render::Camera plan = bird;
    plan.orthographic = true;
    EXPECT_EQ(render::cascadesNeeded(plan, aspect, 720, L, boxMin, boxMax, 0.0f, 2048, 3), 1);
}

TEST(ShadowMapStyle, ValuesAreCheckedAndNamed) {
    auto err = [](const std::string& j) { return test::errorOf([&] { render::parseStyle(j, "sm.json"); }); };
    EXPECT_NE(err(R"({"shadow_map": {"resolution": 100}})").find("/shadow_map/resolution"), std::string::npos);
    EXPECT_NE(err(R"({"shadow_map": {"resolution": 1000.5}})").find("whole number"), std::string::npos);
    EXPECT_NE(err(R"({"shadow_map": {"bias": -1}})").find("/shadow_map/bias"), std::string::npos);
    EXPECT_NE(err(R"({"shadow_map": {"cascades": 5}})").find("/shadow_map/cascades"), std::string::npos);
    EXPECT_NE(err(R"({"shadow_map": {"layers": 2}})").find("/shadow_map/layers"), std::string::npos);
    EXPECT_NE(err(R"({"shadow_map": true})").find("/shadow_map"), std::string::npos);
    render::Style s = render::parseStyle(R"({"shadow_map": {"enabled": true, "resolution": 512, "distance": 800}})",
                                         "sm.json");
    EXPECT_TRUE(s.shadowMap.enabled);
    EXPECT_EQ(s.shadowMap.resolution, 512u);
    EXPECT_EQ(s.shadowMap.distance, 800.0f);
    EXPECT_FALSE(render::parseStyle("{}", "sm.json").shadowMap.enabled);
}

}  // namespace
