// Culling that knows ground shadows (lavapipe, validation on): the cull pass
// grows each object's bounds by its shadow, so a building (or a landmark)
// out of view whose shadow falls inside still casts it, and culling on and
// off give the same image, occlusion phases included; the GPU agrees with
// the CPU reference with shadows on; a generalized patch's prism casts the
// shadow of its prism.
#include "shadow_test_util.hpp"

#include "city/generator.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/object_buffer.hpp"
#include "render/shadow_pass.hpp"
#include "render/style_file.hpp"
#include "vk/buffer.hpp"

using namespace vedute;

namespace {

using namespace test;

size_t differingPixels(const image::ImageRGBA& a, const image::ImageRGBA& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
    return n;
}

class ShadowCulling : public test::GpuTest {};

TEST_F(ShadowCulling, ABuildingOutOfViewCastsItsShadowIntoIt) {
    const uint32_t W = 200, H = 160;
    const float mpp = 0.5f;  // the view spans x in [-50, 50]
    const render::Camera cam = topCamera({0, 0}, H, mpp);
    const render::Style style = shadowStyle(render::ShadowType::Hard, 270.0f, 30.0f);  // from the west: 1.73 m per m
    for (bool landmark : {false, true}) {
        SCOPED_TRACE(landmark ? "landmark" : "building");
        // West of the view (a landmark beyond its 50 m margin); its shadow reaches 10-25 m into it.
        city::Building caster = test::boxBuilding({landmark ? -150.0f : -70.0f, 0.0f}, {10, 10}, landmark ? 70.0f : 36.0f);
        caster.landmark = landmark;
        const city::Building away = test::boxBuilding({0.0f, 150.0f}, {10, 10}, 36.0f);  // north, its shadow east
        const city::CityMesh mesh = boxesOnGround({caster, away});

        // The CPU reference: culled without the shadow's reach, kept with it.
        const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
        gpu::CullUniforms u = render::cullUniforms(cam, W, H, style.edges.lod, 2, true);
        EXPECT_FALSE(render::cullObject(objects[0], u).visible) << "out of view by its own bounds";
        render::setShadowReach(u, style.shadows, render::lightDirection(style.light, cam));
        EXPECT_TRUE(render::cullObject(objects[0], u).visible) << "kept for its shadow";
        EXPECT_FALSE(render::cullObject(objects[1], u).visible) << "a shadow that misses the view is still culled";

        const Frame off = render1(mesh, cam, style, W, H, false);
        // Frame 2: both occlusion phases; frame 3: a still frame after them (last frame's visibility).
        for (int frames : {2, 3}) {
            SCOPED_TRACE(frames);
            const Frame on = render1(mesh, cam, style, W, H, true, frames);
            EXPECT_TRUE(on.stats.gpuDriven);
            EXPECT_EQ(on.stats.occlusion, frames == 2);
            EXPECT_EQ(on.stats.stillFrame, frames == 3);
            EXPECT_EQ(on.stats.cull.faceDraws, 1u) << "the caster only";
            EXPECT_EQ(differingPixels(on.img, off.img), 0u) << "culling on and off";
            const glm::vec3 lit = rgb(off.img, int(W) - 2, 2);
            size_t shadowed = 0;
            for (uint32_t y = 0; y < H; ++y)
                for (uint32_t x = 0; x < W; ++x) shadowed += difference(rgb(on.img, int(x), int(y)), lit) > 0.05f;
            EXPECT_GT(shadowed, 500u) << "the shadow is drawn inside the view";
        }
    }
}

TEST_F(ShadowCulling, CullingOnAndOffGiveTheSameImage) {
    city::GeneratorConfig cfg;
    cfg.buildings = 500;
    cfg.seed = 5;
    const city::City c = city::generateCity(cfg);
    const city::CityMesh mesh = city::meshCity(c);
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, 200, 150, VK_SAMPLE_COUNT_1_BIT);
    for (const char* name : {"plan", "panorama", "architect"}) {
        render::Style style = render::loadStyle(name);
        style.edges.enabled = false;  // strokes have LOD tiers on purpose; shadows must not change
        style.fog.enabled = false;
        ASSERT_NE(style.shadows.type, render::ShadowType::None) << name;
        for (auto preset : {render::CameraPreset::Birdseye, render::CameraPreset::Street, render::CameraPreset::Top}) {
            SCOPED_TRACE(std::string(name) + " " + render::cameraPresetName(preset));
            const render::Camera cam = render::presetCamera(preset, render::framingOf(c), 4.0f / 3.0f);
            render::Renderer culled(ctx, target.formats()), everything(ctx, target.formats());
            everything.settings().culling = false;
            render::FrameStats s;
            for (int i = 0; i < 2; ++i) s = culled.renderOffscreen(target, scene, cam, style);  // the second: occlusion
            const image::ImageRGBA a = target.read();
            everything.renderOffscreen(target, scene, cam, style);
            EXPECT_EQ(differingPixels(a, target.read()), 0u);
            if (preset == render::CameraPreset::Street) {
                EXPECT_LT(s.cull.faceDraws, scene.objects().count() / 2) << "culling still culls";
            }
        }
    }
}

