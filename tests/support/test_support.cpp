#include "test_support.hpp"

#include "render/style_file.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include <cstdlib>
#include <filesystem>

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
    return s;
}

std::optional<std::string> testDataDir() {
    std::string dir = VEDUTE_DEFAULT_TEST_DATA;
    if (const char* env = std::getenv("VEDUTE_TEST_DATA"); env && *env) dir = env;
    if (!std::filesystem::is_directory(dir)) return std::nullopt;
    return dir;
}

std::string sourceDir() { return VEDUTE_SOURCE_DIR; }

}  // namespace vedute::test
