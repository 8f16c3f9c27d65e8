// Every real city file of the test data loads and renders (validation on)
// to a frame that is not blank and that carries strokes: the image with
// edges differs clearly from the same frame without them.
#include "test_support.hpp"

#include "models/model.hpp"
#include "render/style_file.hpp"
#include "render/camera.hpp"

#include <filesystem>

using namespace vedute;

namespace {

class RealCities : public test::GpuTest {};

TEST_F(RealCities, LoadAndRenderWithEdges) {
    auto data = test::testDataDir();
    if (!data) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const std::string files[] = {
        "/cityjson-cjio-testdata/delft.json",
        "/cityjson-3dbag-samples/cjseq/3dbag_b2.city.jsonl",
        "/osm-buildings/hamburg_hagenbeck.osm",
        "/osm-buildings/singapore_sample-buildings.osm",
        "/city-gltf-cityjson2gltf/delft/delft.gltf",
        "/city-gltf-cityjson2gltf/rdam/3-20-DELFSHAVEN.gltf",
        // Not here: DH_01_subs (nine buildings scattered over 400 m: a speck
        // from above) and the 3D BAG tiles (unlevelled until the tileset's
        // root transform is applied, which needs 3D Tiles support).
    };
    int rendered = 0;
    for (const std::string& rel : files) {
        const std::string path = *data + rel;
        if (!std::filesystem::exists(path)) continue;
        SCOPED_TRACE(rel);
        models::LoadedModel m = models::loadModel(path);
        ASSERT_FALSE(m.mesh.indices.empty());
        ASSERT_FALSE(m.mesh.edges.empty());
        render::Framing f = render::framingOfBox(m.mesh.boundsMin, m.mesh.boundsMax);
        render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, f, 4.0f / 3.0f);
        render::Style s = render::loadStyle("pencil");
        s.fog.enabled = false;
        auto withEdges = test::renderMesh(m.mesh, cam, s, 160, 120);
        s.edges.enabled = false;
        auto faces = test::renderMesh(m.mesh, cam, s, 160, 120);
        size_t notSky = 0, strokes = 0, n = size_t(160) * 120;
        for (size_t i = 0; i < n; ++i) {
            const float* a = &withEdges.pixels[i * 4];
            const float* b = &faces.pixels[i * 4];
            if (std::abs(b[0] - s.sky.r) + std::abs(b[1] - s.sky.g) + std::abs(b[2] - s.sky.b) > 0.01f) ++notSky;
            if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 0.02f) ++strokes;
        }
        EXPECT_GT(notSky, n / 50) << "the model covers almost nothing of the frame";
        EXPECT_GT(strokes, n / 200) << "no strokes drawn";
        ++rendered;
    }
    EXPECT_GE(rendered, 4);
}

}  // namespace
