// glTF loader: Khronos samples (counts computed independently from the
// JSON), variants, primitive modes, axes, large coordinates, city tiles.
#include "gltf_test_util.hpp"

using namespace gltf_test;

TEST(GltfLoader, EveryKhronosSampleLoadsWithTheCountsOfItsJson) {
    NEED_SAMPLES(dir);
    auto files = sampleFiles(dir);
    ASSERT_GE(files.size(), 13u);
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        Expected e = expectedFromJson(gltfJson(f));
        LoadedModel m = loadGltf(f.string(), {});
        checkInvariants(m);
        uint64_t tris = m.mesh.indices.size() / 3;
        EXPECT_EQ(tris + warningCount(m, " degenerate triangles skipped"), e.triangles);
        EXPECT_GT(tris, 0u);
        EXPECT_EQ(m.mesh.buildings.size(), e.objects);
        EXPECT_EQ(warningCount(m, " point/line primitives skipped"), e.pointLinePrimitives);
    }
}

TEST(GltfLoader, BoxHasTwelveTrianglesOneObjectAndTwelveCreases) {
    NEED_SAMPLES(dir);
    for (const char* rel : {"Box/glTF/Box.gltf", "Box/glTF-Embedded/Box.gltf", "Box/glTF-Binary/Box.glb"}) {
        SCOPED_TRACE(rel);
        LoadedModel m = loadGltf((dir / rel).string(), {});
        EXPECT_EQ(m.mesh.indices.size(), 36u);
        EXPECT_EQ(m.mesh.vertices.size(), 36u);
        ASSERT_EQ(m.mesh.buildings.size(), 1u);
        EXPECT_EQ(m.objectNames[0], "Mesh");  // the node has no name; its mesh is "Mesh"
        EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Crease), 12u);
        EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Boundary), 0u);
        EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Smooth), 6u);  // one face diagonal per side
        EXPECT_EQ(countSurface(m, vedute::city::SurfaceClass::Roof), 2u);
        EXPECT_EQ(countSurface(m, vedute::city::SurfaceClass::Ground), 2u);
        EXPECT_EQ(countSurface(m, vedute::city::SurfaceClass::Wall), 8u);
        EXPECT_TRUE(m.warnings.empty()) << m.warnings[0];
        // A unit cube centred at the origin: the local origin is its bottom centre.
        EXPECT_NEAR(m.origin.x, 0.0, 1e-6);
        EXPECT_NEAR(m.origin.y, 0.0, 1e-6);
        EXPECT_NEAR(m.origin.z, -0.5, 1e-6);
        EXPECT_NEAR(m.mesh.boundsMin.z, 0.0f, 1e-6f);
        EXPECT_NEAR(m.mesh.boundsMax.z, 1.0f, 1e-6f);
    }
}

TEST(GltfLoader, VariantsLoadEqualToThePlainBox) {
    NEED_SAMPLES(dir);
    LoadedModel plain = loadGltf((dir / "Box/glTF/Box.gltf").string(), {});
    auto ref = triangleSet(plain);
    ASSERT_EQ(ref.size(), 12u);
    for (const char* rel : {"Box/glTF-Embedded/Box.gltf", "Box/glTF-Binary/Box.glb",
                            "BoxInterleaved/glTF-Binary/BoxInterleaved.glb", "BoxTextured/glTF/BoxTextured.gltf",
                            "BoxTextured/glTF-Binary/BoxTextured.glb"}) {
        SCOPED_TRACE(rel);
        LoadedModel m = loadGltf((dir / rel).string(), {});
        EXPECT_EQ(triangleSet(m), ref);
        EXPECT_EQ(m.origin, plain.origin);
    }
}

