// Tileset level of detail on the GPU (issue 15, render/tile_selection.hpp;
// validation on): a city written as a tileset (an ADD root with the ground,
// REPLACE inner tiles with the generalized blocks, leaves with the
// buildings) and loaded by level. The cull pass's tile selection equals the
// CPU reference on random cameras (tiles and per-object LOD words); near a
// leaf its objects are drawn and its parent's not, far away only the root;
// an ADD tile keeps its content under its children's; a child marked not
// resident leaves its parent standing in for it; and a near view renders as
// the finest-level load does.
#include "image/image_io.hpp"
#include "models/model.hpp"
#include "models/tileset_export.hpp"
#include "render/camera.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/object_buffer.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"
#include "render/tile_selection.hpp"
#include "small_city.hpp"
#include "test_random.hpp"
#include "test_support.hpp"
#include "vk/buffer.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace vedute;

namespace {

struct Levels {
    models::LoadedModel finest, all;  // the finest-level load, and every level
};

const Levels& writtenCity() {
    static const Levels l = [] {
        const city::City c = test::generatedCity(300, 3);
        const city::CityMesh mesh = city::meshCity(c);
        const fs::path dir = fs::temp_directory_path() / ("vedute_tileset_lod_render_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        models::TilesetExportOptions opts;
        opts.maxObjectsPerTile = 60;
        models::writeTileset((dir / "tileset.json").string(), mesh, glm::dvec3(0.0), {}, {}, opts);
        models::LoadOptions o;
        Levels out;
        out.finest = models::loadModel((dir / "tileset.json").string(), o);
        o.tileLod = true;
        out.all = models::loadModel((dir / "tileset.json").string(), o);
        return out;
    }();
    return l;
}

class TilesetLod : public test::GpuTest {};

constexpr uint32_t kW = 480, kH = 320;

// Per record, whether the cull pass drew its faces (OBJECT_LOD_FACES).
std::vector<bool> drawnFaces(vk::Context& ctx, render::CullPass& pass, const gpu::CullUniforms& u, uint32_t records) {
    vk::Buffer copy(ctx, VkDeviceSize(records) * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "lod copy");
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        pass.record(cmd, 0, u);
        pass.copyObjectLod(cmd, 0, copy.get());
    });
    copy.invalidate();
    const auto* w = static_cast<const uint32_t*>(copy.mapped());
    std::vector<bool> out(records);
    for (uint32_t i = 0; i < records; ++i) out[i] = (w[i] & OBJECT_LOD_FACES) != 0;
    return out;
}

render::Camera randomCamera(test::Rng& r, glm::vec3 lo, glm::vec3 hi) {
    render::Camera cam;
    cam.orthographic = r.next() < 0.15f;
    const float reach = r.next() < 0.5f ? 200.0f : 3000.0f;  // near and far views
    cam.eye = {r.range(lo.x - reach, hi.x + reach), r.range(lo.y - reach, hi.y + reach), r.range(2.0f, reach)};
    cam.target = {r.range(lo.x, hi.x), r.range(lo.y, hi.y), r.range(0.0f, 30.0f)};
    if (glm::length(cam.target - cam.eye) < 5.0f) cam.target += glm::vec3(50, 0, 0);
    cam.fovYDeg = r.range(20.0f, 90.0f);
    cam.orthoHeight = r.range(50.0f, 3000.0f);
    cam.nearPlane = cam.orthographic ? -5000.0f : r.range(0.3f, 5.0f);
    cam.farPlane = r.range(500.0f, 8000.0f);
    return cam;
}

