// Streaming beyond memory (issue 15; stream/tile_streamer.hpp; validation
// on): a synthetic city written as a tileset and streamed tile by tile
// into fixed GPU pools. Settled, a view renders as the whole load of the
// same tileset does; under a quarter of the city's size as the GPU budget
// the scene never exceeds it, tiles are evicted and loaded again along a
// camera path, no frame waits for the loader, and once the camera stops
// the frame equals the one a budget for everything settles to. Missing
// content is a warning naming the tile, and budgets too small to start
// are one-line errors.
#include "city/generator.hpp"
#include "core/error.hpp"
#include "models/city_tileset.hpp"
#include "models/model.hpp"
#include "models/tileset_export.hpp"
#include "models/tileset_stream.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"
#include "render/tile_content.hpp"
#include "small_city.hpp"
#include "stream/tile_streamer.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <unistd.h>
#include <fstream>

namespace fs = std::filesystem;
using namespace vedute;

namespace {

constexpr uint32_t kW = 320, kH = 240;

class TileStreaming : public test::GpuTest {};

// A city written as a tileset once per test process.
std::string writtenTileset(const char* name, uint32_t buildings, uint32_t perTile) {
    // Per process: ctest runs this file's tests in processes of their own, side by side.
    const fs::path dir = fs::temp_directory_path() / (std::string(name) + "_" + std::to_string(::getpid()));
    if (!fs::exists(dir / "tileset.json")) {
        fs::remove_all(dir);
        const city::City c = test::generatedCity(buildings, 5);
        models::TilesetExportOptions opts;
        opts.maxObjectsPerTile = perTile;
        models::writeCityTileset((dir / "tileset.json").string(), c, opts);
    }
    return (dir / "tileset.json").string();
}

// A copy of the small city's tileset to change (this process's own folder).
fs::path copyOfSmallTileset(const std::string& name) {
    const std::string src = writtenTileset("vedute_stream_small", 1500, 60);
    const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(fs::path(src).parent_path(), dir, fs::copy_options::recursive);
    return dir;
}

// How many of two images' pixels differ by more than `levels` (of 255, linear) in some channel.
size_t pixelsDiffering(const image::ImageRGBA& a, const image::ImageRGBA& b, int levels) {
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    size_t n = 0;
    for (size_t i = 0; i + 3 < std::min(a.pixels.size(), b.pixels.size()); i += 4) {
        bool differs = false;
        for (size_t c = 0; c < 3; ++c)
            differs |= std::abs(std::lround(a.pixels[i + c] * 255.0f) - std::lround(b.pixels[i + c] * 255.0f)) > levels;
        n += differs;
    }
    return n;
}

render::Style streamingStyle() {
    render::Style s = render::loadStyle(render::kDefaultStyle);
    s.fog.enabled = false;
    return s;
}

render::Camera obliqueOf(glm::vec3 lo, glm::vec3 hi) {
    render::Camera cam = render::presetCamera(render::CameraPreset::Oblique, render::framingOfBox(lo, hi),
                                              float(kW) / float(kH));
    render::fitClipPlanes(cam, render::framingOfBox(lo, hi));
    return cam;
}

struct Streamed {
    std::unique_ptr<stream::TileStreamer> streamer;
    render::OffscreenTarget target;
    render::Renderer renderer;
    Streamed(vk::Context& ctx, const std::string& path, const stream::StreamBudgets& b)
        : streamer(std::make_unique<stream::TileStreamer>(ctx, models::openStreamedTileset(path, {}), b,
                                                           models::LoadOptions{})),
          target(ctx, kW, kH, VK_SAMPLE_COUNT_1_BIT), renderer(ctx, target.formats()) {}
    bool settle(const render::Camera& cam) {
        return streamer->settle(cam, kW, kH, render::kDefaultMaxScreenSpaceError, [&] { renderer.finish(); }, 120.0);
    }
    image::ImageRGBA render(const render::Camera& cam, const render::Style& style) {
        renderer.renderOffscreen(target, streamer->scene(), cam, style);
        return target.read();
    }
};

}  // namespace

