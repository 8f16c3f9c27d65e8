// Two-phase Hi-Z occlusion culling: a building behind a tall wall is culled,
// a building that comes into view is drawn in that same frame, and over a
// moving camera the pictures equal those without occlusion culling.
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/style_file.hpp"
#include "render/cull_pass.hpp"
#include "render/object_buffer.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"

#include "vk/pipeline_stats.hpp"

#include <algorithm>

using namespace vedute;

namespace {

class Occlusion : public test::GpuTest {};

// Object 0: a wall 120 m wide, 4 m deep, 60 m tall at y = 0; object 1: a
// 10 m box at y = 40, right behind it; object 2: a box well to the side; a
// street plane under them (the ground hides what is below it).
city::CityMesh wallScene() {
    city::CityMesh mesh;
    city::meshBuilding(test::boxBuilding({0, 0}, {120, 4}, 60.0f), 0, mesh);
    city::meshBuilding(test::boxBuilding({0, 40}, {10, 10}, 10.0f), 1, mesh);
    city::meshBuilding(test::boxBuilding({150, 40}, {10, 10}, 10.0f), 2, mesh);
    const uint32_t v = uint32_t(mesh.vertices.size());
    for (glm::vec2 c : {glm::vec2(-2000, -2000), glm::vec2(2000, -2000), glm::vec2(2000, 2000), glm::vec2(-2000, 2000)})
        mesh.vertices.push_back({glm::vec3(c, 0.0f), {0, 0, 1}, city::SurfaceClass::Street, false, city::kNoBuilding});
    mesh.groundFirstIndex = uint32_t(mesh.indices.size());
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(v + i);
    mesh.groundIndexCount = 6;
    return mesh;
}

render::Camera streetCamera() {
    render::Camera cam;
    cam.eye = {0, -100, 5};
    cam.target = {0, 40, 5};
    cam.fovYDeg = 50.0f;
    cam.nearPlane = 0.5f;
    cam.farPlane = 2000.0f;
    return cam;
}

bool drawn(const render::Renderer& r, uint32_t object) {
    auto ids = r.cullPass()->drawnObjects(r.lastSlot());
    return std::binary_search(ids.begin(), ids.end(), object);
}

size_t differingPixels(const image::ImageRGBA& a, const image::ImageRGBA& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
    return n;
}

render::Style edgeStyle() {
    render::Style style = render::loadStyle("panorama");
    style.edges.lod.enabled = false;  // every stroke drawn: nothing hides behind LOD
    style.fog.enabled = false;
    return style;
}

// A synthetic city, and two renderers over one target: occlusion culling on
// ("with") and off ("without").
struct CitySetup {
    CitySetup(uint64_t buildings, uint64_t seed, VkSampleCountFlagBits samples, uint32_t width = 256,
              uint32_t height = 160)
        : city([&] {
              city::GeneratorConfig cfg;
              cfg.buildings = buildings;
              cfg.seed = seed;
              return city::generateCity(cfg);
          }()),
          mesh(city::meshCity(city)), scene(test::gpu(), mesh), target(test::gpu(), width, height, samples),
          with(test::gpu(), target.formats()), without(test::gpu(), target.formats()) {
        without.settings().occlusion = false;
    }
    city::City city;
    city::CityMesh mesh;
    render::SceneBuffers scene;
    render::OffscreenTarget target;
    render::Renderer with, without;
};

// The wall scene on the GPU with a renderer, the street camera and a style
// that draws every stroke.
struct WallSetup {
    explicit WallSetup(VkSampleCountFlagBits samples)
        : mesh(wallScene()), scene(test::gpu(), mesh), target(test::gpu(), 320, 200, samples),
          renderer(test::gpu(), target.formats()), style(edgeStyle()), cam(streetCamera()) {}
    city::CityMesh mesh;
    render::SceneBuffers scene;
    render::OffscreenTarget target;
    render::Renderer renderer;
    render::Style style;
    render::Camera cam;
};

TEST_F(Occlusion, ABuildingBehindATallWallIsCulled) {
    WallSetup w(VK_SAMPLE_COUNT_4_BIT);
    auto& [mesh, scene, target, renderer, style, cam] = w;
    render::FrameStats s;
    // Frame 1 has no history: one phase draws everything in view and
    // records it. Frame 2: both drawn early (visible last frame); the late
    // test finds the box hidden. From frame 3 on the box is not drawn at all.
    for (int frame = 0; frame < 4; ++frame) {
        s = renderer.renderOffscreen(target, scene, cam, style);
    }
    ASSERT_TRUE(s.gpuDriven);
    EXPECT_EQ(s.cull.occluded, 1u);
    EXPECT_TRUE(drawn(renderer, 0)) << "the wall";
    EXPECT_FALSE(drawn(renderer, 1)) << "the box behind the wall";
    EXPECT_EQ(s.cull.faceDraws + s.cull.frustumCulled + s.cull.occluded + s.cull.generalizedAway, 3u);
    EXPECT_EQ(s.cull.edgeDraws, s.cull.faceDraws);  // no strokes for the hidden box either
    auto occluded = target.read();

    // The same frame without occlusion culling draws the box (behind the
    // wall), and not a pixel changes.
    renderer.settings().occlusion = false;
    s = renderer.renderOffscreen(target, scene, cam, style);
    EXPECT_EQ(s.cull.occluded, 0u);
    EXPECT_TRUE(drawn(renderer, 1));
    EXPECT_EQ(differingPixels(occluded, target.read()), 0u);

    // The style flag turns it off too.
    renderer.settings().occlusion = true;
    style.edges.lod.occlusionCulling = false;
    s = renderer.renderOffscreen(target, scene, cam, style);
    EXPECT_EQ(s.cull.occluded, 0u);
    EXPECT_TRUE(drawn(renderer, 1));
}

TEST_F(Occlusion, ABuildingThatComesIntoViewIsDrawnInThatFrame) {
    WallSetup w(VK_SAMPLE_COUNT_1_BIT);
    auto& [mesh, scene, target, renderer, style, cam] = w;
    for (int frame = 0; frame < 3; ++frame) renderer.renderOffscreen(target, scene, cam, style);
    ASSERT_FALSE(drawn(renderer, 1));
    // Rise above the wall in one step: the box was hidden last frame, so
    // only the late phase (tested against this frame's early depth) can draw it.
    cam.eye = {0, -100, 140};
    cam.target = {0, 40, 0};
    render::FrameStats s = renderer.renderOffscreen(target, scene, cam, style);
    EXPECT_TRUE(drawn(renderer, 1)) << "the box, in the frame it appears";
    EXPECT_GE(s.cull.lateFaceDraws, 1u);
    EXPECT_EQ(s.cull.occluded, 0u);
    auto withOcclusion = target.read();
    renderer.settings().occlusion = false;
    renderer.renderOffscreen(target, scene, cam, style);
    EXPECT_EQ(differingPixels(withOcclusion, target.read()), 0u) << "nothing pops in";
}

TEST_F(Occlusion, AMovingStreetCameraSeesTheSamePicturesWithAndWithout) {
    CitySetup w(1500, 5, VK_SAMPLE_COUNT_1_BIT);
    auto& [c, mesh, scene, target, with, without] = w;
    render::Style style = edgeStyle();
    render::Camera cam = render::presetCamera(render::CameraPreset::Street, render::framingOf(c), 1.6f);
    const glm::vec3 step = (cam.target - cam.eye) * 0.04f;
    uint32_t occludedTotal = 0, clustersDropped = 0;
    for (int frame = 0; frame < 8; ++frame) {
        render::FrameStats s = with.renderOffscreen(target, scene, cam, style);
        auto a = target.read();
        without.renderOffscreen(target, scene, cam, style);
        auto b = target.read();
        // Equal depths drawn in a different order could in principle differ
        // (opaque faces, phase order): allow one pixel in a thousand (0 seen
        // on llvmpipe).
        size_t diff = differingPixels(a, b);
        EXPECT_LE(diff, a.pixels.size() / 4 / 1000) << "frame " << frame;
        EXPECT_EQ(s.cull.faceDraws + s.cull.frustumCulled + s.cull.occluded + s.cull.generalizedAway,
                  scene.objects().count());
        if (frame > 0) occludedTotal += s.cull.occluded;
        clustersDropped += s.cull.clustersOccluded;
        EXPECT_LE(s.cull.clustersOccluded, s.cull.clustersVisible);
        cam.eye += step;
        cam.target += step;
    }
    EXPECT_GT(occludedTotal, 0u) << "street level hides buildings behind others";
    EXPECT_GT(clustersDropped, 0u) << "and whole patches, dropped before the late phase";
}

// A frame without history (a one-frame capture) knows nothing visible yet:
// it must draw the faces once, not ground early and everything late.
TEST_F(Occlusion, AFrameWithoutHistoryDrawsTheFacesOnce) {
    CitySetup w(800, 11, VK_SAMPLE_COUNT_4_BIT);
    auto& [c, mesh, scene, target, with, without] = w;
    const render::Style style = render::loadStyle("panorama");
    const render::Camera cam = render::presetCamera(render::CameraPreset::Street, render::framingOf(c), 1.6f);
    auto passNames = [](const render::FrameStats& s) {
        std::vector<std::string> n;
        for (const auto& p : s.passes) n.push_back(p.name);
        return n;
    };
    auto toneCounts = [](const render::FrameStats& s) {
        vk::PipelineCounts t;
        for (const auto& p : s.pipeline)
            if (p.name.rfind("tone", 0) == 0) t += p.counts;
        return t;
    };
    const render::FrameStats first = with.renderOffscreen(target, scene, cam, style);
    const auto occlusionImage = target.read();
    const render::FrameStats plain = without.renderOffscreen(target, scene, cam, style);
    ASSERT_FALSE(first.pipeline.empty()) << "the test needs pipeline-statistics queries";
    EXPECT_EQ(passNames(first), passNames(plain)) << "one cull, one face pass, the edges, the read-back";
    const vk::PipelineCounts a = toneCounts(first), b = toneCounts(plain);
    EXPECT_EQ(a.inputAssemblyPrimitives, b.inputAssemblyPrimitives);
    EXPECT_EQ(a.vertexInvocations, b.vertexInvocations);
    EXPECT_EQ(a.fragmentInvocations, b.fragmentInvocations);
    EXPECT_EQ(first.cull.faceDraws, plain.cull.faceDraws);
    EXPECT_EQ(first.cull.lateFaceDraws, 0u);
    EXPECT_EQ(differingPixels(occlusionImage, target.read()), 0u);

    // With history the next frames run both phases: the second draws early
    // what the first drew and finds what is hidden; the third leaves it out.
    const render::FrameStats second = with.renderOffscreen(target, scene, cam, style);
    const auto names = passNames(second);
    EXPECT_NE(std::find(names.begin(), names.end(), "tone_late"), names.end());
    const render::FrameStats third = with.renderOffscreen(target, scene, cam, style);
    EXPECT_GT(third.cull.occluded, 0u) << "street level hides buildings behind others";
    EXPECT_LT(toneCounts(third).inputAssemblyPrimitives, a.inputAssemblyPrimitives);
    EXPECT_EQ(differingPixels(occlusionImage, target.read()), 0u);
}

// The early phase can only draw objects visible last frame, so it lists the
// objects of those clusters only: turned round, a street camera's early
// phase has next to nothing to visit, though the frustum holds as many
// clusters as before (the late phase finds what is visible in them).
TEST_F(Occlusion, TheEarlyPhaseVisitsOnlyClustersSeenLastFrame) {
    CitySetup w(1500, 5, VK_SAMPLE_COUNT_1_BIT);
    auto& [c, mesh, scene, target, with, without] = w;
    const render::Style style = edgeStyle();
    render::Camera cam = render::presetCamera(render::CameraPreset::Street, render::framingOf(c), 1.6f);
    with.settings().mergeDraws = false;  // the cull pass's invocations are the cull's alone
    std::vector<gpu::GpuCluster> clusters;
    (void)render::objectRecords(mesh, &clusters);
    // The cluster test and its scatter visit every cluster, and the two
    // scans (clusters, objects: frames are deterministic) are a workgroup of
    // 256 each; the rest are the listed objects' threads.
    ASSERT_TRUE(with.settings().deterministic);
    const uint64_t fixed = 2ull * CULL_GROUP_SIZE * CULL_GROUPS(uint32_t(clusters.size())) + 2 * 256;
    auto earlyInvocations = [](const render::FrameStats& s) {
        return vk::passCounts(s.pipeline, "cull").computeInvocations;
    };
    with.renderOffscreen(target, scene, cam, style);
    const render::FrameStats still = with.renderOffscreen(target, scene, cam, style);
    ASSERT_FALSE(still.pipeline.empty()) << "the test needs pipeline-statistics queries";
    EXPECT_GT(earlyInvocations(still), fixed + 8 * CULL_GROUP_SIZE) << "a still camera: last frame's clusters listed";
    cam.target = cam.eye - (cam.target - cam.eye);  // turn round where it stands
    const render::FrameStats turned = with.renderOffscreen(target, scene, cam, style);
    EXPECT_GT(turned.cull.clustersVisible, 8u);
    EXPECT_GE(turned.cull.faceDraws + turned.cull.lateFaceDraws, 8u) << "the late phase draws what the turn shows";
    // Clusters across the eye are in both views; listing every cluster in
    // the frustum would visit about as many objects as the still frame does.
    ASSERT_GE(earlyInvocations(turned), fixed);
    EXPECT_LE(3 * (earlyInvocations(turned) - fixed), earlyInvocations(still) - fixed)
        << "the turned view's clusters were not seen last frame";
}

// At 1024x576 the pyramid stops short of 1x1 (PYRAMID_MAX_LEVELS of a full
// 10): boxes wider than the deepest level allows are left untested. Over a
// moving street camera nothing visible is culled (every picture equals the
// one without occlusion culling), and the shallower pyramid still hides
// buildings.
TEST_F(Occlusion, TheShallowPyramidNeverCullsAVisibleObject) {
    CitySetup w(1500, 7, VK_SAMPLE_COUNT_1_BIT, 1024, 576);
    auto& [c, mesh, scene, target, with, without] = w;
    render::Style style = edgeStyle();
    render::Camera cam = render::presetCamera(render::CameraPreset::Street, render::framingOf(c), 1.6f);
    const glm::vec3 step = (cam.target - cam.eye) * 0.05f;
    uint32_t occludedTotal = 0;
    for (int frame = 0; frame < 5; ++frame) {
        render::FrameStats s = with.renderOffscreen(target, scene, cam, style);
        auto a = target.read();
        without.renderOffscreen(target, scene, cam, style);
        EXPECT_EQ(differingPixels(a, target.read()), 0u) << "frame " << frame;
        if (frame > 0) occludedTotal += s.cull.occluded;
        cam.eye += step;
        cam.target += step;
    }
    EXPECT_GT(occludedTotal, 0u) << "the shallow pyramid still hides buildings";
}

// A still camera (issue 14, fixed cost): once a late phase has refined
// what is visible, the next frames with the same camera, scene and style
// run one phase from that visibility, with no pyramid and no late phase,
// and every picture, strokes included (LOD on), equals the first frame's.
// The camera moving again brings both phases back.
TEST_F(Occlusion, AStillCameraKeepsTheFirstPictureWithoutThePyramid) {
    CitySetup w(1500, 5, VK_SAMPLE_COUNT_1_BIT);
    auto& [c, mesh, scene, target, with, without] = w;
    const render::Style style = render::loadStyle("panorama");
    render::Camera cam = render::presetCamera(render::CameraPreset::Street, render::framingOf(c), 1.6f);
    auto ran = [](const render::FrameStats& s, const std::string& pass) {
        for (const auto& p : s.passes)
            if (p.name == pass) return true;
        return false;
    };
    const render::FrameStats first = with.renderOffscreen(target, scene, cam, style);
    const auto firstImage = target.read();
    EXPECT_FALSE(first.stillFrame) << "no history yet";
    render::FrameStats refined, still;
    for (int frame = 1; frame < 5; ++frame) {
        const render::FrameStats s = with.renderOffscreen(target, scene, cam, style);
        EXPECT_EQ(differingPixels(firstImage, target.read()), 0u) << "frame " << frame;
        EXPECT_EQ(s.cull.faceDraws + s.cull.frustumCulled + s.cull.occluded + s.cull.generalizedAway,
                  scene.objects().count());
        if (frame == 1) {
            EXPECT_FALSE(s.stillFrame) << "the first frame's visibility is not refined by a late phase";
            EXPECT_TRUE(ran(s, "hiz"));
            refined = s;
            continue;
        }
        EXPECT_TRUE(s.stillFrame) << "frame " << frame;
        EXPECT_FALSE(ran(s, "hiz")) << "frame " << frame;
        EXPECT_FALSE(ran(s, "cull_late")) << "frame " << frame;
        EXPECT_GT(s.cull.occluded, 0u) << "what was hidden stays hidden";
        EXPECT_LE(s.cull.faceDraws, refined.cull.faceDraws) << "the refined set, not the early guess";
        EXPECT_LE(s.cull.edgeDraws, refined.cull.edgeDraws);
        if (frame == 2) still = s;
        EXPECT_EQ(s.cull.faceDraws, still.cull.faceDraws) << "every still frame draws the same";
        EXPECT_EQ(s.cull.edgesDrawn, still.cull.edgesDrawn);
    }
    // Moving on: both phases again, and the picture the unculled renderer draws.
    cam.eye += (cam.target - cam.eye) * 0.05f;
    const render::FrameStats moved = with.renderOffscreen(target, scene, cam, style);
    EXPECT_FALSE(moved.stillFrame);
    EXPECT_TRUE(ran(moved, "hiz"));
    const auto movedImage = target.read();
    without.renderOffscreen(target, scene, cam, style);
    EXPECT_EQ(differingPixels(movedImage, target.read()), 0u);
    // Turned off, a still camera runs both phases every frame.
    with.settings().stillReuse = false;
    for (int frame = 0; frame < 2; ++frame) EXPECT_FALSE(with.renderOffscreen(target, scene, cam, style).stillFrame);
}

}  // namespace