TEST_F(TilesetLod, GpuSelectionMatchesTheCpuReferenceOnRandomCameras) {
    vk::Context& ctx = test::gpu();
    const city::CityMesh& mesh = writtenCity().all.mesh;
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    ASSERT_EQ(pass.tileCount(), mesh.tiles.size());
    const std::vector<gpu::GpuObject> records = render::objectRecords(mesh);
    const std::vector<gpu::GpuTile> tiles = render::tileRecords(mesh);
    test::Rng rng{4242};
    size_t tilesCompared = 0, objectsCompared = 0, skipped = 0, selectedTotal = 0, leftOutByTile = 0;
    for (int k = 0; k < 300; ++k) {
        const render::Camera cam = randomCamera(rng, mesh.boundsMin, mesh.boundsMax);
        gpu::CullUniforms u = render::cullUniforms(cam, kW, kH, render::EdgeLodStyle{}, scene.objects().count(), true,
                                                   k % 2 == 0);
        u.maxScreenSpaceError = rng.range(1.0f, 64.0f);
        const std::vector<bool> gpuDrawn = drawnFaces(ctx, pass, u, uint32_t(records.size()));
        const std::vector<uint32_t> gpuTiles = pass.tileSelection(0);
        const render::TileSelection cpu = render::selectTiles(tiles, u);
        bool anyBorderline = false;
        for (uint32_t t = 0; t < tiles.size(); ++t) {
            if (cpu.borderline[t]) {
                anyBorderline = true;
                continue;
            }
            ++tilesCompared;
            ASSERT_EQ(gpuTiles[t] != 0, cpu.selected[t] != 0) << "camera " << k << " tile " << t;
        }
        if (!anyBorderline) {
            EXPECT_EQ(pass.counts(0).tilesSelected, cpu.count) << "camera " << k;
        }
        selectedTotal += cpu.count;
        for (uint32_t i = 0; i < records.size(); ++i) {
            const render::CullResult r = render::cullRecord(records, i, u);
            const uint32_t t = records[i].tile;
            if (r.borderline || (t < tiles.size() && cpu.borderline[t])) {
                ++skipped;
                continue;
            }
            const bool byTile = t >= tiles.size() || cpu.selected[t];
            leftOutByTile += r.visible && !byTile;
            ++objectsCompared;
            ASSERT_EQ(gpuDrawn[i], r.visible && byTile) << "camera " << k << " record " << i << " tile " << t;
        }
    }
    EXPECT_GT(tilesCompared, 300u * tiles.size() * 9 / 10);
    EXPECT_GT(objectsCompared, 300u * records.size() * 9 / 10) << skipped << " borderline";
    EXPECT_GT(selectedTotal, 300u) << "tiles were selected";
    EXPECT_GT(leftOutByTile, 1000u) << "in-view objects were left out by their tiles";
}

// A leaf of the written tree and its parent (an inner tile with prisms).
struct LeafAndParent {
    uint32_t leaf = 0, parent = 0;
};
LeafAndParent leafWithPrismParent(const city::CityMesh& mesh) {
    for (uint32_t i = 0; i < mesh.tiles.size(); ++i) {
        const city::MeshTile& t = mesh.tiles[i];
        if (t.childCount == 0 && t.objectCount > 0 && t.parent != city::kNoTile && mesh.tiles[t.parent].objectCount > 0 &&
            mesh.tiles[t.parent].parent != city::kNoTile)
            return {i, t.parent};
    }
    ADD_FAILURE() << "no leaf under an inner tile with content";
    return {};
}

// Per object, whether it or one of its parts (a large object is drawn by parts) was drawn.
std::vector<bool> objectsDrawn(const city::CityMesh& mesh, const std::vector<bool>& records) {
    const std::vector<gpu::GpuObject> r = render::objectRecords(mesh);
    std::vector<bool> out(mesh.buildings.size(), false);
    for (size_t i = 0; i < r.size(); ++i)
        if (records[i]) out[r[i].identity] = true;
    return out;
}

// Objects of `tile` drawn.
std::pair<uint32_t, uint32_t> drawnOf(const city::CityMesh& mesh, uint32_t tile, const std::vector<bool>& records) {
    const std::vector<bool> drawn = objectsDrawn(mesh, records);
    const city::MeshTile& t = mesh.tiles[tile];
    uint32_t n = 0;
    for (uint32_t b = t.firstObject; b < t.firstObject + t.objectCount; ++b) n += drawn[b];
    return {n, t.objectCount};
}