TEST(GltfLoader, PrimitiveModesTriangulatedPointsAndLinesSkipped) {
    NEED_SAMPLES(dir);
    LoadedModel m = loadGltf((dir / "MeshPrimitiveModes/glTF-Embedded/MeshPrimitiveModes.gltf").string(), {});
    // TRIANGLES (18 indices: 6), TRIANGLE_STRIP (6: 4), TRIANGLE_FAN (8: 6) are drawn.
    EXPECT_EQ(m.mesh.indices.size() / 3, 6u + 4u + 6u);
    EXPECT_EQ(m.mesh.buildings.size(), 3u);
    EXPECT_NE(std::find(m.warnings.begin(), m.warnings.end(), "4 point/line primitives skipped"), m.warnings.end());
    // The strip and fan triangles all face the same way as the plain triangles (+Z in glTF: -Y here).
    for (const auto& v : m.mesh.vertices) EXPECT_NEAR(v.normal.y, -1.0f, 1e-5f);
}

TEST(GltfLoader, SparseAccessorValuesAreSubstituted) {
    NEED_SAMPLES(dir);
    LoadedModel m = loadGltf((dir / "SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf").string(), {});
    // Dense data reaches y = 1; the sparse values lift three vertices to y = 4 (glTF Y is our Z).
    EXPECT_NEAR(m.mesh.boundsMax.z - m.mesh.boundsMin.z, 4.0f, 1e-5f);
    EXPECT_EQ(m.mesh.indices.size() / 3, 12u);
}

TEST(GltfLoader, GpuInstancingMakesOneObjectPerInstance) {
    NEED_SAMPLES(dir);
    LoadedModel m = loadGltf((dir / "SimpleInstancing/glTF-Binary/SimpleInstancing.glb").string(), {});
    EXPECT_EQ(m.mesh.buildings.size(), 125u);
    EXPECT_EQ(m.mesh.indices.size() / 3, 125u * 12u);
    EXPECT_EQ(m.objectNames[7], "node 0 #7");
    // Instances are spread over 0..10 (plus the unit boxes scaled up to 2).
    EXPECT_GT(m.mesh.boundsMax.x - m.mesh.boundsMin.x, 10.0f);
}

TEST(GltfLoader, YUpBecomesZUpUnlessZUpIsSet) {
    TempDir tmp;
    // A box 1 wide (x), 10 tall (glTF y), 2 deep (glTF z).
    auto p = tmp.file("tall.gltf", meshDoc(boxPositions({0, 0, 0}, {1, 10, 2}), kBoxIndices).dump());
    LoadedModel up = loadGltf(p.string(), {});
    checkInvariants(up);
    EXPECT_NEAR(up.mesh.boundsMax.z - up.mesh.boundsMin.z, 10.0f, 1e-5f);
    EXPECT_NEAR(up.mesh.boundsMax.y - up.mesh.boundsMin.y, 2.0f, 1e-5f);
    EXPECT_NEAR(up.origin.y, -1.0, 1e-9);  // glTF z in [0, 2] is our y in [-2, 0]
    EXPECT_EQ(countSurface(up, vedute::city::SurfaceClass::Roof), 2u);
    // Rotation keeps the faces facing outwards.
    glm::vec3 centre = (up.mesh.boundsMin + up.mesh.boundsMax) * 0.5f;
    for (size_t t = 0; t < up.mesh.indices.size(); t += 3) {
        const auto& v = up.mesh.vertices[up.mesh.indices[t]];
        EXPECT_GT(glm::dot(v.normal, v.pos - centre), 0.0f);
    }

    LoadOptions keep;
    keep.zUp = true;
    LoadedModel z = loadGltf(p.string(), keep);
    EXPECT_NEAR(z.mesh.boundsMax.z - z.mesh.boundsMin.z, 2.0f, 1e-5f);
    EXPECT_NEAR(z.mesh.boundsMax.y - z.mesh.boundsMin.y, 10.0f, 1e-5f);
    EXPECT_EQ(z.origin, glm::dvec3(0.5, 5.0, 0.0));

    // The asset can say it is Z-up.
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 10, 2}), kBoxIndices);
    doc["asset"]["extras"] = {{"upAxis", "Z"}};
    LoadedModel said = loadGltf(tmp.file("said.gltf", doc.dump()).string(), {});
    EXPECT_NEAR(said.mesh.boundsMax.z - said.mesh.boundsMin.z, 2.0f, 1e-5f);
    EXPECT_FALSE(said.warnings.empty());
    LoadOptions yUp;
    yUp.zUp = false;
    LoadedModel forced = loadGltf(tmp.file("said.gltf", doc.dump()).string(), yUp);
    EXPECT_NEAR(forced.mesh.boundsMax.z - forced.mesh.boundsMin.z, 10.0f, 1e-5f);
}

