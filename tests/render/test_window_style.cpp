// Style data of the windows and the height scaling: defaults, the keys of
// the "windows" and "height_scale" sections, one-line errors for bad
// values; the wall coordinates the windows are laid out by; the height
// scaling's CPU twin (the cull reference's bounds).
#include "city/mesh.hpp"
#include "render/height_scale.hpp"
#include "render/object_buffer.hpp"
#include "render/style_file.hpp"
#include "render/wall_coordinates.hpp"
#include "test_support.hpp"

#include <string>

using namespace vedute;

namespace {

render::Style styleWith(const std::string& body) { return render::parseStyle("{" + body + "}", "w.json"); }
std::string errorWith(const std::string& body) {
    return test::errorOf([&] { styleWith(body); });
}

}  // namespace

TEST(WindowStyle, DefaultsAreOffAndKeysAreRead) {
    const render::Style d = styleWith("");
    EXPECT_FALSE(d.windows.enabled);
    EXPECT_EQ(d.windows.floorHeight, 3.0f);
    EXPECT_EQ(d.heightScale.body, 1.0f);
    EXPECT_EQ(d.heightScale.roof, 1.0f);
    EXPECT_FALSE(render::heightScaled(d.heightScale));
    const render::Style s = styleWith(R"("windows": {"enabled": true, "floor_height": 2.5, "bay_width": 4,
        "width": 0.3, "height": 0.6, "sill": 0.2, "windows_px": 20, "bands_px": 5, "fade_px": 6},
        "height_scale": {"body": 1.5, "roof": 0.5})");
    EXPECT_TRUE(s.windows.enabled);
    EXPECT_EQ(s.windows.floorHeight, 2.5f);
    EXPECT_EQ(s.windows.bayWidth, 4.0f);
    EXPECT_EQ(s.windows.width, 0.3f);
    EXPECT_EQ(s.windows.height, 0.6f);
    EXPECT_EQ(s.windows.sill, 0.2f);
    EXPECT_EQ(s.windows.windowsPx, 20.0f);
    EXPECT_EQ(s.windows.bandsPx, 5.0f);
    EXPECT_EQ(s.windows.fadePx, 6.0f);
    EXPECT_EQ(s.heightScale.body, 1.5f);
    EXPECT_EQ(s.heightScale.roof, 0.5f);
    EXPECT_TRUE(render::heightScaled(s.heightScale));
}

TEST(WindowStyle, PanoramaAndArchitectDrawWindowsAndTheOtherPresetsDoNot) {
    for (const std::string& name : render::builtinStyleNames()) {
        const render::Style s = render::loadStyle(name);
        EXPECT_EQ(s.windows.enabled, name == "panorama" || name == "architect") << name;
    }
}

TEST(WindowStyle, BadValuesAreOneLineErrors) {
    struct Case {
        const char* body;
        const char* expected;
    };
    const Case cases[] = {
        {R"("windows": {"enabled": 1})", "w.json: /windows/enabled: expected true or false"},
        {R"("windows": {"floor_height": 0.5})", "w.json: /windows/floor_height: must be between 1 and 20 (got 0.5)"},
        {R"("windows": {"width": 1.2})", "w.json: /windows/width: must be between 0.05 and 0.95 (got 1.2)"},
        {R"("windows": {"sill": 0.5, "height": 0.6})",
         "w.json: /windows/height: sill + height must not exceed 1, a window within its floor (got 0.5 + 0.6)"},
        {R"("windows": {"windows_px": 6, "bands_px": 4, "fade_px": 4})",
         "w.json: /windows/windows_px: must be at least bands_px + fade_px (got 6 < 4 + 4)"},
        {R"("windows": {"rows": 3})", "w.json: /windows/rows: unknown key"},
        {R"("windows": [])", "w.json: /windows: expected an object"},
        {R"("height_scale": {"body": 0})", "w.json: /height_scale/body: must be between 0.1 and 10 (got 0)"},
        {R"("height_scale": {"roof": "flat"})", "w.json: /height_scale/roof: expected a number, got string"},
        {R"("height_scale": {"walls": 2})", "w.json: /height_scale/walls: unknown key"},
    };
    for (const Case& c : cases) {
        const std::string err = errorWith(c.body);
        EXPECT_EQ(err.rfind(c.expected, 0), 0u) << c.body << "\n  got: " << err;
        EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    }
}