// A camera 10 m above the leaf's centre looking at it (inside every ancestor's sphere).
render::Camera nearCamera(const city::MeshTile& leaf) {
    render::Camera cam;
    cam.eye = leaf.centre + glm::vec3(0.0f, -5.0f, 10.0f);
    cam.target = leaf.centre;
    cam.fovYDeg = 60.0f;
    cam.nearPlane = 0.5f;
    cam.farPlane = 5000.0f;
    return cam;
}

// No frustum test: what is drawn is what the tiles select.
gpu::CullUniforms unculled(const render::Camera& cam, const render::SceneBuffers& scene) {
    return render::cullUniforms(cam, kW, kH, render::EdgeLodStyle{}, scene.objects().count(), false);
}

TEST_F(TilesetLod, NearALeafItsObjectsReplaceItsParentsFarAwayOnlyTheRoot) {
    vk::Context& ctx = test::gpu();
    const city::CityMesh& mesh = writtenCity().all.mesh;
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const uint32_t n = scene.objects().count();
    const auto [leaf, parent] = leafWithPrismParent(mesh);
    const std::vector<bool> near = drawnFaces(ctx, pass, unculled(nearCamera(mesh.tiles[leaf]), scene), n);
    EXPECT_EQ(drawnOf(mesh, leaf, near).first, mesh.tiles[leaf].objectCount) << "the leaf's objects drawn";
    EXPECT_EQ(drawnOf(mesh, parent, near).first, 0u) << "its parent's prisms replaced (REPLACE)";
    EXPECT_EQ(drawnOf(mesh, 0, near).first, mesh.tiles[0].objectCount) << "the ADD root's ground stays";

    render::Camera far = nearCamera(mesh.tiles[leaf]);
    far.eye = mesh.tiles[0].centre + glm::vec3(0.0f, -1.0e5f, 1.0e5f);
    far.farPlane = 1.0e6f;
    const std::vector<bool> distant = drawnFaces(ctx, pass, unculled(far, scene), n);
    EXPECT_EQ(drawnOf(mesh, 0, distant).first, mesh.tiles[0].objectCount) << "the root drawn";
    const std::vector<bool> distantObjects = objectsDrawn(mesh, distant);
    uint32_t others = 0;
    for (uint32_t b = 0; b < mesh.buildings.size(); ++b) others += distantObjects[b] && mesh.buildings[b].tile != 0;
    EXPECT_EQ(others, 0u) << "nothing below the root 141 km away";
    EXPECT_EQ(pass.counts(0).tilesSelected, 1u);

    // Between the two: the parent drawn for its children where its error is below the threshold.
    gpu::CullUniforms mid = unculled(nearCamera(mesh.tiles[leaf]), scene);
    const city::MeshTile& p = mesh.tiles[parent];
    mid.eye = p.centre + glm::vec3(0.0f, 0.0f, p.radius + 1.0f);  // just outside its sphere
    mid.maxScreenSpaceError = p.geometricError * mid.pixelsPerMetre / 0.5f;  // its error at 1 m: below this
    const render::TileSelection cpu = render::selectTiles(render::tileRecords(mesh), mid);
    ASSERT_TRUE(cpu.selected[parent]) << "precondition: its ancestors refine at this eye";
    const std::vector<bool> between = drawnFaces(ctx, pass, mid, n);
    EXPECT_EQ(drawnOf(mesh, parent, between).first, p.objectCount) << "the parent stands for its children";
    EXPECT_EQ(drawnOf(mesh, leaf, between).first, 0u);
}