TEST(GltfLoader, UpAxisOfSamplesEndsAsZ) {
    NEED_SAMPLES(dir);
    // Y-up data: the truck's height runs along glTF y, which must become z.
    LoadedModel m = loadGltf((dir / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb").string(), {});
    LoadOptions keep;
    keep.zUp = true;
    LoadedModel k = loadGltf((dir / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb").string(), keep);
    glm::vec3 sm = m.mesh.boundsMax - m.mesh.boundsMin, sk = k.mesh.boundsMax - k.mesh.boundsMin;
    EXPECT_NEAR(sm.x, sk.x, 1e-4f);
    EXPECT_NEAR(sm.z, sk.y, 1e-4f);  // glTF y (height) -> our z
    EXPECT_NEAR(sm.y, sk.z, 1e-4f);
    EXPECT_GT(sm.x, sm.z);  // a truck: longer than tall
    // Box: the unit cube stays a unit cube standing on z = 0 either way.
    LoadedModel box = loadGltf((dir / "Box/glTF/Box.gltf").string(), keep);
    EXPECT_NEAR(box.mesh.boundsMin.z, 0.0f, 1e-6f);
    EXPECT_NEAR(box.mesh.boundsMax.z, 1.0f, 1e-6f);
}

TEST(GltfLoader, LargeCoordinatesKeepMillimetres) {
    TempDir tmp;
    const glm::dvec3 t(4.5e6, 5.1e6, 3.2e5);
    json doc = meshDoc(boxPositions({0, 0, 0}, {10.25f, 20.5f, 30.125f}), kBoxIndices);
    doc["nodes"][0]["translation"] = {t.x, t.y, t.z};
    auto p = tmp.file("far.gltf", doc.dump());

    LoadOptions keep;
    keep.zUp = true;
    LoadedModel m = loadGltf(p.string(), keep);
    checkInvariants(m);
    EXPECT_NEAR(m.origin.x, t.x + 10.25 / 2, 1e-6);
    EXPECT_NEAR(m.origin.y, t.y + 20.5 / 2, 1e-6);
    EXPECT_NEAR(m.origin.z, t.z, 1e-6);
    for (const auto& v : m.mesh.vertices) {
        EXPECT_LT(glm::length(v.pos), 100.0f);
        glm::dvec3 w = m.origin + glm::dvec3(v.pos);
        for (int d = 0; d < 3; ++d) {
            double lo = t[d], hi = t[d] + (d == 0 ? 10.25 : d == 1 ? 20.5 : 30.125);
            EXPECT_LT(std::min(std::abs(w[d] - lo), std::abs(w[d] - hi)), 1e-3) << "axis " << d;
        }
    }
    // Y-up (default): glTF (x, y, z) is our (x, -z, y).
    LoadedModel y = loadGltf(p.string(), {});
    EXPECT_NEAR(y.origin.x, t.x + 10.25 / 2, 1e-6);
    EXPECT_NEAR(y.origin.y, -(t.z + 30.125 / 2), 1e-6);
    EXPECT_NEAR(y.origin.z, t.y, 1e-6);
    for (const auto& v : y.mesh.vertices) EXPECT_LT(glm::length(v.pos), 100.0f);
}

TEST(GltfLoader, CesiumRtcCentreIsAddedInTheZUpFrame) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {2, 4, 6}), kBoxIndices);
    doc["extensions"] = {{"CESIUM_RTC", {{"center", {3.9e6, 3.0e5, 5.0e6}}}}};
    doc["extensionsUsed"] = {"CESIUM_RTC"};
    doc["extensionsRequired"] = {"CESIUM_RTC"};
    // The up axis given: not placed upright in its east-north-up frame (issue 15), left in ECEF.
    LoadOptions yUp;
    yUp.zUp = false;
    LoadedModel m = loadGltf(tmp.file("rtc.gltf", doc.dump()).string(), yUp);
    EXPECT_NEAR(m.origin.x, 3.9e6 + 1.0, 1e-6);
    EXPECT_NEAR(m.origin.y, 3.0e5 - 3.0, 1e-6);  // glTF z in [0, 6] -> y in [-6, 0]
    EXPECT_NEAR(m.origin.z, 5.0e6, 1e-6);
    // By default it is placed upright, and its centre lies where the Z-up RTC centre puts it.
    LoadedModel placed = loadGltf(tmp.file("rtc.gltf", doc.dump()).string(), {});
    ASSERT_TRUE(placed.geoFrame.geocentric);
    const glm::dvec3 centre = glm::dvec3(placed.mesh.boundsMin + placed.mesh.boundsMax) * 0.5 + placed.origin;
    const glm::dvec3 ecef(placed.geoFrame.localToEcef * glm::dvec4(centre, 1.0));
    EXPECT_NEAR(ecef.x, 3.9e6 + 1.0, 1e-3);
    EXPECT_NEAR(ecef.y, 3.0e5 - 3.0, 1e-3);
    EXPECT_NEAR(ecef.z, 5.0e6 + 2.0, 1e-3);
}

TEST(GltfLoader, QuantizedPositionsAndSmallIndexTypes) {
    TempDir tmp;
    // The box corners as normalized unsigned shorts (stride 8, KHR_mesh_quantization
    // style) scaled by the node, and as plain signed bytes; indices as u8 and u16.
    std::string bin;
    auto put16 = [&](uint16_t v) { bin.append(reinterpret_cast<const char*>(&v), 2); };
    for (int i = 0; i < 8; ++i) {
        for (int d = 0; d < 3; ++d) put16((i >> d) & 1 ? 65535 : 0);
        put16(0);  // padding to the 4-byte aligned stride
    }
    const size_t bytePos = bin.size();
    for (int i = 0; i < 8; ++i) {
        for (int d = 0; d < 3; ++d) bin += char((i >> d) & 1 ? 3 : -2);
        bin += char(0);
    }
    const size_t u8Idx = bin.size();
    for (uint32_t k : kBoxIndices) bin += char(k);
    while (bin.size() % 4) bin += char(0);
    const size_t u16Idx = bin.size();
    for (uint32_t k : kBoxIndices) put16(uint16_t(k));
    json doc = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_mesh_quantization"}},
        {"extensionsRequired", {"KHR_mesh_quantization"}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0, 1}}}})},
        {"nodes", json::array({{{"mesh", 0}, {"scale", {4.0, 2.0, 1.0}}, {"name", "shorts"}},
                               {{"mesh", 1}, {"translation", {10.0, 0.0, 0.0}}, {"name", "bytes"}}})},
        {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"indices", 2}}})}},
                                {{"primitives", json::array({{{"attributes", {{"POSITION", 1}}}, {"indices", 3}}})}}})},
        {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5123}, {"normalized", true}, {"count", 8}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}},
                                   {{"bufferView", 1}, {"componentType", 5120}, {"count", 8}, {"type", "VEC3"}, {"min", {-2, -2, -2}}, {"max", {3, 3, 3}}},
                                   {{"bufferView", 2}, {"componentType", 5121}, {"count", 36}, {"type", "SCALAR"}},
                                   {{"bufferView", 3}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", bytePos}, {"byteStride", 8}},
                                     {{"buffer", 0}, {"byteOffset", bytePos}, {"byteLength", u8Idx - bytePos}, {"byteStride", 4}},
                                     {{"buffer", 0}, {"byteOffset", u8Idx}, {"byteLength", 36}},
                                     {{"buffer", 0}, {"byteOffset", u16Idx}, {"byteLength", 72}}})},
        {"buffers", json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}})}};
    LoadOptions keep;
    keep.zUp = true;
    LoadedModel m = loadGltf(tmp.file("quantized.gltf", doc.dump()).string(), keep);
    checkInvariants(m);
    ASSERT_EQ(m.objectNames, (std::vector<std::string>{"shorts", "bytes"}));
    auto objectBounds = [&](size_t b) {
        glm::dvec3 lo(1e30), hi(-1e30);
        const auto& r = m.mesh.buildings[b];
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
            glm::dvec3 p = m.origin + glm::dvec3(m.mesh.vertices[m.mesh.indices[k]].pos);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        return std::make_pair(lo, hi);
    };
    auto [lo0, hi0] = objectBounds(0);
    EXPECT_NEAR(glm::length(lo0 - glm::dvec3(0, 0, 0)), 0.0, 1e-5);
    EXPECT_NEAR(glm::length(hi0 - glm::dvec3(4, 2, 1)), 0.0, 1e-5);
    auto [lo1, hi1] = objectBounds(1);
    EXPECT_NEAR(glm::length(lo1 - glm::dvec3(8, -2, -2)), 0.0, 1e-5);
    EXPECT_NEAR(glm::length(hi1 - glm::dvec3(13, 3, 3)), 0.0, 1e-5);
    EXPECT_EQ(countClass(m, vedute::city::EdgeClass::Crease), 24u);

    // Sparse values over the box, then over an accessor without a buffer view
    // (zeros): corners 6 and 7 lifted to z = 5.
    json sparse = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    std::string sbin;
    const uint32_t which[2] = {6, 7};
    const float lifted[6] = {0.0f, 1.0f, 5.0f, 1.0f, 1.0f, 5.0f};
    sbin.append(reinterpret_cast<const char*>(which), 8);
    sbin.append(reinterpret_cast<const char*>(lifted), 24);
    sparse["buffers"].push_back({{"byteLength", sbin.size()}, {"uri", "data:application/octet-stream;base64," + base64(sbin)}});
    sparse["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 8}});
    sparse["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 8}, {"byteLength", 24}});
    sparse["accessors"][0]["sparse"] = {{"count", 2}, {"indices", {{"bufferView", 2}, {"componentType", 5125}}}, {"values", {{"bufferView", 3}}}};
    LoadedModel sp = loadGltf(tmp.file("sparse.gltf", sparse.dump()).string(), keep);
    EXPECT_NEAR(sp.mesh.boundsMax.z - sp.mesh.boundsMin.z, 5.0f, 1e-5f);
    EXPECT_EQ(sp.mesh.indices.size(), 36u);
    sparse["accessors"][0].erase("bufferView");
    LoadedModel sz = loadGltf(tmp.file("sparse0.gltf", sparse.dump()).string(), keep);
    // Corners 0..5 all at the origin: only triangles (4, 7, 6) and (2, 6, 7) keep an area.
    EXPECT_EQ(sz.mesh.indices.size(), 6u);
    EXPECT_EQ(warningCount(sz, " degenerate triangles skipped"), 10u);
    EXPECT_NEAR(sz.mesh.boundsMax.z - sz.mesh.boundsMin.z, 5.0f, 1e-5f);
}

TEST(GltfLoader, NegativeScaleKeepsFacesOutward) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 2, 3}), kBoxIndices);
    doc["nodes"][0]["scale"] = {-1.0, 1.0, 1.0};
    LoadedModel m = loadGltf(tmp.file("mirror.gltf", doc.dump()).string(), {});
    checkInvariants(m);
    glm::vec3 centre = (m.mesh.boundsMin + m.mesh.boundsMax) * 0.5f;
    for (size_t t = 0; t < m.mesh.indices.size(); t += 3) {
        const auto& v = m.mesh.vertices[m.mesh.indices[t]];
        EXPECT_GT(glm::dot(v.normal, v.pos - centre), 0.0f) << "triangle " << t / 3;
    }
}

