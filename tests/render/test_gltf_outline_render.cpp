// The edges a glTF file names (CESIUM_primitive_outline) reach the screen:
// on lavapipe with validation on, stroke pixels along each edge's CPU
// projection where the outline names it and its face is seen, none along
// the crease the outline leaves out, and --guess-edges' strokes instead.
#include "edge_test_util.hpp"

#include "../models/gltf_test_util.hpp"

#include <cmath>
#include <utility>
#include <vector>

using namespace vedute;
using test::isMagenta;
using test::projectPx;

namespace {

constexpr uint32_t W = 320, H = 240;
using Segment = std::pair<glm::vec2, glm::vec2>;

// An edge of a convex solid is visible iff one of its faces faces the eye.
bool visibleEdge(const city::MeshEdge& e, glm::vec3 eye) {
    const glm::vec3 mid = 0.5f * (e.p0 + e.p1);
    return glm::dot(e.n0, eye - mid) > 0.0f || glm::dot(e.n1, eye - mid) > 0.0f;
}

struct Along {
    int checked = 0, strokes = 0;
    float share() const { return checked ? float(strokes) / float(checked) : 0.0f; }
};

// Stroke pixels at 39 points along a-b's projection; points within 4 px of
// a segment of `avoid` (other strokes) are not looked at.
Along along(const image::ImageRGBA& img, const render::Camera& cam, glm::vec3 a, glm::vec3 b,
            const std::vector<Segment>& avoid = {}) {
    Along r;
    for (int k = 1; k < 40; ++k) {
        const glm::vec2 p = projectPx(cam, glm::mix(a, b, float(k) / 40.0f), W, H);
        bool near = false;
        for (const Segment& s : avoid) near |= test::distanceToSegment(p, s.first, s.second) < 4.0f;
        if (near) continue;
        ++r.checked;
        r.strokes += isMagenta(img, p);
    }
    return r;
}

std::vector<Segment> projected(const render::Camera& cam, const std::vector<std::pair<glm::vec3, glm::vec3>>& e) {
    std::vector<Segment> out;
    for (const auto& [a, b] : e) out.push_back({projectPx(cam, a, W, H), projectPx(cam, b, W, H)});
    return out;
}

// Sees the top, the east (+x) and the south (-y) side of a box around the origin `size` across.
render::Camera boxCamera(float size) {
    render::Camera cam;
    const float s = size / 20.0f;
    cam.eye = glm::vec3(70.0f, -40.0f, 55.0f) * s;
    cam.target = glm::vec3(0.0f, 0.0f, 6.0f) * s;
    cam.fovYDeg = 30.0f;
    cam.nearPlane = 1.0f * s;
    cam.farPlane = 500.0f * s;
    return cam;
}

class GltfOutlineRender : public test::GpuTest {};

// The Cesium sample box: its 9 edges in view carry strokes along their whole
// projection, the 3 behind it none.
TEST_F(GltfOutlineRender, CesiumSampleBoxStrokesAlongItsEdges) {
    VEDUTE_REQUIRE_DATA("3dtiles-samples/glTF/CESIUM_primitive_outline/BoxPrimitiveOutline/BoxPrimitiveOutline.gltf");
    const models::LoadedModel m = models::loadModel(file);
    ASSERT_EQ(m.mesh.edges.size(), 12u);
    const render::Camera cam = boxCamera(m.mesh.boundsMax.x - m.mesh.boundsMin.x);
    const auto img = test::renderMesh(m.mesh, cam, test::exactEdgeStyle(3.0f, "outline_box"), W, H);
    std::vector<std::pair<glm::vec3, glm::vec3>> visible;
    for (const auto& e : m.mesh.edges)
        if (visibleEdge(e, cam.eye)) visible.push_back({e.p0, e.p1});
    ASSERT_EQ(visible.size(), 9u);
    const std::vector<Segment> strokes = projected(cam, visible);
    int hiddenChecked = 0;
    for (const auto& e : m.mesh.edges) {
        if (visibleEdge(e, cam.eye)) {
            const Along a = along(img, cam, e.p0, e.p1);
            EXPECT_GE(a.share(), 0.9f) << "a visible edge without its stroke";
        } else {
            const Along a = along(img, cam, e.p0, e.p1, strokes);
            hiddenChecked += a.checked;
            EXPECT_LE(a.share(), 0.1f) << "a hidden edge drawn";
        }
    }
    EXPECT_GE(hiddenChecked, 20);  // the hidden edges were really looked at
}

// A 20 x 20 x 16 m box whose outline leaves out the crease between the east
// side and the top and names the top's diagonal: strokes follow the outline;
// with --guess-edges they follow the crease angle.
TEST_F(GltfOutlineRender, StrokesFollowTheOutlineNotTheCreaseAngle) {
    using namespace gltf_test;
    TempDir dir;
    // Corner i = x + 2y + 4z of the file's box; loaded Z-up around the bottom centre.
    auto corner = [](uint32_t i) {
        return glm::vec3(float(i & 1) * 20.0f - 10.0f, float((i >> 1) & 1) * 20.0f - 10.0f, float((i >> 2) & 1) * 16.0f);
    };
    const std::pair<uint32_t, uint32_t> leftOut{5, 7}, diagonal{4, 7};  // east-top crease; top diagonal (triangles 4 5 7, 4 7 6)
    std::vector<std::pair<uint32_t, uint32_t>> outline;
    for (uint32_t a = 0; a < 8; ++a)
        for (int d = 0; d < 3; ++d)
            if (!(a >> d & 1) && std::pair{a, a | 1u << d} != leftOut) outline.push_back({a, a | 1u << d});
    outline.push_back(diagonal);
    std::vector<uint32_t> flat;
    for (auto [a, b] : outline) flat.insert(flat.end(), {a, b});
    json doc = meshDoc(boxPositions({0, 0, 0}, {20, 20, 16}), kBoxIndices);
    const std::string bin(reinterpret_cast<const char*>(flat.data()), flat.size() * 4);
    doc["buffers"].push_back({{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", bin.size()}});
    doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5125}, {"count", flat.size()}, {"type", "SCALAR"}});
    doc["meshes"][0]["primitives"][0]["extensions"]["CESIUM_primitive_outline"] = {{"indices", 2}};
    const fs::path path = dir.file("box.gltf", doc.dump());

    const render::Camera cam = boxCamera(20.0f);
    const render::Style style = test::exactEdgeStyle(3.0f, "outline_guess");
    models::LoadOptions opts;
    opts.zUp = true;
    const models::LoadedModel named = models::loadGltf(path.string(), opts);
    ASSERT_EQ(named.mesh.edges.size(), 12u);
    opts.guessEdges = true;
    const models::LoadedModel guessed = models::loadGltf(path.string(), opts);
    ASSERT_EQ(guessed.mesh.edges.size(), 18u);

    // The box edges in view but the left-out one: drawn either way.
    std::vector<std::pair<glm::vec3, glm::vec3>> kept;
    for (const auto& e : guessed.mesh.edges) {
        if (e.cls != city::EdgeClass::Crease || !visibleEdge(e, cam.eye)) continue;
        const bool isLeftOut = glm::distance(0.5f * (e.p0 + e.p1), 0.5f * (corner(leftOut.first) + corner(leftOut.second))) < 1e-3f;
        if (!isLeftOut) kept.push_back({e.p0, e.p1});
    }
    ASSERT_EQ(kept.size(), 8u);
    std::vector<std::pair<glm::vec3, glm::vec3>> keptAndDiagonal = kept;
    keptAndDiagonal.push_back({corner(diagonal.first), corner(diagonal.second)});
    std::vector<std::pair<glm::vec3, glm::vec3>> creases = kept;
    creases.push_back({corner(leftOut.first), corner(leftOut.second)});
    const std::vector<Segment> creasesPx = projected(cam, creases), keptAndDiagonalPx = projected(cam, keptAndDiagonal);

    const auto img = test::renderMesh(named.mesh, cam, style, W, H);
    for (const auto& [a, b] : kept) EXPECT_GE(along(img, cam, a, b).share(), 0.9f) << "outline edge without its stroke";
    EXPECT_GE(along(img, cam, corner(diagonal.first), corner(diagonal.second)).share(), 0.9f) << "the outline's diagonal";
    const Along gone = along(img, cam, corner(leftOut.first), corner(leftOut.second), keptAndDiagonalPx);
    EXPECT_GE(gone.checked, 20);
    EXPECT_LE(gone.share(), 0.1f) << "the crease the outline leaves out is drawn";

    const auto guessImg = test::renderMesh(guessed.mesh, cam, style, W, H);
    for (const auto& [a, b] : kept) EXPECT_GE(along(guessImg, cam, a, b).share(), 0.9f);
    EXPECT_GE(along(guessImg, cam, corner(leftOut.first), corner(leftOut.second)).share(), 0.9f) << "the guessed crease";
    const Along flat2 = along(guessImg, cam, corner(diagonal.first), corner(diagonal.second), creasesPx);
    EXPECT_GE(flat2.checked, 20);
    EXPECT_LE(flat2.share(), 0.1f) << "a coplanar diagonal drawn without the outline";
}

}  // namespace
