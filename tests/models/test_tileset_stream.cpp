// Tilesets opened for streaming (issue 15, cities larger than memory): the
// whole tile tree without content, in a frame chosen from the root volume;
// each tile's content loaded on its own into that frame, matching the
// every-level load up to the two frames' difference; loads from several
// threads at once the same as one by one; broken input one-line errors.
#include "models/geo_frame.hpp"
#include "models/model.hpp"
#include "models/tileset_export.hpp"
#include "models/tileset_stream.hpp"
#include "models/tileset_tree.hpp"
#include "small_city.hpp"
#include "test_support.hpp"
#include "tileset_test_util.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vector_relational.hpp>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <unistd.h>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <thread>

namespace fs = std::filesystem;
using namespace vedute;
using models::LoadedModel;
using models::StreamedTileset;

namespace {

models::LoadOptions byLevel() {
    models::LoadOptions o;
    o.tileLod = true;
    return o;
}

// The tree readTileset gives, breadth first as the table should number it.
void expectSameTree(const models::tiles::Tile& root, const StreamedTileset& ts) {
    std::vector<const models::tiles::Tile*> order{&root};
    std::vector<uint32_t> parent{city::kNoTile};
    for (size_t k = 0; k < order.size(); ++k)
        for (const auto& c : order[k]->children) order.push_back(&c), parent.push_back(uint32_t(k));
    ASSERT_EQ(ts.tiles.size(), order.size());
    ASSERT_EQ(ts.contents.size(), order.size());
    ASSERT_EQ(ts.names.size(), order.size());
    ASSERT_EQ(ts.tileToModel.size(), order.size());
    const glm::dmat4 tilesetToModel = ts.tileToModel[0] * glm::inverse(root.transform);
    for (uint32_t k = 0; k < order.size(); ++k) {
        const auto& t = ts.tiles[k];
        EXPECT_EQ(ts.names[k], order[k]->name);
        EXPECT_EQ(ts.contents[k], order[k]->contents) << ts.names[k];
        EXPECT_EQ(t.parent, parent[k]) << ts.names[k];
        EXPECT_EQ(t.childCount, order[k]->children.size()) << ts.names[k];
        for (uint32_t c = t.firstChild; c < t.firstChild + t.childCount; ++c) EXPECT_EQ(ts.tiles.at(c).parent, k);
        EXPECT_EQ(t.depth, k == 0 ? 0u : ts.tiles[t.parent].depth + 1);
        EXPECT_FLOAT_EQ(t.geometricError, float(order[k]->geometricError));
        EXPECT_EQ(t.add, order[k]->add);
        EXPECT_EQ(t.resident, order[k]->contents.empty()) << "resident only when there is nothing to load";
        EXPECT_EQ(t.objectCount, 0u);
        const glm::dmat4 expected = tilesetToModel * order[k]->transform;
        for (int c = 0; c < 4; ++c)
            EXPECT_LT(glm::length(ts.tileToModel[k][c] - expected[c]), 1e-6) << ts.names[k] << " column " << c;
    }
}

// A model-frame point in a frame both loads share: ECEF for earth-centred ones, else the tileset's own.
glm::dvec3 shared(const glm::dvec3& origin, const models::GeoFrame& frame, glm::vec3 p) {
    const glm::dvec3 local = origin + glm::dvec3(p);
    return frame.geocentric ? glm::dvec3(frame.localToEcef * glm::dvec4(local, 1.0)) : local;
}
glm::dvec3 shared(const LoadedModel& m, glm::vec3 p) { return shared(m.origin, m.geoFrame, p); }

// Per content file: its objects, in order.
std::map<std::string, std::vector<uint32_t>> objectsByContent(const LoadedModel& m) {
    std::map<std::string, std::vector<uint32_t>> out;
    for (uint32_t b = 0; b < m.mesh.buildings.size(); ++b) out[tileset_test::contentOf(m, b)].push_back(b);
    return out;
}

struct Compared {
    size_t objects = 0, triangles = 0;
    double worst = 0.0;  // m, the largest vertex distance in the shared frame
};

// The streamed tile `s`'s objects against the same content's in the whole
// load: names, tiles, triangles and their vertices (in order, so winding too).
void compareTile(const LoadedModel& whole, const LoadedModel& s, uint32_t tile, Compared& out) {
    const auto wholeByContent = objectsByContent(whole);
    for (const auto& [content, objects] : objectsByContent(s)) {
        ASSERT_TRUE(wholeByContent.count(content)) << content << " streamed but not in the whole load";
        const std::vector<uint32_t>& other = wholeByContent.at(content);
        ASSERT_EQ(objects.size(), other.size()) << content;
        for (size_t k = 0; k < objects.size(); ++k) {
            const city::BuildingRange& a = s.mesh.buildings[objects[k]];
            const city::BuildingRange& b = whole.mesh.buildings[other[k]];
            EXPECT_EQ(a.tile, tile);
            EXPECT_EQ(s.objectNames[objects[k]], whole.objectNames[other[k]]);
            ASSERT_EQ(a.indexCount, b.indexCount) << content << " object " << k;
            for (uint32_t i = 0; i < a.indexCount; ++i) {
                const glm::vec3 p = s.mesh.vertices[s.mesh.indices[a.firstIndex + i]].pos;
                const glm::vec3 q = whole.mesh.vertices[whole.mesh.indices[b.firstIndex + i]].pos;
                out.worst = std::max(out.worst, glm::length(shared(s, p) - shared(whole, q)));
            }
            ++out.objects;
            out.triangles += a.indexCount / 3;
        }
    }
}

// Every tile streamed and compared with the every-level load; returns what was compared.
Compared streamAndCompare(const StreamedTileset& ts, const LoadedModel& whole, std::vector<LoadedModel>* tilesOut = nullptr) {
    Compared c;
    for (uint32_t t = 0; t < ts.tiles.size(); ++t) {
        if (ts.contents[t].empty()) continue;
        bool allThere = true;
        for (const auto& f : ts.contents[t]) allThere = allThere && fs::exists(f);
        const std::string error = test::errorOf([&] {
            LoadedModel m = models::loadStreamedTile(ts, t, {});
            EXPECT_EQ(m.geoFrame.geocentric, ts.geoFrame.geocentric);
            EXPECT_EQ(m.origin, ts.origin);
            EXPECT_TRUE(m.mesh.tiles.empty());
            EXPECT_EQ(m.mesh.groundIndexCount, 0u);
            EXPECT_EQ(m.mesh.groundFirstIndex, m.mesh.indices.size());
            EXPECT_EQ(m.objectNames.size(), m.mesh.buildings.size());
            EXPECT_EQ(m.attributes.objects(), m.mesh.buildings.size());
            for (const auto& v : m.mesh.vertices) {
                ASSERT_TRUE(glm::all(glm::greaterThanEqual(v.pos, m.mesh.boundsMin)) &&
                            glm::all(glm::lessThanEqual(v.pos, m.mesh.boundsMax)));
                ASSERT_LE(glm::length(v.pos - ts.tiles[t].centre), ts.tiles[t].radius + 0.01f) << ts.names[t];
            }
            compareTile(whole, m, t, c);
            if (tilesOut) tilesOut->push_back(std::move(m));
        });
        if (allThere) {
            EXPECT_EQ(error, "") << ts.names[t];
        } else {
            EXPECT_NE(error.find(ts.names[t] + ": "), std::string::npos) << "the error names the tile: " << error;
            EXPECT_EQ(error.find('\n'), std::string::npos) << error;
        }
    }
    return c;
}

// Share of triangle area of every streamed tile that is roofs and walls (tileset_test::addUprightArea).
double uprightShare(const std::vector<LoadedModel>& models, double deg) {
    double upright = 0.0, all = 0.0;
    for (const LoadedModel& m : models) tileset_test::addUprightArea(m.mesh, deg, upright, all);
    return all > 0 ? upright / all : 0.0;
}

TEST(TilesetStream, Sibbe3dBagStreamedTileByTileMatchesTheLevelsLoad) {
    VEDUTE_REQUIRE_DATA("city-gltf-3dbag-sibbe/tileset.json");
    const StreamedTileset ts = models::openStreamedTileset(file, {});
    std::vector<std::string> warnings;
    const models::tiles::Tile root = models::tiles::readTileset(file, warnings);
    expectSameTree(root, ts);
    ASSERT_TRUE(ts.geoFrame.geocentric) << ts.geoFrame.describe();
    EXPECT_NEAR(ts.geoFrame.latitudeDeg, 50.84, 0.05);  // Sibbe, Limburg
    EXPECT_NEAR(ts.geoFrame.longitudeDeg, 5.85, 0.05);
    EXPECT_NEAR(ts.boundsMin.z, 0.0f, 1e-3f) << "the frame's origin at the root region's bottom";
    // The table's memory: at least its tiles, matrices and paths, and not much more.
    uint64_t payload = sizeof(ts) + ts.tiles.size() * (sizeof(city::MeshTile) + sizeof(glm::dmat4));
    for (const auto& files : ts.contents)
        for (const auto& f : files) payload += f.size();
    EXPECT_GE(ts.hostBytes(), payload);
    EXPECT_LE(ts.hostBytes(), 2 * payload + 128 * ts.tiles.size());

    const LoadedModel whole = models::loadModel(file, byLevel());
    std::vector<LoadedModel> streamed;
    const Compared c = streamAndCompare(ts, whole, &streamed);
    EXPECT_EQ(c.objects, whole.mesh.buildings.size()) << "every object of the whole load streamed once";
    EXPECT_EQ(c.triangles, whole.mesh.indices.size() / 3);
    EXPECT_LT(c.worst, 1e-3) << "vertices in ECEF, m";
    EXPECT_GE(uprightShare(streamed, 10.0), 0.75);
    // Every streamed vertex inside the root region's box.
    for (const LoadedModel& m : streamed) {
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(m.mesh.boundsMin, ts.boundsMin - 0.01f)));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(m.mesh.boundsMax, ts.boundsMax + 0.01f)));
    }
    // For the report: how far the streaming frame lies from the whole load's.
    const glm::dvec3 wholeEast(whole.geoFrame.localToEcef[0]), streamEast(ts.geoFrame.localToEcef[0]);
    std::cout << "streaming frame origin " << glm::length(ts.geoFrame.originEcef - whole.geoFrame.originEcef)
              << " m from the whole load's, axes " << glm::degrees(std::acos(std::min(1.0, glm::dot(wholeEast, streamEast))))
              << " deg apart; worst vertex " << c.worst * 1000.0 << " mm\n";
}