TEST(WallCoordinates, EveryWallKnowsItsWidthAndItsVerticesTheirPlace) {
    city::CityMesh m;
    city::meshBuilding(test::boxBuilding({5, 3}, {20, 12}, 15.0f, city::RoofStyle::Gable), 0, m);
    const std::vector<render::WallVertex> w = render::wallCoordinates(m);
    ASSERT_EQ(w.size(), m.vertices.size());
    int walls = 0;
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        const city::MeshVertex& v = m.vertices[i];
        if (v.surface != city::SurfaceClass::Wall) {
            EXPECT_EQ(render::wallWidth(w[i]), 0.0f) << i;
            continue;
        }
        ++walls;
        // South and north walls are 20 m wide, east and west (the gable ends) 12 m.
        const float expected = std::abs(v.normal.y) > 0.9f ? 20.0f : 12.0f;
        EXPECT_NEAR(render::wallWidth(w[i]), expected, 0.01f) << i;
        // Left to right seen from outside: the south wall runs west to east.
        if (v.normal.y < -0.9f) {
            EXPECT_NEAR(render::wallAlong(w[i]), (v.pos.x - (5.0f - 10.0f)) / 20.0f, 1e-4f) << i;
        }
        if (v.normal.x > 0.9f) {
            EXPECT_NEAR(render::wallAlong(w[i]), (v.pos.y - (3.0f - 6.0f)) / 12.0f, 1e-4f) << i;
        }
    }
    EXPECT_EQ(walls, 4 + 5 + 4 + 5);  // two quads and two gable pentagons
}

TEST(HeightScaleMath, BodiesAndRoofsScaleAboutTheGroundAndTheEave) {
    // Ground 2, eave 12: the body (10 m) doubles, the roof above halves.
    EXPECT_FLOAT_EQ(render::scaleHeight(2.0f, 2.0f, 12.0f, 2.0f, 0.5f), 2.0f);
    EXPECT_FLOAT_EQ(render::scaleHeight(7.0f, 2.0f, 12.0f, 2.0f, 0.5f), 12.0f);
    EXPECT_FLOAT_EQ(render::scaleHeight(12.0f, 2.0f, 12.0f, 2.0f, 0.5f), 22.0f);
    EXPECT_FLOAT_EQ(render::scaleHeight(16.0f, 2.0f, 12.0f, 2.0f, 0.5f), 24.0f);
    EXPECT_FLOAT_EQ(render::scaleHeight(16.0f, 2.0f, 12.0f, 1.0f, 1.0f), 16.0f);

    // Object records: ground, eave (lowest roof corner) and floor height of a gable house.
    city::CityMesh m;
    city::Building b = test::boxBuilding({0, 0}, {20, 12}, 15.0f, city::RoofStyle::Gable);
    b.floorHeight = 2.5f;
    city::meshBuilding(b, 0, m);
    const auto records = render::objectRecords(m);
    ASSERT_EQ(records.size(), 1u);
    const gpu::GpuObject& o = records[0];
    EXPECT_EQ(o.ground, 0.0f);
    EXPECT_EQ(o.eave, 15.0f);
    EXPECT_EQ(o.floorHeight, 2.5f);
    EXPECT_EQ(o.flags & OBJECT_FLAG_OWN_WINDOWS, 0u);
    const float top = o.boxMax.z;
    ASSERT_GT(top, 15.5f);
    const gpu::GpuObject s = render::heightScaledBounds(o, 1.5f, 0.5f);
    EXPECT_FLOAT_EQ(s.boxMin.z, 0.0f);
    EXPECT_FLOAT_EQ(s.boxMax.z, 22.5f + 0.5f * (top - 15.0f));
    EXPECT_FLOAT_EQ(s.sphere.z, 0.5f * s.boxMax.z);
}