TEST_F(TileStreaming, SettledItRendersAsTheWholeLoadOfTheTileset) {
    vk::Context& ctx = test::gpu();
    const std::string path = writtenTileset("vedute_stream_small", 1500, 60);
    models::LoadOptions lod;
    lod.tileLod = true;
    const models::LoadedModel whole = models::loadModel(path, lod);
    stream::StreamBudgets budgets;
    budgets.gpuBytes = 256ull << 20;
    Streamed s(ctx, path, budgets);
    // The two frames' origins (both in the tileset's own coordinates here).
    const glm::vec3 shift = glm::vec3(whole.origin - s.streamer->tileset().origin);
    const render::Style style = streamingStyle();
    for (render::CameraPreset preset : {render::CameraPreset::Oblique, render::CameraPreset::Street}) {
        render::Camera cam = render::presetCamera(preset, render::framingOfBox(whole.mesh.boundsMin, whole.mesh.boundsMax),
                                                  float(kW) / float(kH));
        render::fitClipPlanes(cam, render::framingOfBox(whole.mesh.boundsMin, whole.mesh.boundsMax));
        render::Camera streamedCam = cam;
        streamedCam.eye += shift, streamedCam.target += shift;
        ASSERT_TRUE(s.settle(streamedCam)) << "settles within two minutes";
        const stream::StreamStats st = s.streamer->stats();
        EXPECT_EQ(st.refused, 0u);
        EXPECT_EQ(st.failed, 0u);
        EXPECT_GT(st.resident, 1u);
        const image::ImageRGBA streamed = s.render(streamedCam, style);
        const image::ImageRGBA reference = test::renderMesh(whole.mesh, cam, style, kW, kH);
        // The frames' origins differ by float rounding of the same double
        // positions, and stroke jitter is seeded per tile when streamed: a
        // few stroke pixels move.
        const size_t differ = pixelsDiffering(streamed, reference, 24);
        EXPECT_LE(differ, size_t(kW) * kH * 3 / 100) << render::cameraPresetName(preset) << ": " << differ << " pixels";
        render::Style noStrokes = style;
        noStrokes.edges.enabled = false;
        const size_t facesDiffer = pixelsDiffering(s.render(streamedCam, noStrokes),
                                                   test::renderMesh(whole.mesh, cam, noStrokes, kW, kH), 8);
        EXPECT_LE(facesDiffer, size_t(kW) * kH / 200) << "faces and shadows: " << facesDiffer << " pixels";
    }
}

