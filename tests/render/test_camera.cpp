// Camera presets frame the scene; projections are Vulkan clip space with reversed Z.
#include "render/camera.hpp"
#include "render/style.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

using namespace vedute;

namespace {

render::Framing testFraming() { return render::framingOfBox({-500, -400, 0}, {500, 400, 80}); }

glm::vec3 ndc(const render::Camera& c, glm::vec3 p, float aspect) {
    glm::vec4 q = c.viewProjection(aspect) * glm::vec4(p, 1.0f);
    return glm::vec3(q) / q.w;
}

TEST(Camera, PresetsParse) {
    EXPECT_EQ(render::parseCameraPreset("birdseye"), render::CameraPreset::Birdseye);
    EXPECT_EQ(render::parseCameraPreset("top"), render::CameraPreset::Top);
    EXPECT_FALSE(render::parseCameraPreset("sideways").has_value());
}

TEST(Camera, BirdseyeFramesTheWholeCityFromTheSouthEast) {
    auto f = testFraming();
    const float aspect = 16.0f / 9.0f;
    render::Camera c = render::presetCamera(render::CameraPreset::Birdseye, f, aspect);
    EXPECT_GT(c.eye.x, 0.0f);  // east
    EXPECT_LT(c.eye.y, 0.0f);  // south
    glm::vec3 d = glm::normalize(c.target - c.eye);
    float elevation = glm::degrees(std::asin(-d.z));
    EXPECT_NEAR(elevation, 35.0f, 0.5f);
    float widest = 0.0f;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 p((i & 1) ? f.max.x : f.min.x, (i & 2) ? f.max.y : f.min.y, (i & 4) ? f.max.z : f.min.z);
        glm::vec3 q = ndc(c, p, aspect);
        EXPECT_LE(std::abs(q.x), 1.0f);
        EXPECT_LE(std::abs(q.y), 1.0f);
        EXPECT_GT(q.z, 0.0f);
        EXPECT_LT(q.z, 1.0f);
        widest = std::max({widest, std::abs(q.x), std::abs(q.y)});
    }
    EXPECT_GT(widest, 0.9f);  // fills the frame, not a speck in the middle
}

TEST(Camera, ReversedDepth) {
    render::Camera c;
    c.eye = {0, -100, 0};
    c.target = {0, 0, 0};
    c.nearPlane = 1.0f;
    c.farPlane = 1000.0f;
    EXPECT_NEAR(ndc(c, {0, -99, 0}, 1.0f).z, 1.0f, 1e-4f);   // at the near plane
    EXPECT_NEAR(ndc(c, {0, 900, 0}, 1.0f).z, 0.0f, 1e-4f);   // at the far plane
    EXPECT_GT(ndc(c, {0, 0, 0}, 1.0f).z, ndc(c, {0, 100, 0}, 1.0f).z);
}

TEST(Camera, VulkanClipSpaceHasYDown) {
    render::Camera c;
    c.eye = {0, -100, 0};
    c.target = {0, 0, 0};
    // A point above the target is in the upper half of the image: negative y.
    EXPECT_LT(ndc(c, {0, 0, 10}, 1.0f).y, 0.0f);
    // East is to the right when looking north.
    EXPECT_GT(ndc(c, {10, 0, 0}, 1.0f).x, 0.0f);
}

TEST(Camera, TopIsOrthographicNorthUp) {
    auto f = testFraming();
    render::Camera c = render::presetCamera(render::CameraPreset::Top, f, 1.0f);
    EXPECT_TRUE(c.orthographic);
    EXPECT_LT(ndc(c, {0, 300, 0}, 1.0f).y, 0.0f);  // north is up in the image
    EXPECT_GT(ndc(c, {300, 0, 0}, 1.0f).x, 0.0f);  // east is right
    glm::vec3 corner = ndc(c, f.max, 1.0f);
    EXPECT_LE(std::abs(corner.x), 1.0f);
    EXPECT_LE(std::abs(corner.y), 1.0f);
    // Orthographic: the same point at two heights lands on the same pixel.
    EXPECT_NEAR(ndc(c, {100, 100, 0}, 1.0f).x, ndc(c, {100, 100, 50}, 1.0f).x, 1e-5f);
}

TEST(Camera, StreetLevelLooksAlongTheStreet) {
    auto f = testFraming();
    f.streetEye = {10, 20, 1.7f};
    f.streetDir = {1, 0, 0};
    render::Camera c = render::presetCamera(render::CameraPreset::Street, f, 1.5f);
    EXPECT_FLOAT_EQ(c.eye.z, 1.7f);
    EXPECT_GT(glm::dot(c.forward(), glm::vec3(1, 0, 0)), 0.9f);
    EXPECT_LT(c.nearPlane, 1.0f);
}

TEST(Camera, CameraRelativeLightComesFromTheUpperLeft) {
    render::Camera c;
    c.eye = {100, -100, 80};  // south-east, looking north-west
    c.target = {0, 0, 0};
    render::LightStyle l{290.0f, 40.0f, render::LightSpace::Camera};
    glm::vec3 L = render::lightDirection(l, c);
    glm::vec3 right = glm::normalize(glm::cross(c.forward(), glm::vec3(0, 0, 1)));
    EXPECT_LT(glm::dot(L, right), 0.0f);  // from the left of the view
    EXPECT_GT(L.z, 0.0f);                 // from above
    EXPECT_NEAR(glm::length(L), 1.0f, 1e-5f);
}

}  // namespace

#include "city/generator.hpp"

namespace {

TEST(Camera, BirdseyeKeepsEveryPatchOfAGeneratedCityInView) {
    city::GeneratorConfig cfg;
    cfg.buildings = 800;
    cfg.seed = 5;
    city::City c = city::generateCity(cfg);
    const float aspect = 16.0f / 9.0f;
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(c), aspect);
    float widest = 0.0f;
    for (const auto& p : c.patches)
        for (glm::vec2 v : p.outline) {
            glm::vec3 q = ndc(cam, glm::vec3(v, 0.0f), aspect);
            ASSERT_LE(std::abs(q.x), 1.0f);
            ASSERT_LE(std::abs(q.y), 1.0f);
            widest = std::max({widest, std::abs(q.x), std::abs(q.y)});
        }
    EXPECT_GT(widest, 0.85f);  // the city fills the frame
}

}  // namespace