TEST_F(TilesetLod, AnAddTileKeepsItsContentUnderItsChildren) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh = writtenCity().all.mesh;
    const auto [leaf, parent] = leafWithPrismParent(mesh);
    mesh.tiles[parent].add = true;
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const std::vector<bool> near =
        drawnFaces(ctx, pass, unculled(nearCamera(mesh.tiles[leaf]), scene), scene.objects().count());
    EXPECT_EQ(drawnOf(mesh, leaf, near).first, mesh.tiles[leaf].objectCount);
    EXPECT_EQ(drawnOf(mesh, parent, near).first, mesh.tiles[parent].objectCount) << "ADD: the parent stays";
}

TEST_F(TilesetLod, AChildNotResidentLeavesItsParentStandingInForIt) {
    vk::Context& ctx = test::gpu();
    const city::CityMesh& mesh = writtenCity().all.mesh;
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const uint32_t n = scene.objects().count();
    const auto [leaf, parent] = leafWithPrismParent(mesh);
    const gpu::CullUniforms u = unculled(nearCamera(mesh.tiles[leaf]), scene);
    scene.setTileResident(ctx, leaf, false);
    const std::vector<bool> waiting = drawnFaces(ctx, pass, u, n);
    EXPECT_EQ(drawnOf(mesh, leaf, waiting).first, 0u) << "not loaded: not drawn";
    EXPECT_EQ(drawnOf(mesh, parent, waiting).first, mesh.tiles[parent].objectCount) << "its parent stands in";
    const city::MeshTile& p = mesh.tiles[parent];
    for (uint32_t c = p.firstChild; c < p.firstChild + p.childCount; ++c)
        EXPECT_EQ(drawnOf(mesh, c, waiting).first, 0u) << "sibling " << c << ": the parent covers it";
    // The CPU reference agrees, from the same flags.
    std::vector<gpu::GpuTile> tiles = render::tileRecords(mesh);
    tiles[leaf].flags &= ~TILE_FLAG_RESIDENT;
    const render::TileSelection cpu = render::selectTiles(tiles, u);
    EXPECT_TRUE(cpu.selected[parent] && !cpu.selected[leaf]);
    scene.setTileResident(ctx, leaf, true);
    const std::vector<bool> arrived = drawnFaces(ctx, pass, u, n);
    EXPECT_EQ(drawnOf(mesh, leaf, arrived).first, mesh.tiles[leaf].objectCount) << "loaded: drawn again";
    EXPECT_EQ(drawnOf(mesh, parent, arrived).first, 0u);
}

// Pixels whose colour differs by more than 2/255 in some channel.
size_t differingPixels(const image::ImageRGBA& a, const image::ImageRGBA& b) {
    size_t n = 0;
    for (size_t k = 0; k + 3 < a.pixels.size(); k += 4) {
        bool diff = false;
        for (int c = 0; c < 3; ++c) diff |= std::abs(a.pixels[k + c] - b.pixels[k + c]) > 2.0f / 255.0f;
        n += diff;
    }
    return n;
}

TEST_F(TilesetLod, ANearViewRendersAsTheFinestLevelLoad) {
    const Levels& l = writtenCity();
    const render::Framing f = render::framingOfBox(l.all.mesh.boundsMin, l.all.mesh.boundsMax);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, f, float(kW) / float(kH));
    // Precondition: every leaf selected at the default threshold.
    gpu::CullUniforms u = render::cullUniforms(cam, kW, kH, render::EdgeLodStyle{}, 1, false);
    const render::TileSelection sel = render::selectTiles(render::tileRecords(l.all.mesh), u);
    for (uint32_t t = 0; t < l.all.mesh.tiles.size(); ++t)
        if (l.all.mesh.tiles[t].childCount == 0) {
            ASSERT_TRUE(sel.selected[t]) << "leaf " << t << " at this view";
        }
    // Faces only: strokes are jittered by their object's number, which the two loads give differently.
    const render::Style s = test::testStyle();
    const image::ImageRGBA finest = test::renderMesh(l.finest.mesh, cam, s, kW, kH);
    const image::ImageRGBA byLevel = test::renderMesh(l.all.mesh, cam, s, kW, kH);
    const size_t diff = differingPixels(finest, byLevel);
    // The same faces at the same positions: measured 0 pixels apart; allowed 0.05% (rounding of the merge's origin).
    EXPECT_LE(diff, size_t(kW) * kH / 2000) << "pixels differing by more than 2/255";
}

