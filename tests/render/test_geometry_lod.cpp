// Geometry LOD for the far field (issue 14): the coarse forms built at scene
// build, the cull pass's choice of them (landmarks never), the far view's
// triangles and image against full geometry, and the style's checks.
#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "core/error.hpp"
#include "image/image_io.hpp"
#include "render/cull_pass.hpp"
#include "render/cull_reference.hpp"
#include "render/geometry_lod.hpp"
#include "render/object_buffer.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"
#include "vk/pipeline_stats.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace vedute;

namespace {

// Vertex of scene index k: the mesh's, or one of the coarse forms'.
const city::MeshVertex& sceneVertex(const city::CityMesh& m, const render::CoarseGeometry& g, uint32_t v) {
    return v < m.vertices.size() ? m.vertices[v] : g.vertices[v - m.vertices.size()];
}
uint32_t sceneIndex(const city::CityMesh& m, const render::CoarseGeometry& g, uint32_t k) {
    return k < m.indices.size() ? m.indices[k] : g.indices[k - m.indices.size()];
}

TEST(GeometryLod, AGabledBuildingsCoarseFormIsItsBoxToTheEaveWithoutABottom) {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {10, 16}, 12.0f, city::RoofStyle::Gable), 0, m);
    const render::ObjectCut cut = render::cutObjects(m);
    const render::CoarseGeometry g = render::coarseGeometry(m, cut);
    const gpu::GpuObject o = render::objectRecords(m)[0];
    ASSERT_EQ(g.ranges.size(), 1u);
    const render::CoarseRange r = g.ranges[0];
    EXPECT_GE(r.firstIndex, m.indices.size());  // in the coarse region
    EXPECT_EQ(o.coarseFirstIndex, r.firstIndex);
    EXPECT_EQ(o.coarseIndexCount, r.indexCount);
    EXPECT_LT(r.indexCount, m.buildings[0].indexCount);
    ASSERT_EQ(r.indexCount % 3, 0u);
    // 4 walls of 2 triangles, a cap of 2: nothing facing down, nothing above the eave.
    EXPECT_EQ(r.indexCount / 3, 10u);
    float top = -1e9f, area = 0.0f;
    for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; k += 3) {
        const glm::vec3 a = sceneVertex(m, g, sceneIndex(m, g, k)).pos, b = sceneVertex(m, g, sceneIndex(m, g, k + 1)).pos,
                        c = sceneVertex(m, g, sceneIndex(m, g, k + 2)).pos;
        const glm::vec3 n = glm::cross(b - a, c - a);
        EXPECT_GT(n.z, -1e-4f) << "a face turned down";
        // Outward: away from the box's centre.
        EXPECT_GT(glm::dot(n, (a + b + c) / 3.0f - glm::vec3(0, 0, 0.5f * o.eave)), 0.0f);
        if (n.z > 0.0f) area += 0.5f * glm::length(n);
        top = std::max({top, a.z, b.z, c.z});
    }
    EXPECT_NEAR(top, o.eave, 1e-4f);
    EXPECT_NEAR(area, 160.0f, 1e-2f);  // the cap covers the footprint
}

TEST(GeometryLod, AFlatRoofedBuildingDropsOnlyItsBottom) {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({0, 0}, {10, 10}, 12.0f), 0, m);
    const render::CoarseGeometry g = render::coarseGeometry(m, render::cutObjects(m));
    EXPECT_TRUE(g.vertices.empty());  // its own vertices
    const render::CoarseRange r = g.ranges[0];
    uint32_t bottom = 0;
    for (uint32_t k = 0; k < m.indices.size(); k += 3) bottom += m.vertices[m.indices[k]].surface == city::SurfaceClass::Ground;
    ASSERT_GT(bottom, 0u);
    EXPECT_EQ(r.indexCount / 3, m.buildings[0].indexCount / 3 - bottom);
    for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k)
        EXPECT_NE(sceneVertex(m, g, sceneIndex(m, g, k)).surface, city::SurfaceClass::Ground);
}

