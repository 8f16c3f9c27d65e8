#include "test_support.hpp"

#include "image/image_io.hpp"
#include "render/style_file.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace vedute::test {

vk::Context& gpu() {
    static std::unique_ptr<vk::Context> ctx = [] {
        vk::ContextOptions o;
        o.validate = true;  // always: a validation error fails the test
        return std::make_unique<vk::Context>(o);
    }();
    return *ctx;
}

void GpuTest::SetUp() { errorsBefore_ = gpu().validationErrors(); }

void GpuTest::TearDown() {
    EXPECT_EQ(gpu().validationErrors(), errorsBefore_) << "Vulkan validation reported errors during this test";
}

city::Building boxBuilding(glm::vec2 centre, glm::vec2 size, float height, city::RoofStyle roof) {
    city::Building b;
    b.footprint.count = 4;
    glm::vec2 h = size * 0.5f;
    b.footprint.pts[0] = centre + glm::vec2(-h.x, -h.y);
    b.footprint.pts[1] = centre + glm::vec2(h.x, -h.y);
    b.footprint.pts[2] = centre + glm::vec2(h.x, h.y);
    b.footprint.pts[3] = centre + glm::vec2(-h.x, h.y);
    b.axis = size.x >= size.y ? glm::vec2(1.0f, 0.0f) : glm::vec2(0.0f, 1.0f);
    b.height = height;
    b.roof = roof;
    b.roofPitchDeg = roof == city::RoofStyle::Flat ? 0.0f : 35.0f;
    return b;
}

RenderedFrame renderFrame(const city::CityMesh& mesh, const render::Camera& cam, const render::Style& style,
                          uint32_t width, uint32_t height, bool culling, int frames) {
    vk::Context& ctx = gpu();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, width, height, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.settings().culling = culling;
    RenderedFrame f;
    for (int i = 0; i < frames; ++i) f.stats = renderer.renderOffscreen(target, scene, cam, style);
    f.img = target.read();
    return f;
}

glm::vec2 toPixel(const render::Camera& cam, glm::vec3 p, uint32_t width, uint32_t height) {
    glm::vec4 c = cam.viewProjection(float(width) / float(height)) * glm::vec4(p, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * float(width), (c.y / c.w * 0.5f + 0.5f) * float(height)};
}

image::ImageRGBA renderMesh(const city::CityMesh& mesh, const render::Camera& cam, const render::Style& style,
                             uint32_t width, uint32_t height, uint32_t msaa) {
    vk::Context& ctx = gpu();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, width, height, render::supportedSamples(ctx, msaa));
    render::Renderer renderer(ctx, target.formats());
    renderer.renderOffscreen(target, scene, cam, style);
    return target.read();
}

render::Style testStyle() {
    render::Style s = render::loadStyle(render::kDefaultStyle);
    s.fog.enabled = false;
    s.edges.enabled = false;  // faces only; edge tests switch strokes on explicitly
    s.windows.enabled = false;  // plain walls; the window tests switch windows on
    s.shadows.type = render::ShadowType::None;  // and shadow tests shadows
    return s;
}

std::optional<std::string> testDataDir() {
    std::string dir = VEDUTE_DEFAULT_TEST_DATA;
    if (const char* env = std::getenv("VEDUTE_TEST_DATA"); env && *env) dir = env;
    if (!std::filesystem::is_directory(dir)) {
        // A user's fresh clone skips; CI must not pass by skipping.
        const char* ci = std::getenv("CI");
        if (ci && std::string(ci) == "true")
            ADD_FAILURE() << "CI=true: the test data folder " << dir << " is missing (set VEDUTE_TEST_DATA)";
        return std::nullopt;
    }
    return dir;
}

std::string testDataFile(const std::string& relative) {
    const auto dir = testDataDir();
    return dir ? (std::filesystem::path(*dir) / relative).string() : std::string();
}

std::string writeTestFile(const std::string& prefix, const std::string& name, const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / (prefix + (info ? std::string(info->name()) : std::string("any")));
    std::filesystem::create_directories(dir);
    const std::filesystem::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

std::string sourceDir() { return VEDUTE_SOURCE_DIR; }

void expectMatchesReference(const image::Image8& got, const std::string& name) {
    const std::string path = sourceDir() + "/tests/reference/" + name;
    const char* update = std::getenv("VEDUTE_UPDATE_REFERENCES");
    if (update && std::string(update) == "1") {
        std::filesystem::create_directories(std::filesystem::path(path).parent_path());
        image::writeImage8(path, got);
        GTEST_SKIP() << "wrote reference " << path;
    }
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing: run with VEDUTE_UPDATE_REFERENCES=1";
    const image::Image8 ref = image::readImage8(path);
    ASSERT_EQ(ref.width, got.width);
    ASSERT_EQ(ref.height, got.height);
    size_t differing = 0;
    int worst = 0;
    for (size_t i = 0; i < size_t(got.width) * got.height; ++i) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(got.rgb[i * 3 + c]) - int(ref.rgb[i * 3 + c])));
        differing += d > 0;
        worst = std::max(worst, d);
    }
    const std::string flat = std::filesystem::path(name).filename().string();
    const std::string actual = std::filesystem::temp_directory_path().string() + "/vedute-actual-" + flat;
    if (differing > 0) image::writeImage8(actual, got);
    EXPECT_EQ(differing, 0u) << name << ": " << differing << " pixels differ (largest channel difference " << worst
                             << "/255); the frame is " << actual;
}

}  // namespace vedute::test