TEST_F(TileStreaming, UnderAQuarterBudgetNoFrameWaitsAndTheSettledFrameMatchesTheFullBudget) {
    vk::Context& ctx = test::gpu();
    const char* env = std::getenv("VEDUTE_STREAM_TEST_BUILDINGS");  // the 200k by default
    const uint32_t buildings = env ? uint32_t(std::strtoul(env, nullptr, 10)) : 200000u;
    const std::string path = writtenTileset(("vedute_stream_" + std::to_string(buildings)).c_str(), buildings, 1000);
    // The whole city's size in the pools: every tile placed under a budget that holds them all.
    const models::StreamedTileset ts = models::openStreamedTileset(path, {});
    stream::StreamBudgets everything;
    everything.gpuBytes = 1536ull << 20;  // within lavapipe's 2 GiB heap
    Streamed full(ctx, path, everything);
    render::Camera top = render::presetCamera(render::CameraPreset::Top, render::framingOfBox(ts.boundsMin, ts.boundsMax),
                                              float(kW) / float(kH));
    render::fitClipPlanes(top, render::framingOfBox(ts.boundsMin, ts.boundsMax));
    // Every tile wanted: no screen-space error is small enough to stop refining.
    ASSERT_TRUE(full.streamer->settle(top, kW, kH, 0.0f, [&] { full.renderer.finish(); }, 600.0));
    const uint64_t cityBytes = full.streamer->stats().gpuBytesUsed;
    ASSERT_GT(cityBytes, 0u);

    stream::StreamBudgets quarter;
    quarter.gpuBytes = cityBytes / 4;
    quarter.hostBytes = 512ull << 20;
    Streamed s(ctx, path, quarter);
    const render::Style style = streamingStyle();
    // Along the city at street level, then across it: tiles come and go.
    const glm::vec3 lo = ts.boundsMin, hi = ts.boundsMax;
    uint32_t waited = 0, frames = 0;
    uint64_t evicted = 0;
    for (int k = 0; k <= 96; ++k) {
        // Along x at 30 % of y, up y at 90 % of x, back along x at 90 % of y.
        const int leg = std::min(k / 32, 2);
        const float t = std::min(float(k - 32 * leg) / 32.0f, 1.0f);
        const float x = leg == 0 ? 0.1f + 0.8f * t : leg == 1 ? 0.9f : 0.9f - 0.8f * t;
        const float y = leg == 0 ? 0.3f : leg == 1 ? 0.3f + 0.6f * t : 0.9f;
        const glm::vec3 look[3] = {{60.0f, 200.0f, -25.0f}, {-200.0f, 60.0f, -25.0f}, {-60.0f, -200.0f, -25.0f}};
        render::Camera cam;
        cam.eye = {lo.x + (hi.x - lo.x) * x, lo.y + (hi.y - lo.y) * y, 40.0f};
        cam.target = cam.eye + look[leg];
        cam.fovYDeg = 60.0f;
        cam.nearPlane = 1.0f;
        cam.farPlane = 20000.0f;
        const stream::StreamUpdate u =
            s.streamer->update(cam, kW, kH, render::kDefaultMaxScreenSpaceError, [&] { s.renderer.finish(); });
        waited += u.waited;
        evicted += u.evicted;
        EXPECT_LE(s.streamer->scene().bytes(), quarter.gpuBytes) << "frame " << k;
        EXPECT_LE(s.streamer->stats().hostBytes, quarter.hostBytes) << "frame " << k;
        s.render(cam, style);
        ++frames;
    }
    EXPECT_EQ(waited, 0u) << "frames that waited on the loader";
    const stream::StreamStats st = s.streamer->stats();
    EXPECT_GT(st.placedTotal, 4u);
    EXPECT_GT(evicted, 0u) << "a quarter of the city cannot hold the whole path";

    // Stopped where the view's tiles fit (a 1.5 km far plane, as fog would
    // have it): it settles, and renders as the scene that holds everything does.
    render::Camera stop;
    stop.eye = {lo.x + (hi.x - lo.x) * 0.5f, lo.y + (hi.y - lo.y) * 0.3f, 40.0f};
    stop.target = stop.eye + glm::vec3(60.0f, 200.0f, -25.0f);
    stop.fovYDeg = 60.0f;
    stop.farPlane = 1500.0f;
    ASSERT_TRUE(s.settle(stop));
    ASSERT_TRUE(full.settle(stop));
    EXPECT_EQ(s.streamer->stats().refused, 0u) << "the stopped view fits the budget";
    EXPECT_EQ(s.streamer->stats().sseScale, 1.0f);
    const image::ImageRGBA stopped = s.render(stop, style), whole = full.render(stop, style);
    // The same tiles, drawn in their pools' order: blended strokes where
    // they overlap may differ by a few levels, nothing more.
    const size_t differ = pixelsDiffering(stopped, whole, 0);
    EXPECT_EQ(pixelsDiffering(stopped, whole, 8), 0u) << "same tiles, same pixels";
    EXPECT_LE(differ, size_t(kW) * kH / 200);
    // Where the view wants more than the budget holds (20 km of it), the
    // frame keeps coarser tiles: counted, and reported.
    render::Camera wide = stop;
    wide.farPlane = 20000.0f;
    ASSERT_TRUE(s.settle(wide));
    ASSERT_TRUE(full.settle(wide));
    const uint32_t refused = s.streamer->stats().refused;
    const float sseScale = s.streamer->stats().sseScale;
    const size_t coarser = pixelsDiffering(s.render(wide, style), full.render(wide, style), 8);
    if (refused == 0 && sseScale == 1.0f) {
        EXPECT_EQ(coarser, 0u);
    }
    std::cout << "[ stream   ] " << buildings << " buildings, budget " << (quarter.gpuBytes >> 20) << " of "
              << (cityBytes >> 20) << " MiB: " << frames << " frames, " << st.placedTotal << " placed, " << evicted
              << " evicted, " << differ << " pixels differ (none by more than 8 levels) at the stop; the 20 km view: "
              << refused << " tiles held coarser, screen-space error x" << sseScale << ", " << coarser << " of " << kW * kH << " pixels differ by more than 8 levels\n";
    EXPECT_LE(s.streamer->scene().bytes(), quarter.gpuBytes);
    std::error_code ec;
    fs::remove_all(fs::path(path).parent_path(), ec);  // hundreds of MB: not left in /tmp
}