TEST(GeometryLod, TreesGetEightTrianglesEachAndModelPartsLoseTheirBottoms) {
    city::GeneratorConfig cfg;
    cfg.buildings = 200;
    cfg.seed = 3;
    const city::CityMesh m = city::meshCity(city::generateCity(cfg));
    const render::ObjectCut cut = render::cutObjects(m);
    const render::CoarseGeometry g = render::coarseGeometry(m, cut);
    ASSERT_EQ(g.ranges.size(), m.buildings.size() + cut.parts.size());
    size_t groups = 0;
    for (size_t i = 0; i < m.buildings.size(); ++i) {
        const city::BuildingRange& b = m.buildings[i];
        if (!b.trees) {
            EXPECT_LE(g.ranges[i].indexCount, b.indexCount) << i;
            continue;
        }
        ++groups;
        const uint32_t trees = b.indexCount / uint32_t(city::kTreeIndices);
        EXPECT_EQ(g.ranges[i].indexCount, trees * 24u) << "tree group " << i;
    }
    EXPECT_GT(groups, 0u);
    // One mesh for everything (a model without structure): split into parts,
    // each without the faces at the ground that face down.
    city::CityMesh one;
    for (int i = 0; i < 10; ++i) city::meshBuilding(test::boxBuilding({float(i) * 20.0f, 0.0f}, {10, 10}, 12.0f), 0, one);
    one.buildings.resize(1);
    one.buildings[0].indexCount = uint32_t(one.indices.size());
    one.buildings[0].edgeCount = uint32_t(one.edges.size());
    const render::ObjectCut oneCut = render::cutObjects(one);
    ASSERT_FALSE(oneCut.parts.empty());
    const render::CoarseGeometry og = render::coarseGeometry(one, oneCut);
    uint32_t full = 0, coarse = 0;
    for (size_t p = 0; p < oneCut.parts.size(); ++p) {
        full += oneCut.parts[p].indexCount;
        coarse += og.ranges[one.buildings.size() + p].indexCount;
    }
    EXPECT_LT(coarse, full);
}

// Renders a bird's-eye view of a generated city with the style's geometry LOD.
struct FarView {
    test::RenderedFrame frame;
    uint64_t toneTriangles = 0;
};
FarView farView(const city::CityMesh& mesh, const render::Camera& cam, float coarseBelowPx) {
    render::Style style = test::testStyle();  // faces only
    style.geometryLod.coarseBelowPx = coarseBelowPx;
    FarView v;
    v.frame = test::renderFrame(mesh, cam, style, 320, 200, true, 2);
    for (const vk::PassPipelineCounts& p : v.frame.stats.pipeline)
        if (p.name.rfind("tone", 0) == 0) v.toneTriangles += p.counts.inputAssemblyPrimitives;  // tone, tone_late
    return v;
}

class GeometryLodGpu : public test::GpuTest {};

TEST_F(GeometryLodGpu, AFarViewDrawsFewerTrianglesAndLooksTheSame) {
    vk::Context& ctx = test::gpu();
    if (!ctx.features().pipelineStatistics) GTEST_SKIP() << "device has no pipelineStatisticsQuery";
    city::GeneratorConfig cfg;
    cfg.buildings = 3000;
    cfg.seed = 8;
    const city::City c = city::generateCity(cfg);
    const city::CityMesh mesh = city::meshCity(c);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(c), 1.6f);
    const FarView full = farView(mesh, cam, 0.0f);
    const FarView coarse = farView(mesh, cam, 16.0f);
    ASSERT_GT(full.toneTriangles, 0u);
    std::printf("far view: %llu triangles full, %llu coarse\n", (unsigned long long)full.toneTriangles,
                (unsigned long long)coarse.toneTriangles);
    EXPECT_LT(double(coarse.toneTriangles), 0.8 * double(full.toneTriangles))
        << coarse.toneTriangles << " of " << full.toneTriangles;
    // The image: within 0.1 (linear) in every channel on at least 95 % of
    // the pixels, and a mean difference below 0.015 (measured on lavapipe:
    // 4.2 % and 0.012; nearly every building is below 16 px here, and its
    // pitched roof becomes a flat cap at the eave).
    if (const char* dir = std::getenv("VEDUTE_TEST_IMAGES")) {
        image::writeImage(std::string(dir) + "/far_full.png", full.frame.img);
        image::writeImage(std::string(dir) + "/far_coarse.png", coarse.frame.img);
    }
    const auto& a = full.frame.img.pixels;
    const auto& b = coarse.frame.img.pixels;
    ASSERT_EQ(a.size(), b.size());
    size_t off = 0;
    double sum = 0.0;
    for (size_t i = 0; i < a.size(); i += 4) {
        float d = 0.0f;
        for (int ch = 0; ch < 3; ++ch) d = std::max(d, std::abs(a[i + size_t(ch)] - b[i + size_t(ch)]));
        off += d > 0.1f;
        sum += d;
    }
    const double pixels = double(a.size() / 4);
    std::printf("far view: %zu of %.0f pixels off by > 0.1, mean difference %.4f\n", off, pixels, sum / pixels);
    EXPECT_LT(double(off), 0.05 * pixels) << off << " pixels off";
    EXPECT_LT(sum / pixels, 0.015);
    EXPECT_GT(sum, 0.0);  // the coarse forms were drawn
}