// A synthetic city written as a tileset (local or earth-centred root
// transform), streamed: the same tiles and vertices as the every-level load.
void expectExportStreamsLikeTheWholeLoad(const std::string& name, const models::GeoFrame& frame) {
    const city::City c = test::generatedCity(300, 3);
    const city::CityMesh mesh = city::meshCity(c);
    const fs::path dir = fs::temp_directory_path() / ("vedute_tileset_stream_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 60;
    const auto summary = models::writeTileset((dir / "tileset.json").string(), mesh, glm::dvec3(1000.0, -2000.0, 3.0),
                                              frame, {}, opts);
    ASSERT_GE(summary.depth, 2);
    const std::string path = (dir / "tileset.json").string();
    const StreamedTileset ts = models::openStreamedTileset(path, {});
    EXPECT_EQ(ts.geoFrame.geocentric, frame.geocentric);
    EXPECT_NEAR(ts.boundsMin.z, 0.0f, 1e-3f);
    const LoadedModel whole = models::loadModel(path, byLevel());
    ASSERT_EQ(ts.tiles.size(), whole.mesh.tiles.size()) << "every tile has content in or below it";
    for (size_t k = 0; k < ts.tiles.size(); ++k) {
        const city::MeshTile &a = ts.tiles[k], &b = whole.mesh.tiles[k];
        EXPECT_EQ(a.parent, b.parent);
        EXPECT_EQ(a.firstChild, b.firstChild);
        EXPECT_EQ(a.childCount, b.childCount);
        EXPECT_EQ(a.geometricError, b.geometricError);
        EXPECT_NEAR(a.radius, b.radius, 1e-3f);
        EXPECT_LT(glm::length(shared(ts.origin, ts.geoFrame, a.centre) -
                              shared(whole, b.centre)),
                  2e-3)
            << "tile " << k;
    }
    std::vector<LoadedModel> streamed;
    const Compared cmp = streamAndCompare(ts, whole, &streamed);
    EXPECT_EQ(cmp.objects, whole.mesh.buildings.size());
    EXPECT_EQ(cmp.triangles, whole.mesh.indices.size() / 3);
    EXPECT_LT(cmp.worst, 1e-3) << name;
    // Upright as the whole load (east-north-up at its centre, as the
    // streaming frame is at the root box's): the union's height range is
    // its. (The city as written lies flat in the frame 2 km away: earth-
    // centred, its height range is 13 cm more in either.)
    float lo = std::numeric_limits<float>::max(), hi = -lo;
    for (const LoadedModel& m : streamed) lo = std::min(lo, m.mesh.boundsMin.z), hi = std::max(hi, m.mesh.boundsMax.z);
    EXPECT_NEAR(hi - lo, whole.mesh.boundsMax.z - whole.mesh.boundsMin.z, 0.02f) << name;
    fs::remove_all(dir);
}

TEST(TilesetStream, AnExportedCityStreamsLikeItsWholeLoad) {
    expectExportStreamsLikeTheWholeLoad("local", {});
}

TEST(TilesetStream, AnEarthCentredExportStreamsLikeItsWholeLoad) {
    expectExportStreamsLikeTheWholeLoad("geo", models::enuFrameAt(models::geodeticToEcef(35.68, 139.77, 40.0)));
}

// What a loaded tile holds, field by field (no padding bytes).
std::string modelBytes(const LoadedModel& m) {
    std::string out;
    auto put = [&](const auto& v) { out.append(reinterpret_cast<const char*>(&v), sizeof(v)); };
    for (const auto& v : m.mesh.vertices) put(v.pos), put(v.normal), put(v.surface), put(v.landmark), put(v.building), put(v.hint);
    for (uint32_t i : m.mesh.indices) put(i);
    for (const auto& e : m.mesh.edges) put(e.p0), put(e.p1), put(e.n0), put(e.n1), put(e.cls), put(e.importance), put(e.building);
    for (const auto& b : m.mesh.buildings)
        put(b.firstIndex), put(b.indexCount), put(b.firstEdge), put(b.edgeCount), put(b.patch), put(b.generalized),
            put(b.trees), put(b.floorHeight), put(b.tile);
    for (const auto& h : m.mesh.hintColors) put(h);
    put(m.mesh.boundsMin), put(m.mesh.boundsMax), put(m.origin);
    for (size_t k = 0; k < m.objectNames.size(); ++k) {
        out += m.objectNames[k] + '\0';
        for (const auto& e : m.attributes.of(k)) out.append(e.key).append(1, '=').append(e.value).append(1, '\0');
    }
    for (const auto& w : m.warnings) out += w + '\n';
    return out;
}

TEST(TilesetStream, FourThreadsLoadTheSameBytesAsOneByOne) {
    const city::City c = test::generatedCity(200, 4);
    const city::CityMesh mesh = city::meshCity(c);
    const fs::path dir = fs::temp_directory_path() / ("vedute_tileset_stream_threads_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    models::TilesetExportOptions opts;
    opts.maxObjectsPerTile = 40;
    models::writeTileset((dir / "tileset.json").string(), mesh, glm::dvec3(0.0), {}, {}, opts);
    const StreamedTileset ts = models::openStreamedTileset((dir / "tileset.json").string(), {});
    ASSERT_GT(ts.tiles.size(), 4u);
    std::vector<std::string> one(ts.tiles.size());
    for (uint32_t t = 0; t < ts.tiles.size(); ++t) one[t] = modelBytes(models::loadStreamedTile(ts, t, {}));
    // Each thread loads every tile, starting at its own quarter, all at once.
    std::vector<std::vector<std::string>> got(4, std::vector<std::string>(ts.tiles.size()));
    std::atomic<int> failures{0};
    std::vector<std::thread> threads;
    for (uint32_t w = 0; w < 4; ++w)
        threads.emplace_back([&, w] {
            const uint32_t n = uint32_t(ts.tiles.size());
            for (uint32_t i = 0; i < n; ++i) {
                const uint32_t t = (i + w * n / 4) % n;
                try {
                    got[w][t] = modelBytes(models::loadStreamedTile(ts, t, {}));
                } catch (...) {
                    ++failures;
                }
            }
        });
    for (auto& t : threads) t.join();
    EXPECT_EQ(failures.load(), 0);
    for (uint32_t w = 0; w < 4; ++w)
        for (uint32_t t = 0; t < ts.tiles.size(); ++t) EXPECT_TRUE(got[w][t] == one[t]) << "thread " << w << ", tile " << t;
    fs::remove_all(dir);
}

std::string oneLineError(const std::function<void()>& f) {
    const std::string e = test::errorOf(f);
    EXPECT_FALSE(e.empty()) << "expected an error";
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    return e;
}

TEST(TilesetStream, BrokenTilesetsAndTilesAreOneLineErrors) {
    const std::string bad = test::writeTestFile("stream_", "tileset.json", "{\"asset\": {\"version\": \"1.1\"}, \"root\": [");
    EXPECT_NE(oneLineError([&] { models::openStreamedTileset(bad, {}); }).find(bad), std::string::npos);

    const std::string noVolume = test::writeTestFile(
        "stream_", "novolume.json",
        R"({"asset": {"version": "1.1"}, "geometricError": 10, "root": {"geometricError": 10, "content": {"uri": "a.glb"}}})");
    const std::string e = oneLineError([&] { models::openStreamedTileset(noVolume, {}); });
    EXPECT_NE(e.find(noVolume), std::string::npos) << e;
    EXPECT_NE(e.find("bounding volume"), std::string::npos) << e;

    const std::string missing = test::writeTestFile("stream_", "missing.json", R"({"asset": {"version": "1.1"},
        "root": {"geometricError": 10, "boundingVolume": {"box": [0, 0, 5, 10, 0, 0, 0, 10, 0, 0, 0, 5]},
                 "children": [{"geometricError": 0, "boundingVolume": {"box": [0, 0, 5, 5, 0, 0, 0, 5, 0, 0, 0, 5]},
                               "content": {"uri": "nowhere.glb"}}]}})");
    const StreamedTileset ts = models::openStreamedTileset(missing, {});
    ASSERT_EQ(ts.tiles.size(), 2u);
    EXPECT_TRUE(ts.tiles[0].resident);
    EXPECT_FALSE(ts.tiles[1].resident);
    const std::string m = oneLineError([&] { models::loadStreamedTile(ts, 1, {}); });
    EXPECT_EQ(m.rfind(ts.names[1] + ": ", 0), 0u) << m;
    EXPECT_NE(m.find("nowhere.glb"), std::string::npos) << m;
    for (uint32_t out : {2u, 1000u, city::kNoTile}) {
        const std::string r = oneLineError([&] { models::loadStreamedTile(ts, out, {}); });
        EXPECT_NE(r.find("out of range"), std::string::npos) << r;
        EXPECT_NE(r.find(missing), std::string::npos) << r;
    }
    EXPECT_NE(oneLineError([&] { models::loadStreamedTile(StreamedTileset{}, 0, {}); }).find("out of range"), std::string::npos);
}

// The frame from the root volume alone: a sphere through a transform (its
// centre, bottom at z = 0), and a region (east-north-up at its middle,
// moved down to its lowest corner).
TEST(TilesetStream, TheFrameComesFromTheRootVolume) {
    const std::string sphere = test::writeTestFile("stream_", "sphere.json", R"({"asset": {"version": "1.0"},
        "root": {"geometricError": 10, "transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 100,0,0,1],
                 "boundingVolume": {"sphere": [10, 20, 30, 5]}}})");
    const StreamedTileset s = models::openStreamedTileset(sphere, {});
    EXPECT_FALSE(s.geoFrame.geocentric);
    EXPECT_EQ(s.origin, glm::dvec3(110.0, 20.0, 25.0));
    EXPECT_EQ(s.boundsMin, glm::vec3(-5.0f, -5.0f, 0.0f));
    EXPECT_EQ(s.boundsMax, glm::vec3(5.0f, 5.0f, 10.0f));
    EXPECT_EQ(s.tiles[0].centre, glm::vec3(0.0f, 0.0f, 5.0f));
    EXPECT_TRUE(s.tiles[0].resident) << "no content";

    // Sibbe's root region: about 4 km square, 115 to 228 m high.
    const std::string region = test::writeTestFile("stream_", "region.json", R"({"asset": {"version": "1.1"},
        "root": {"geometricError": 10, "boundingVolume": {"region":
          [0.10160054765815166, 0.8870283716791313, 0.10259914663702543, 0.8876579354215639, 115.0, 228.0]}}})");
    const StreamedTileset r = models::openStreamedTileset(region, {});
    ASSERT_TRUE(r.geoFrame.geocentric);
    EXPECT_NEAR(r.geoFrame.latitudeDeg, glm::degrees(0.5 * (0.8870283716791313 + 0.8876579354215639)), 1e-9);
    EXPECT_NEAR(r.geoFrame.longitudeDeg, glm::degrees(0.5 * (0.10160054765815166 + 0.10259914663702543)), 1e-9);
    EXPECT_NEAR(r.boundsMin.z, 0.0f, 1e-3f);
    // The corners at 115 m lie below the middle's 115 m by the Earth's curve (about 0.6 m over 2.8 km).
    EXPECT_LT(r.geoFrame.heightM, 115.0);
    EXPECT_GT(r.geoFrame.heightM, 113.0);
    // About as wide and long as the region's middle lines (the edges' chords).
    auto at = [](double lat, double lon) { return models::geodeticToEcef(glm::degrees(lat), glm::degrees(lon), 115.0); };
    const double midLat = 0.5 * (0.8870283716791313 + 0.8876579354215639);
    const double midLon = 0.5 * (0.10160054765815166 + 0.10259914663702543);
    const double wide = glm::length(at(midLat, 0.10160054765815166) - at(midLat, 0.10259914663702543));
    const double deep = glm::length(at(0.8870283716791313, midLon) - at(0.8876579354215639, midLon));
    EXPECT_NEAR(r.boundsMax.x - r.boundsMin.x, wide, 50.0);
    EXPECT_NEAR(r.boundsMax.y - r.boundsMin.y, deep, 5.0);
    EXPECT_NEAR(r.boundsMax.x, -r.boundsMin.x, 1.0) << "the frame at the region's middle";
}

}  // namespace