TEST(GltfLoader, NodeHierarchyTransformsAccumulate) {
    TempDir tmp;
    json doc = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices);
    // root (translate x 100) -> child (rotate 90 degrees about glTF y, matrix) -> mesh node (scale 2)
    doc["nodes"] = json::array({{{"translation", {100.0, 0.0, 0.0}}, {"children", {1}}, {"name", "root"}},
                                {{"matrix", {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1}}, {"children", {2}}},
                                {{"scale", {2.0, 2.0, 2.0}}, {"mesh", 0}, {"name", "leaf"}}});
    LoadOptions keep;
    keep.zUp = true;
    LoadedModel m = loadGltf(tmp.file("tree.gltf", doc.dump()).string(), keep);
    ASSERT_EQ(m.objectNames, std::vector<std::string>{"leaf"});
    // Box [0,2]^3 rotated about y (x -> -z, z -> x): x in [0, 2], z in [-2, 0]; then x + 100.
    glm::dvec3 lo = m.origin + glm::dvec3(m.mesh.boundsMin), hi = m.origin + glm::dvec3(m.mesh.boundsMax);
    EXPECT_NEAR(lo.x, 100.0, 1e-5);
    EXPECT_NEAR(hi.x, 102.0, 1e-5);
    EXPECT_NEAR(lo.y, 0.0, 1e-5);
    EXPECT_NEAR(hi.y, 2.0, 1e-5);
    EXPECT_NEAR(lo.z, -2.0, 1e-5);
    EXPECT_NEAR(hi.z, 0.0, 1e-5);
}

