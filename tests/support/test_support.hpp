// Shared test helpers: a lavapipe/GPU context with validation always on
// (any validation error fails the test), headless frame rendering, and the
// location of real test data.
#pragma once

#include "city/city.hpp"
#include "core/error.hpp"
#include "image/image.hpp"
#include "city/mesh.hpp"
#include "render/camera.hpp"
#include "render/frame_stats.hpp"
#include "render/offscreen_target.hpp"
#include "render/style.hpp"
#include "vk/context.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace vedute::test {

// One Vulkan context per test binary (device creation is slow on lavapipe),
// created with the validation layer on.
vk::Context& gpu();

// Fixture for GPU tests: fails the test when validation reported errors.
class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    uint32_t errorsBefore_ = 0;
};

// A rectangular building centred at `centre` (flat roof unless asked).
city::Building boxBuilding(glm::vec2 centre, glm::vec2 size, float height,
                           city::RoofStyle roof = city::RoofStyle::Flat);

// A frame rendered headless: its resolved linear pixels and its statistics.
struct RenderedFrame {
    image::ImageRGBA img;
    render::FrameStats stats;
};
// Renders `frames` frames of a mesh with one renderer (GPU culling on or
// off, no MSAA) and returns the last.
RenderedFrame renderFrame(const city::CityMesh& mesh, const render::Camera& cam, const render::Style& style,
                          uint32_t width, uint32_t height, bool culling = true, int frames = 1);

// Where a world point lands in a width x height image (pixels, not rounded).
glm::vec2 toPixel(const render::Camera& cam, glm::vec3 p, uint32_t width, uint32_t height);

// Renders a mesh headless and returns the resolved linear pixels.
image::ImageRGBA renderMesh(const city::CityMesh& mesh, const render::Camera& cam, const render::Style& style,
                             uint32_t width, uint32_t height, uint32_t msaa = 1);

// The default style without fog, edges, windows and ground shadows, for face pixel tests.
render::Style testStyle();

// The message of the vedute::Error f throws ("" when none).
template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

// Folder of real test models ($VEDUTE_TEST_DATA, default ../shared/data);
// nullopt (and the caller skips) when it does not exist.
std::optional<std::string> testDataDir();
// A file in it ("" when there is no test data folder).
std::string testDataFile(const std::string& relative);
// Skips (CI=true: fails) without the test data folder; declares `file`, the
// data file's path, and asserts that it exists.
#define VEDUTE_REQUIRE_DATA(relative)                                                          \
    const std::string file = vedute::test::testDataFile(relative);                             \
    if (file.empty()) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";            \
    ASSERT_TRUE(std::filesystem::exists(file)) << file

// Writes `text` to TMP/<prefix><the running test's name>/<name>; returns its path.
std::string writeTestFile(const std::string& prefix, const std::string& name, const std::string& text);

// The source tree (for reference images and styles).
std::string sourceDir();

// Compares a frame with the reference image tests/reference/<name> exactly:
// lavapipe renders deterministically, so any differing 8-bit channel fails
// (the frame is then left in the temp folder). With
// VEDUTE_UPDATE_REFERENCES=1 it writes the reference instead and skips.
void expectMatchesReference(const image::Image8& got, const std::string& name);

}  // namespace vedute::test