image::ImageRGBA renderAtError(const city::CityMesh& mesh, const render::Camera& cam, float maxError) {
    vk::Context& ctx = test::gpu();
    render::SceneBuffers scene(ctx, mesh);
    render::OffscreenTarget target(ctx, kW, kH, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    renderer.settings().maxScreenSpaceError = maxError;
    renderer.renderOffscreen(target, scene, cam, test::testStyle());
    return target.read();
}

// The tree's upper tiles hold district boxes: a far view whose selection
// stops at the quadtree's root (the ADD root's one child) draws the city's
// blocks as boxes, covering about what the buildings cover (it drew the
// ground alone when the upper tiles were empty).
TEST_F(TilesetLod, AViewThatStopsAtTheTopTileDrawsItsDistricts) {
    const Levels& l = writtenCity();
    const city::CityMesh& mesh = l.all.mesh;
    ASSERT_GE(mesh.tiles.size(), 3u);
    ASSERT_EQ(mesh.tiles[0].childCount, 1u);
    ASSERT_GT(mesh.tiles[1].childCount, 0u) << "the quadtree's root is an inner tile";
    ASSERT_GT(mesh.tiles[1].objectCount, 0u) << "with districts";
    const render::Framing f = render::framingOfBox(mesh.boundsMin, mesh.boundsMax);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, f, float(kW) / float(kH));
    const std::vector<gpu::GpuTile> tiles = render::tileRecords(mesh);
    gpu::CullUniforms u = render::cullUniforms(cam, kW, kH, render::EdgeLodStyle{}, 1, false);
    // The thresholds at which the selection is the root alone, and the root over tile 1 alone.
    float rootOnly = 0.0f, topTile = 0.0f;
    for (float e = 1.0f; e < 1.0e6f && rootOnly == 0.0f; e *= 1.25f) {
        u.maxScreenSpaceError = e;
        const render::TileSelection sel = render::selectTiles(tiles, u);
        uint32_t below = 0;
        for (uint32_t t = 2; t < tiles.size(); ++t) below += sel.selected[t];
        if (sel.selected[1] && below == 0 && topTile == 0.0f) topTile = e;
        if (!sel.selected[1] && below == 0) rootOnly = e;
    }
    ASSERT_GT(topTile, 0.0f) << "some threshold selects tile 1 and nothing under it";
    ASSERT_GT(rootOnly, topTile * 1.3f) << "a range of thresholds, not one step";
    // Well inside each range, away from the thresholds' rounding.
    const float midTop = std::sqrt(topTile * rootOnly / 1.25f), farOut = 4.0f * rootOnly;
    u.maxScreenSpaceError = midTop;
    const render::TileSelection mid = render::selectTiles(tiles, u);
    ASSERT_TRUE(mid.selected[1] && mid.selected[0]);
    const image::ImageRGBA ground = renderAtError(mesh, cam, farOut);
    const image::ImageRGBA districts = renderAtError(mesh, cam, midTop);
    const image::ImageRGBA buildings = test::renderMesh(l.finest.mesh, cam, test::testStyle(), kW, kH);
    if (const char* dir = std::getenv("VEDUTE_TEST_IMAGES")) image::writeImage(std::string(dir) + "/districts.png", districts);
    const size_t byDistricts = differingPixels(ground, districts), byBuildings = differingPixels(ground, buildings);
    ASSERT_GT(byBuildings, size_t(kW) * kH / 20) << "precondition: the buildings cover part of the view";
    EXPECT_GT(byDistricts, byBuildings / 2) << byDistricts << " pixels by districts, " << byBuildings << " by buildings";
    EXPECT_LT(byDistricts, byBuildings * 2) << byDistricts << " pixels by districts, " << byBuildings << " by buildings";
}

}  // namespace