TEST(GltfLoader, SharedPositionAccessorAndFeatureSplitCityTiles) {
    auto data = vedute::test::testDataDir();
    if (!data) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    fs::path delft = fs::path(*data) / "city-gltf-cityjson2gltf/delft/delft.gltf";
    fs::path sibbe = fs::path(*data) / "city-gltf-3dbag-sibbe/content/1_1_0.glb";
    if (!fs::exists(delft) || !fs::exists(sibbe)) GTEST_SKIP() << "city glTF data not found";

    // Delft: 570 nodes sharing one POSITION accessor, Z-up (known generator), RD coordinates.
    Expected e = expectedFromJson(gltfJson(delft));
    LoadedModel d = loadGltf(delft.string(), {});
    checkInvariants(d);
    EXPECT_EQ(d.mesh.indices.size() / 3 + warningCount(d, " degenerate triangles skipped"), e.triangles);
    EXPECT_LE(d.mesh.buildings.size(), 570u);
    EXPECT_GT(d.mesh.buildings.size(), 560u);
    EXPECT_NEAR(d.origin.x, (84616.468 + 85140.839) / 2, 0.05);
    EXPECT_NEAR(d.origin.y, (447422.999 + 447750.636) / 2, 0.05);
    EXPECT_NEAR(d.origin.z, -0.47, 0.01);
    EXPECT_NEAR(d.mesh.boundsMax.z, 13.8 + 0.47, 0.01);

    // 3D BAG tile: one mesh, 23 buildings told apart by EXT_mesh_features, named by identificatie.
    LoadedModel s = loadGltf(sibbe.string(), {});
    checkInvariants(s);
    EXPECT_EQ(s.mesh.buildings.size(), 23u);
    EXPECT_EQ(s.mesh.indices.size() / 3 + warningCount(s, " degenerate triangles skipped"), 1903u);
    for (const auto& n : s.objectNames) EXPECT_EQ(n.rfind("NL.IMBAG.Pand.", 0), 0u) << n;
    // The node's Z-up -> Y-up matrix and our Y-up -> Z-up conversion cancel: the
    // positions are the tile's own, which are not levelled (the tileset's
    // transform does that): the accessor's z runs from -945 to 43.
    EXPECT_NEAR(s.mesh.boundsMax.z - s.mesh.boundsMin.z, 43.126 + 945.120, 0.01);
}
