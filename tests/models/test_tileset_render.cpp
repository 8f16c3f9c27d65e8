// 3D Tiles tilesets render (validation on): every tile drawn where it
// projects, nothing drawn elsewhere. CPU reference: each content's box
// projected with the same camera; tolerance 2 pixels around it.
#include "test_support.hpp"
#include "tileset_test_util.hpp"

#include "models/model.hpp"
#include "render/camera.hpp"
#include "render/style_file.hpp"

#include <algorithm>
#include <cmath>

using namespace vedute;

namespace {

class TilesetRender : public test::GpuTest {};

struct PixelBox {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    bool contains(float x, float y, float pad) const { return x >= x0 - pad && x <= x1 + pad && y >= y0 - pad && y <= y1 + pad; }
};

// The screen box of a world box (its 8 corners; all in front of the camera here).
PixelBox project(const glm::mat4& vp, glm::vec3 lo, glm::vec3 hi, int w, int h) {
    PixelBox b;
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 p(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
        const glm::vec4 q = vp * glm::vec4(p, 1.0f);
        const float x = (q.x / q.w * 0.5f + 0.5f) * float(w), y = (q.y / q.w * 0.5f + 0.5f) * float(h);
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
    }
    return b;
}

void expectTilesWhereTheyProject(const std::string& file, size_t contents, render::CameraPreset preset,
                                 const models::LoadOptions& opts = {}) {
    SCOPED_TRACE(file);
    const models::LoadedModel m = models::loadModel(file, opts);
    const int w = 160, h = 120;
    const render::Framing f = render::framingOfBox(m.mesh.boundsMin, m.mesh.boundsMax);
    const render::Camera cam = render::presetCamera(preset, f, float(w) / float(h));
    render::Style s = render::loadStyle("pencil");
    s.fog.enabled = false;
    const auto img = test::renderMesh(m.mesh, cam, s, w, h);
    const glm::mat4 vp = cam.viewProjection(float(w) / float(h));
    std::vector<PixelBox> boxes;
    for (const auto& [name, box] : tileset_test::contentBoxes(m))
        boxes.push_back(project(vp, glm::vec3(box.lo - m.origin), glm::vec3(box.hi - m.origin), w, h));
    ASSERT_EQ(boxes.size(), contents);
    std::vector<size_t> drawn(boxes.size(), 0);
    size_t stray = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* p = &img.pixels[(size_t(y) * w + size_t(x)) * 4];
            if (std::abs(p[0] - s.sky.r) + std::abs(p[1] - s.sky.g) + std::abs(p[2] - s.sky.b) <= 0.01f) continue;
            bool inside = false;
            for (size_t k = 0; k < boxes.size(); ++k)
                if (boxes[k].contains(float(x) + 0.5f, float(y) + 0.5f, 2.0f)) inside = true, ++drawn[k];
            stray += !inside;
        }
    EXPECT_EQ(stray, 0u) << "pixels drawn outside every tile's projected box";
    for (size_t k = 0; k < boxes.size(); ++k) EXPECT_GT(drawn[k], 0u) << "tile " << k << " not drawn";
}

TEST_F(TilesetRender, SparseImplicitQuadtreeEveryTileWhereItProjects) {
    VEDUTE_REQUIRE_DATA("3dtiles-samples/1.1/SparseImplicitQuadtree/tileset.json");
    expectTilesWhereTheyProject(file, 32, render::CameraPreset::Top);
}

TEST_F(TilesetRender, Sibbe3dBagBothTilesWhereTheyProject) {
    VEDUTE_REQUIRE_DATA("city-gltf-3dbag-sibbe/tileset.json");
    expectTilesWhereTheyProject(file, 2, render::CameraPreset::Birdseye);
}

// Loaded by level (issue 15, tile_selection.hpp): both ADD levels selected from the bird's eye, upright as before.
TEST_F(TilesetRender, Sibbe3dBagByLevelBothTilesWhereTheyProject) {
    VEDUTE_REQUIRE_DATA("city-gltf-3dbag-sibbe/tileset.json");
    models::LoadOptions o;
    o.tileLod = true;
    expectTilesWhereTheyProject(file, 2, render::CameraPreset::Birdseye, o);
}

}  // namespace