TEST_F(TileStreaming, MissingContentIsAWarningNamingTheTileAndTheRestDraws) {
    vk::Context& ctx = test::gpu();
    const fs::path dir = copyOfSmallTileset("vedute_stream_missing");
    const models::StreamedTileset ts = models::openStreamedTileset((dir / "tileset.json").string(), {});
    uint32_t leaf = 0;
    for (uint32_t t = 0; t < ts.tiles.size(); ++t)
        if (ts.tiles[t].childCount == 0 && !ts.contents[t].empty()) leaf = t;
    ASSERT_GT(leaf, 0u);
    fs::remove(ts.contents[leaf][0]);
    Streamed s(ctx, (dir / "tileset.json").string(), {});
    const render::Camera cam = obliqueOf(ts.boundsMin, ts.boundsMax);
    ASSERT_TRUE(s.streamer->settle(cam, kW, kH, 0.0f, [&] { s.renderer.finish(); }, 120.0));
    const stream::StreamStats st = s.streamer->stats();
    EXPECT_EQ(st.failed, 1u);
    EXPECT_EQ(st.resident, st.wanted) << "every other wanted tile is in (the failed one counts as empty)";
    EXPECT_EQ(st.missing, 0u);
    bool named = false;
    for (const std::string& w : s.streamer->takeWarnings()) named |= w.find(ts.names[leaf]) != std::string::npos;
    EXPECT_TRUE(named) << "the warning names the tile";
}