// From above every object is drawn: more face commands than the command
// step has threads, so each thread lists several objects' casters.
TEST_F(ShadowCulling, MoreDrawnObjectsThanCommandThreadsCastTheSameShadows) {
    city::GeneratorConfig cfg;
    cfg.buildings = 20000;
    cfg.seed = 9;
    const city::City c = city::generateCity(cfg);
    const city::CityMesh mesh = city::meshCity(c);
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, 320, 240, VK_SAMPLE_COUNT_1_BIT);
    render::Style style = render::loadStyle("panorama");
    style.edges.enabled = false;
    style.fog.enabled = false;
    style.edges.lod.enabled = false;  // every building and tree drawn as itself (no LOD, no prisms)
    const render::Camera cam = render::presetCamera(render::CameraPreset::Top, render::framingOf(c), 4.0f / 3.0f);
    render::Renderer culled(ctx, target.formats()), everything(ctx, target.formats());
    everything.settings().culling = false;
    const render::FrameStats s = culled.renderOffscreen(target, scene, cam, style);
    ASSERT_GT(s.cull.faceDraws, render::ShadowPass::kCommandThreads);
    const image::ImageRGBA a = target.read();
    everything.renderOffscreen(target, scene, cam, style);
    EXPECT_EQ(differingPixels(a, target.read()), 0u);
}

render::Camera randomCamera(uint64_t& s, const city::City& c) {
    auto next = [&] {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return float((s >> 40) & 0xffffff) / 16777216.0f;
    };
    auto range = [&](float a, float b) { return a + (b - a) * next(); };
    const glm::vec2 lo = c.bounds.min, hi = c.bounds.max;
    render::Camera cam;
    cam.orthographic = next() < 0.15f;
    cam.eye = {range(lo.x - 300, hi.x + 300), range(lo.y - 300, hi.y + 300), range(2.0f, 900.0f)};
    cam.target = {range(lo.x, hi.x), range(lo.y, hi.y), range(0.0f, 40.0f)};
    cam.fovYDeg = range(15.0f, 90.0f);
    cam.orthoHeight = range(50.0f, 1500.0f);
    cam.nearPlane = cam.orthographic ? -2000.0f : range(0.3f, 5.0f);
    cam.farPlane = range(500.0f, 4000.0f);
    return cam;
}

TEST_F(ShadowCulling, GpuMatchesTheCpuReferenceWithShadowReach) {
    vk::Context& ctx = test::gpu();
    city::GeneratorConfig cfg;
    cfg.buildings = 1500;
    cfg.seed = 9;
    const city::City c = city::generateCity(cfg);
    const city::CityMesh mesh = city::meshCity(c);
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const std::vector<gpu::GpuObject> objects = render::objectRecords(mesh);
    vk::Buffer lodCopy(ctx, objects.size() * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "lod copy");
    render::EdgeLodStyle lod;
    uint64_t seed = 777;
    size_t compared = 0, keptForShadows = 0;
    for (int k = 0; k < 150; ++k) {
        const render::Camera cam = randomCamera(seed, c);
        render::ShadowStyle shadows;
        shadows.type = k % 3 == 0 ? render::ShadowType::Soft : render::ShadowType::Hard;
        const render::LightStyle light{float(k * 37 % 360), 20.0f + float(k % 5) * 12.0f, render::LightSpace::World};
        gpu::CullUniforms plain = render::cullUniforms(cam, 640, 360, lod, scene.objects().count(), true, k % 2 == 0);
        gpu::CullUniforms u = plain;
        render::setShadowReach(u, shadows, render::lightDirection(light, cam));
        pass.setHierarchical(k % 4 != 1);
        ctx.submitAndWait([&](VkCommandBuffer cmd) {
            pass.record(cmd, 0, u);
            pass.copyObjectLod(cmd, 0, lodCopy.get());
        });
        lodCopy.invalidate();
        const auto* words = static_cast<const uint32_t*>(lodCopy.mapped());
        for (uint32_t i = 0; i < objects.size(); ++i) {
            const render::CullResult r = render::cullObject(objects[i], u);
            if (r.borderline) continue;
            ++compared;
            ASSERT_EQ((words[i] & OBJECT_LOD_FACES) != 0, r.visible) << "camera " << k << " object " << i;
            keptForShadows += r.visible && !render::cullObject(objects[i], plain).visible;
        }
    }
    EXPECT_GT(compared, 100000u);
    EXPECT_GT(keptForShadows, 100u) << "the cameras see shadows of objects out of view";
}

TEST_F(ShadowCulling, AGeneralizedPatchCastsTheShadowOfItsPrism) {
    const uint32_t W = 240, H = 200;
    const float mpp = 0.4f;
    city::CityMesh mesh = boxesOnGround({});
    const std::vector<glm::vec2> block = {{-10, -8}, {12, -8}, {12, 9}, {-10, 9}};  // counter-clockwise
    mesh.patchCentres = {glm::vec3(1.0f, 0.5f, 0.0f)};
    city::meshPatchPrism(block, 14.0f, 0, 0, mesh);
    render::Style style = shadowStyle(render::ShadowType::Hard, 225.0f, 40.0f);
    style.edges.lod.generalizeDistance = 10.0f;  // the camera is farther: the prism stands in
    const render::Camera cam = topCamera({8, 8}, H, mpp);
    const Frame f = render1(mesh, cam, style, W, H);
    ASSERT_EQ(f.stats.cull.prismsDrawn, 1u);
    city::Building asBox = test::boxBuilding({1.0f, 0.5f}, {22, 17}, 14.0f);  // the prism's shape
    const glm::vec2 off = render::shadowOffsetPerMetre(render::lightDirection(style.light, cam));
    const std::vector<glm::vec2> shadow = boxShadow(asBox, off);
    const glm::vec3 dark = rgb(f.img, 2, int(H) - 3) * (1.0f - style.shadows.opacity);
    size_t both = 0, either = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const glm::vec2 g = groundAt(cam, W, H, float(x), float(y));
            const bool want = polygonDistance(shadow, g) < 0.0f && !inFootprint(asBox, g);
            const bool got = difference(rgb(f.img, int(x), int(y)), dark) < 0.01f;
            both += want && got;
            either += want || got;
        }
    ASSERT_GT(either, 1000u);
    EXPECT_GE(double(both) / double(either), 0.95);
}

}  // namespace
