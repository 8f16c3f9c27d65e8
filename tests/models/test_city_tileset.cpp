// A synthetic city written straight to a tileset, one tile meshed at a time
// (writeCityTileset, issue 15): the same objects as writeTileset of the
// whole city's mesh, and the same picture.
#include "models/city_tileset.hpp"
#include "models/model.hpp"
#include "small_city.hpp"
#include "test_support.hpp"

#include "render/camera.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;
using namespace vedute;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("vedute_city_tileset_" + name);
    fs::remove_all(d);
    return d;
}

std::multiset<std::string> namesOf(const models::LoadedModel& m) {
    return {m.objectNames.begin(), m.objectNames.end()};
}

size_t countPrefix(const models::LoadedModel& m, const std::string& prefix) {
    size_t n = 0;
    for (const auto& name : m.objectNames) n += name.rfind(prefix, 0) == 0;
    return n;
}

}  // namespace

TEST(CityTileset, ReadsBackAsTheWholeMeshsTilesetDoes) {
    const city::City c = test::generatedCity(700, 6);
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 50;
    for (bool implicit : {false, true}) {
        SCOPED_TRACE(implicit ? "implicit" : "explicit");
        opts.implicitTiling = implicit;
        const fs::path streamed = freshDir(implicit ? "streamed_i" : "streamed"), whole = freshDir("whole");
        size_t calls = 0, last = 0;
        opts.progress = [&](size_t done, size_t total) {
            ++calls;
            EXPECT_LE(done, total);
            last = done;
        };
        const auto s = models::writeCityTileset((streamed / "tileset.json").string(), c, opts);
        EXPECT_EQ(calls, s.contentFiles);
        EXPECT_EQ(last, s.contentFiles);
        opts.progress = {};
        const city::CityMesh mesh = city::meshCity(c);
        const auto w = models::writeTileset((whole / "tileset.json").string(), mesh, {}, {}, {}, opts);
        EXPECT_EQ(s.leafObjects, w.leafObjects);
        EXPECT_EQ(s.prisms, w.prisms);
        ASSERT_GE(s.depth, 2);

        const models::LoadedModel a = models::loadModel((streamed / "tileset.json").string());
        const models::LoadedModel b = models::loadModel((whole / "tileset.json").string());
        EXPECT_EQ(countPrefix(a, "building "), c.buildings.size()) << "every building once";
        EXPECT_EQ(namesOf(a), namesOf(b));
        EXPECT_EQ(a.mesh.indices.size(), b.mesh.indices.size());
        for (const auto& warning : a.warnings) ADD_FAILURE() << warning;
    }
}

namespace {
class CityTilesetRender : public vedute::test::GpuTest {};
}  // namespace

// The streamed tileset read back renders as the city's mesh rendered
// directly. Tolerance: 0.05 % of the pixels differ by more than 0.02 in a
// channel (as TilesetRoundTrip; measured on lavapipe: none).
TEST_F(CityTilesetRender, TheStreamedTilesetLooksLikeTheCity) {
    const city::City c = test::generatedCity(400, 9);
    const fs::path dir = freshDir("render");
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 40;
    models::writeCityTileset((dir / "tileset.json").string(), c, opts);
    const models::LoadedModel back = models::loadModel((dir / "tileset.json").string());
    const city::CityMesh mesh = city::meshCity(c);

    const render::Style style = test::testStyle();
    const uint32_t w = 240, h = 160;
    const render::Framing f = render::framingOfBox(mesh.boundsMin, mesh.boundsMax);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, f, float(w) / float(h));
    render::Camera camBack = cam;  // the read-back model's coordinates are relative to its own origin
    const glm::vec3 shift = glm::vec3(-back.origin);
    camBack.eye += shift;
    camBack.target += shift;
    const image::ImageRGBA a = test::renderMesh(mesh, cam, style, w, h);
    const image::ImageRGBA b = test::renderMesh(back.mesh, camBack, style, w, h);
    size_t differ = 0, sky = 0;
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        float d = 0.0f;
        for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.pixels[i * 4 + size_t(k)] - b.pixels[i * 4 + size_t(k)]));
        differ += d > 0.02f;
        const float* p = &a.pixels[i * 4];
        sky += std::abs(p[0] - style.sky.r) + std::abs(p[1] - style.sky.g) + std::abs(p[2] - style.sky.b) <= 0.01f;
    }
    EXPECT_LT(sky, size_t(w) * h * 3 / 4) << "the city fills the view";
    EXPECT_LE(differ, size_t(w) * h / 2000) << differ << " pixels differ";
}