TEST_F(TileStreaming, BudgetsTooSmallToStartAreOneLineErrors) {
    vk::Context& ctx = test::gpu();
    const std::string path = writtenTileset("vedute_stream_small", 1500, 60);
    stream::StreamBudgets tiny;
    tiny.gpuBytes = 4096;
    try {
        stream::TileStreamer s(ctx, models::openStreamedTileset(path, {}), tiny, {});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("GPU budget"), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
    stream::StreamBudgets noHost;
    noHost.hostBytes = 16;
    EXPECT_THROW(stream::TileStreamer(ctx, models::openStreamedTileset(path, {}), noHost, {}), Error);
    stream::StreamBudgets pastTheDevice;
    pastTheDevice.gpuBytes = 1ull << 50;
    EXPECT_THROW(stream::TileStreamer(ctx, models::openStreamedTileset(path, {}), pastTheDevice, {}), Error);
}

TEST_F(TileStreaming, AViewLargerThanTheBudgetWantsCoarserTilesUntilItFits) {
    vk::Context& ctx = test::gpu();
    const std::string path = writtenTileset("vedute_stream_small", 1500, 60);
    stream::StreamBudgets everything;
    everything.gpuBytes = 256ull << 20;
    Streamed full(ctx, path, everything);
    const models::StreamedTileset& ts = full.streamer->tileset();
    const render::Camera cam = obliqueOf(ts.boundsMin, ts.boundsMax);
    ASSERT_TRUE(full.streamer->settle(cam, kW, kH, 0.0f, [&] { full.renderer.finish(); }, 120.0));
    const uint64_t cityBytes = full.streamer->stats().gpuBytesUsed;
    ASSERT_TRUE(full.settle(cam));
    const uint32_t wantedFine = full.streamer->stats().wanted;
    // An eighth of the city, for a view that wants about half its tiles at 16 px.
    stream::StreamBudgets eighth;
    eighth.gpuBytes = cityBytes / 8 + (1u << 20);
    Streamed s(ctx, path, eighth);
    ASSERT_TRUE(s.settle(cam));
    const stream::StreamStats st = s.streamer->stats();
    EXPECT_GT(st.sseScale, 1.0f) << "coarser everywhere";
    EXPECT_EQ(st.missing, 0u) << "every tile the coarser view wants is in: no holes of refused tiles";
    EXPECT_LT(st.wanted, wantedFine);
    EXPECT_LE(s.streamer->scene().bytes(), eighth.gpuBytes);
    EXPECT_GT(st.resident, 1u);
}

// The shared 3D BAG tileset (implicit tiling, tiles without content, some
// content files missing), streamed: it settles with the missing files
// warned about, and renders as its every-level load does, the camera
// carried between the two east-north-up frames through ECEF.
TEST_F(TileStreaming, The3dBagTilesetStreamsAsItsWholeLoadRenders) {
    VEDUTE_REQUIRE_DATA("city-gltf-3dbag-sibbe/tileset.json");
    vk::Context& ctx = test::gpu();
    models::LoadOptions lod;
    lod.tileLod = true;
    const models::LoadedModel whole = models::loadModel(file, lod);
    ASSERT_TRUE(whole.geoFrame.geocentric);
    Streamed s(ctx, file, {});
    const models::StreamedTileset& ts = s.streamer->tileset();
    ASSERT_TRUE(ts.geoFrame.geocentric);
    size_t withoutContent = 0;
    for (const auto& c : ts.contents) withoutContent += c.empty();
    EXPECT_GT(withoutContent, 0u) << "precondition: tiles without content on the way down";
    const glm::dmat4 wholeToStreamed = ts.geoFrame.ecefToLocal * whole.geoFrame.localToEcef;
    auto carry = [&](glm::vec3 p) { return glm::vec3(wholeToStreamed * glm::dvec4(glm::dvec3(p), 1.0)); };
    const render::Style style = streamingStyle();
    render::Style noStrokes = style;
    noStrokes.edges.enabled = false;
    for (render::CameraPreset preset : {render::CameraPreset::Oblique, render::CameraPreset::Birdseye}) {
        const render::Framing f = render::framingOfBox(whole.mesh.boundsMin, whole.mesh.boundsMax);
        render::Camera cam = render::presetCamera(preset, f, float(kW) / float(kH));
        render::fitClipPlanes(cam, f);
        render::Camera streamedCam = cam;
        streamedCam.eye = carry(cam.eye);
        streamedCam.target = carry(cam.target);
        streamedCam.up = glm::normalize(carry(cam.eye + cam.up) - streamedCam.eye);
        ASSERT_TRUE(s.settle(streamedCam));
        const stream::StreamStats st = s.streamer->stats();
        EXPECT_GT(st.failed, 0u) << "the set's missing content files";
        EXPECT_EQ(st.missing, 0u);
        const size_t differ = pixelsDiffering(s.render(streamedCam, noStrokes),
                                              test::renderMesh(whole.mesh, cam, noStrokes, kW, kH), 8);
        EXPECT_LE(differ, size_t(kW) * kH / 100) << render::cameraPresetName(preset) << ": " << differ << " pixels";
    }
    // Close to one leaf, the rest of the set out of view: the tiles without
    // content above it refine past their out-of-view children (nothing of
    // those is seen), so the leaf is drawn, not a hole.
    uint32_t leaf = 0;
    for (uint32_t t = 1; t < ts.tiles.size(); ++t)
        if (ts.tiles[t].childCount == 0 && !ts.contents[t].empty() && ts.tiles[t].radius > 20.0f &&
            fs::exists(ts.contents[t][0]))
            leaf = t;
    ASSERT_GT(leaf, 0u);
    render::Camera near;
    near.target = ts.tiles[leaf].centre;
    near.eye = near.target + glm::vec3(0.0f, -0.6f, 0.8f) * ts.tiles[leaf].radius;
    near.fovYDeg = 30.0f;
    near.nearPlane = 0.5f;
    near.farPlane = 4.0f * ts.tiles[leaf].radius;
    ASSERT_TRUE(s.settle(near));
    const glm::dmat4 streamedToWhole = glm::inverse(wholeToStreamed);
    auto back = [&](glm::vec3 p) { return glm::vec3(streamedToWhole * glm::dvec4(glm::dvec3(p), 1.0)); };
    render::Camera wholeNear = near;
    wholeNear.eye = back(near.eye);
    wholeNear.target = back(near.target);
    wholeNear.up = glm::normalize(back(near.eye + near.up) - wholeNear.eye);
    const image::ImageRGBA streamedNear = s.render(near, noStrokes);
    const image::ImageRGBA wholeNearImage = test::renderMesh(whole.mesh, wholeNear, noStrokes, kW, kH);
    EXPECT_LE(pixelsDiffering(streamedNear, wholeNearImage, 8), size_t(kW) * kH / 100) << "near leaf " << leaf;
    image::ImageRGBA blank = streamedNear;
    for (size_t i = 0; i < blank.pixels.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) blank.pixels[i + c] = streamedNear.pixels[c];  // the corner's colour everywhere
    EXPECT_GT(pixelsDiffering(streamedNear, blank, 8), size_t(kW) * kH / 20) << "the leaf is drawn";

    bool named = false;
    for (const std::string& w : s.streamer->takeWarnings()) named |= w.find("no such file") != std::string::npos;
    EXPECT_TRUE(named) << "missing content is a warning";
}

// Each child of the first tile with several wrapped in a tile without content (as a deep
// quadtree's upper levels are: the 10M city's first five): a view of one
// corner must refine the root past the wrappers out of view, or nothing
// but the root is drawn.
TEST_F(TileStreaming, EmptyTilesOutOfViewDoNotHoldTheRootBack) {
    vk::Context& ctx = test::gpu();
    const fs::path dir = copyOfSmallTileset("vedute_stream_wrapped");
    nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "tileset.json"));
    nlohmann::json* node = &j["root"];  // down to the first tile with several children
    while (node->contains("children") && (*node)["children"].size() == 1) node = &(*node)["children"][0];
    nlohmann::json& children = (*node)["children"];
    ASSERT_GE(children.size(), 2u);
    for (nlohmann::json& c : children) {
        nlohmann::json wrapper = {{"boundingVolume", c["boundingVolume"]}, {"geometricError", c["geometricError"]},
                                  {"refine", "REPLACE"}, {"children", nlohmann::json::array({c})}};
        c = wrapper;
    }
    std::ofstream(dir / "tileset.json") << j.dump();
    const std::string path = (dir / "tileset.json").string();
    models::LoadOptions lod;
    lod.tileLod = true;
    const models::LoadedModel whole = models::loadModel(path, lod);
    Streamed s(ctx, path, {});
    const glm::vec3 shift = glm::vec3(whole.origin - s.streamer->tileset().origin);
    // Low over one corner, looking into it.
    const glm::vec3 lo = whole.mesh.boundsMin, hi = whole.mesh.boundsMax;
    render::Camera cam;
    cam.eye = {lo.x + 0.1f * (hi.x - lo.x), lo.y + 0.1f * (hi.y - lo.y), 60.0f};
    cam.target = {lo.x + 0.2f * (hi.x - lo.x), lo.y + 0.2f * (hi.y - lo.y), 0.0f};
    cam.fovYDeg = 50.0f;
    cam.farPlane = 0.3f * glm::length(hi - lo);
    render::Camera streamedCam = cam;
    streamedCam.eye += shift, streamedCam.target += shift;
    ASSERT_TRUE(s.settle(streamedCam));
    render::Style style = streamingStyle();
    style.edges.enabled = false;
    const size_t differ =
        pixelsDiffering(s.render(streamedCam, style), test::renderMesh(whole.mesh, cam, style, kW, kH), 8);
    EXPECT_LE(differ, size_t(kW) * kH / 100) << differ << " pixels";
    EXPECT_LT(s.streamer->stats().wanted, s.streamer->stats().resident + 1);
}