// A scene built without the coarse forms (for styles without geometry LOD)
// is smaller, and a geometry-LOD style drawn from it is exactly the
// full-detail image: every record's coarse range is its full one.
TEST_F(GeometryLodGpu, WithoutCoarseFormsTheSceneIsSmallerAndAGeometryLodStyleDrawsFullDetail) {
    vk::Context& ctx = test::gpu();
    city::GeneratorConfig cfg;
    cfg.buildings = 1500;
    cfg.seed = 8;
    const city::City c = city::generateCity(cfg);
    const city::CityMesh mesh = city::meshCity(c);
    const render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(c), 1.6f);
    render::SceneOptions leanOptions;
    leanOptions.coarseForms = false;
    const render::SceneBuffers withForms(ctx, mesh), lean(ctx, mesh, leanOptions);
    EXPECT_LT(lean.bytes(), withForms.bytes());
    std::printf("scene bytes: %llu with coarse forms, %llu without\n", (unsigned long long)withForms.bytes(),
                (unsigned long long)lean.bytes());
    render::OffscreenTarget target(ctx, 320, 200, VK_SAMPLE_COUNT_1_BIT);
    render::Renderer renderer(ctx, target.formats());
    const render::Style plain = test::testStyle();
    render::Style coarse = plain;
    coarse.geometryLod.coarseBelowPx = 16.0f;
    auto draw = [&](const render::SceneBuffers& scene, const render::Style& style) {
        renderer.renderOffscreen(target, scene, cam, style);
        renderer.renderOffscreen(target, scene, cam, style);
        return target.read().pixels;
    };
    const auto fullDetail = draw(lean, plain);
    EXPECT_EQ(draw(lean, coarse), fullDetail) << "no coarse forms: the full image";
    EXPECT_NE(draw(withForms, coarse), fullDetail) << "with them the far buildings turn coarse";
}

TEST_F(GeometryLodGpu, LandmarksAreNeverCoarse) {
    vk::Context& ctx = test::gpu();
    city::CityMesh mesh;
    city::meshBuilding(test::boxBuilding({0, 0}, {10, 10}, 10.0f, city::RoofStyle::Hip), 0, mesh);
    city::Building lm = test::boxBuilding({30, 0}, {10, 10}, 10.0f, city::RoofStyle::Hip);
    lm.landmark = true;
    city::meshBuilding(lm, 1, mesh);
    render::SceneBuffers scene(ctx, mesh);
    render::CullPass pass(ctx, scene);
    const std::vector<gpu::GpuObject> records = render::objectRecords(mesh);
    ASSERT_NE(records[0].coarseFirstIndex, records[0].firstIndex);
    ASSERT_NE(records[1].coarseFirstIndex, records[1].firstIndex);  // it has a coarse form, unused
    render::GeometryLodStyle g;
    g.coarseBelowPx = 1e5f;  // everything is small
    for (float dist : {40.0f, 400.0f, 4000.0f}) {
        render::Camera cam;
        cam.eye = {15.0f, -dist, 0.5f * dist};
        cam.target = {15.0f, 0.0f, 5.0f};
        cam.farPlane = 3.0f * dist;
        gpu::CullUniforms u = render::cullUniforms(cam, 320, 200, render::EdgeLodStyle{}, scene.objects().count(), true);
        render::setGeometryLod(u, g);
        ctx.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, 0, u); });
        const auto draws = pass.faceDraws(0);
        ASSERT_EQ(draws.size(), 2u) << dist;
        for (const auto& d : draws) {
            const gpu::GpuObject& o = records[d.object];
            const bool landmark = d.object == 1;
            EXPECT_EQ(d.firstIndex, landmark ? o.firstIndex : o.coarseFirstIndex) << dist;
            EXPECT_EQ(d.indexCount, landmark ? o.indexCount : o.coarseIndexCount) << dist;
            EXPECT_EQ(render::cullRecord(records, d.object, u).coarse, !landmark);
        }
    }
}

TEST(GeometryLodStyle, BadValuesAreRejectedWithTheirPath) {
    auto error = [](const std::string& body) {
        return test::errorOf([&] { render::parseStyle("{\"geometry_lod\": " + body + "}", "far.json"); });
    };
    for (const char* body : {R"({"coarse_below_px": -1})", R"({"coarse_below_px": "big"})",
                             R"({"coarse_below_px": 1e9})"}) {
        const std::string e = error(body);
        EXPECT_NE(e.find("far.json"), std::string::npos) << body << ": " << e;
        EXPECT_NE(e.find("/geometry_lod/coarse_below_px"), std::string::npos) << body << ": " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
    EXPECT_NE(error(R"({"generalize_below_px": -3})").find("/geometry_lod/generalize_below_px"), std::string::npos);
    EXPECT_NE(error(R"({"coarse_px": 3})").find("coarse_px"), std::string::npos);
    EXPECT_NE(error("7").find("/geometry_lod"), std::string::npos);
    const render::Style s = render::parseStyle(R"({"geometry_lod": {"coarse_below_px": 12, "generalize_below_px": 30}})", "ok.json");
    EXPECT_EQ(s.geometryLod.coarseBelowPx, 12.0f);
    EXPECT_EQ(s.geometryLod.generalizeBelowPx, 30.0f);
    for (const std::string& name : render::builtinStyleNames())  // off unless asked
        EXPECT_EQ(render::loadStyle(name).geometryLod.coarseBelowPx, 0.0f) << name;
}

}  // namespace