// What the files say of a placed object (the viewer's selection window),
// kept when asked: by the identity picking returns, the name and attributes
// of that object in its tile's own load, counted in the host bytes.
TEST_F(TileStreaming, APlacedObjectIsNamedAsItsTilesFileNamesIt) {
    vk::Context& ctx = test::gpu();
    const std::string path = writtenTileset("vedute_stream_small", 1500, 60);
    stream::StreamBudgets keep;
    keep.keepObjectFacts = true;
    Streamed s(ctx, path, keep), plain(ctx, path, {});
    const models::StreamedTileset& ts = s.streamer->tileset();
    const render::Camera cam = obliqueOf(ts.boundsMin, ts.boundsMax);
    ASSERT_TRUE(s.settle(cam));
    ASSERT_TRUE(plain.settle(cam));
    const render::ScenePools& pools = *s.streamer->scene().pools();
    size_t checked = 0;
    for (uint32_t t = 0; t < ts.tiles.size(); ++t) {
        const render::TileRanges* r = pools.rangesOf(t);
        if (!r) continue;
        const models::LoadedModel own = models::loadStreamedTile(ts, t, {});
        for (uint32_t k = 0; k < own.objectNames.size(); k += 7) {
            const std::optional<stream::StreamedObject> o = s.streamer->object(uint32_t(r->firstRecord + k));
            ASSERT_TRUE(o) << "tile " << t << " object " << k;
            EXPECT_EQ(o->tile, t);
            EXPECT_EQ(o->index, k);
            EXPECT_EQ(o->tileName, ts.names[t]);
            EXPECT_EQ(o->name, own.objectNames[k]);
            const auto expected = own.attributes.of(k);
            ASSERT_EQ(o->attributes.size(), expected.size()) << o->name;
            ASSERT_FALSE(expected.empty());
            for (size_t e = 0; e < expected.size(); ++e) {
                EXPECT_EQ(o->attributes[e].key, expected[e].key);
                EXPECT_EQ(o->attributes[e].value, expected[e].value);
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 20u);
    // Without facts: the object is found, unnamed; the facts' bytes are the difference in host bytes.
    const render::TileRanges* first = nullptr;
    uint32_t firstTile = 0;
    for (uint32_t t = 0; t < ts.tiles.size() && !first; ++t)
        if ((first = plain.streamer->scene().pools()->rangesOf(t))) firstTile = t;
    ASSERT_TRUE(first);
    const std::optional<stream::StreamedObject> unnamed = plain.streamer->object(uint32_t(first->firstRecord));
    ASSERT_TRUE(unnamed);
    EXPECT_EQ(unnamed->tile, firstTile);
    EXPECT_TRUE(unnamed->name.empty());
    EXPECT_GT(s.streamer->stats().hostBytes, plain.streamer->stats().hostBytes);
    EXPECT_FALSE(s.streamer->object(uint32_t(pools.capacity().records + 5))) << "no record there";
}

// The placed tiles' facts take at most a quarter of the loaders' host
// budget: under a budget that holds a few tiles' facts, the least recently
// wanted are dropped (their objects unnamed), the bytes given back, and
// streaming still settles (facts that were never freed held it back).
TEST_F(TileStreaming, ObjectFactsPastAQuarterOfTheHostBudgetAreDroppedAndStreamingGoesOn) {
    vk::Context& ctx = test::gpu();
    const std::string path = writtenTileset("vedute_stream_small", 1500, 60);
    const models::StreamedTileset ts = models::openStreamedTileset(path, {});
    stream::StreamBudgets all;
    all.keepObjectFacts = true;
    Streamed measure(ctx, path, all);
    const render::Camera cam = obliqueOf(ts.boundsMin, ts.boundsMax);
    ASSERT_TRUE(measure.settle(cam));
    const uint64_t factsBytes = measure.streamer->stats().hostBytes - ts.hostBytes();
    ASSERT_GT(factsBytes, 0u);
    // Room for the tiles while they load, and a quarter of it less than the facts.
    stream::StreamBudgets small = all;
    uint64_t largestTile = 0;
    for (uint32_t t = 0; t < ts.tiles.size(); ++t)
        if (!ts.contents[t].empty()) largestTile = std::max(largestTile, render::prepareTile(models::loadStreamedTile(ts, t, {}).mesh, t).hostBytes());
    small.hostBytes = ts.hostBytes() + std::max(2 * largestTile, 2 * factsBytes);
    ASSERT_LT((small.hostBytes - ts.hostBytes()) / 4, factsBytes);
    Streamed s(ctx, path, small);
    ASSERT_TRUE(s.settle(cam)) << "the facts do not hold the loaders back";
    EXPECT_LE(s.streamer->stats().hostBytes - ts.hostBytes(), (small.hostBytes - ts.hostBytes()) / 4)
        << "nothing waiting: only the facts kept, a quarter of the budget at most";
    const render::ScenePools& pools = *s.streamer->scene().pools();
    uint32_t named = 0, unnamed = 0;
    for (uint32_t t = 0; t < ts.tiles.size(); ++t)
        if (const render::TileRanges* r = pools.rangesOf(t)) {
            const std::optional<stream::StreamedObject> o = s.streamer->object(uint32_t(r->firstRecord));
            ASSERT_TRUE(o);
            (o->name.empty() ? unnamed : named) += 1;
        }
    EXPECT_GT(named, 0u);
    EXPECT_GT(unnamed, 0u) << "some tiles' facts dropped";
}
