#include "core/error.hpp"
#include "models/model.hpp"
#include "test_support.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using vedute::city::EdgeClass;
using vedute::city::SurfaceClass;
using vedute::models::LoadedModel;
using vedute::models::loadOsm;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
    return vedute::test::writeTestFile("vedute_osm_", name, text);
}

using vedute::test::errorOf;

// Sum of N over warnings "N building(s) skipped: ...".
int skippedInWarnings(const LoadedModel& m) {
    int n = 0;
    const std::regex re(R"(^(\d+) buildings? skipped)");
    for (const auto& w : m.warnings) {
        std::smatch s;
        if (std::regex_search(w, s, re)) n += std::stoi(s[1]);
    }
    return n;
}

// Every undirected edge (welded by exact position) of object o used by exactly two triangles.
bool watertight(const LoadedModel& m, size_t o) {
    const auto& r = m.mesh.buildings[o];
    std::map<std::tuple<float, float, float>, uint32_t> ids;
    auto id = [&](uint32_t v) {
        const glm::vec3 p = m.mesh.vertices[v].pos;
        return ids.try_emplace({p.x, p.y, p.z}, static_cast<uint32_t>(ids.size())).first->second;
    };
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (uint32_t k = r.firstIndex; k + 2 < r.firstIndex + r.indexCount; k += 3)
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = id(m.mesh.indices[k + e]), b = id(m.mesh.indices[k + (e + 1) % 3]);
            if (a == b) return false;
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    for (const auto& [edge, n] : uses)
        if (n != 2) return false;
    return !uses.empty();
}

struct Box {
    glm::vec3 lo{1e30f}, hi{-1e30f};
};
Box objectBox(const LoadedModel& m, size_t o) {
    Box b;
    const auto& r = m.mesh.buildings[o];
    for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
        b.lo = glm::min(b.lo, m.mesh.vertices[m.mesh.indices[k]].pos);
        b.hi = glm::max(b.hi, m.mesh.vertices[m.mesh.indices[k]].pos);
    }
    return b;
}

double classArea(const LoadedModel& m, size_t o, SurfaceClass c) {
    const auto& r = m.mesh.buildings[o];
    double a = 0.0;
    for (uint32_t k = r.firstIndex; k + 2 < r.firstIndex + r.indexCount; k += 3) {
        const auto& v0 = m.mesh.vertices[m.mesh.indices[k]];
        if (v0.surface != c) continue;
        const glm::vec3 p1 = m.mesh.vertices[m.mesh.indices[k + 1]].pos, p2 = m.mesh.vertices[m.mesh.indices[k + 2]].pos;
        a += 0.5 * glm::length(glm::cross(p1 - v0.pos, p2 - v0.pos));
    }
    return a;
}

size_t objectIndex(const LoadedModel& m, const std::string& name) {
    for (size_t k = 0; k < m.objectNames.size(); ++k)
        if (m.objectNames[k] == name) return k;
    ADD_FAILURE() << name << " not loaded";
    return 0;
}

// Writes OSM XML; nodes from metres east/north of a reference point.
class OsmWriter {
public:
    int64_t node(double east, double north) {
        // WGS84 radii of curvature at the reference latitude (as the loader projects).
        const double a = 6378137.0, e2 = 6.69437999014e-3, pi = 3.14159265358979323846;
        const double phi = kLat * pi / 180.0, s = std::sin(phi), w = std::sqrt(1.0 - e2 * s * s);
        const double rN = a / w, rM = a * (1.0 - e2) / (w * w * w);
        const double lon = kLon + east / (rN * std::cos(phi) * pi / 180.0), lat = kLat + north / (rM * pi / 180.0);
        const int64_t id = nextNode_++;
        std::ostringstream s2;
        s2.precision(12);
        s2 << "  <node id=\"" << id << "\" lat=\"" << lat << "\" lon=\"" << lon << "\"/>\n";
        nodes_ += s2.str();
        return id;
    }
    // A way through new nodes at the given corners; closed unless told.
    int64_t way(std::initializer_list<glm::dvec2> corners, const std::map<std::string, std::string>& tags,
                bool close = true) {
        std::vector<int64_t> ids;
        for (glm::dvec2 c : corners) ids.push_back(node(c.x, c.y));
        if (close) ids.push_back(ids.front());
        return wayOf(ids, tags);
    }
    int64_t wayOf(const std::vector<int64_t>& ids, const std::map<std::string, std::string>& tags) {
        const int64_t id = nextWay_++;
        ways_ += "  <way id=\"" + std::to_string(id) + "\">\n";
        for (int64_t n : ids) ways_ += "    <nd ref=\"" + std::to_string(n) + "\"/>\n";
        ways_ += tagsXml(tags) + "  </way>\n";
        return id;
    }
    int64_t relation(const std::vector<std::pair<int64_t, std::string>>& members,
                     const std::map<std::string, std::string>& tags) {
        const int64_t id = nextRel_++;
        rels_ += "  <relation id=\"" + std::to_string(id) + "\">\n";
        for (const auto& [ref, role] : members)
            rels_ += "    <member type=\"way\" ref=\"" + std::to_string(ref) + "\" role=\"" + role + "\"/>\n";
        rels_ += tagsXml(tags) + "  </relation>\n";
        return id;
    }
    std::string xml() const { return "<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\">\n" + nodes_ + ways_ + rels_ + "</osm>\n"; }

    static constexpr double kLat = 50.0, kLon = 10.0;

private:
    static std::string tagsXml(const std::map<std::string, std::string>& tags) {
        std::string s;
        for (const auto& [k, v] : tags) s += "    <tag k=\"" + k + "\" v=\"" + v + "\"/>\n";
        return s;
    }
    std::string nodes_, ways_, rels_;
    int64_t nextNode_ = 1, nextWay_ = 100, nextRel_ = 1000;
};

std::string wayName(int64_t id) { return "way/" + std::to_string(id); }

}  // namespace

TEST(Osm, EveryDataFileLoadsAllItsBuildings) {
    auto dir = vedute::test::testDataDir();
    if (!dir) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const fs::path folder = fs::path(*dir) / "osm-buildings";
    ASSERT_TRUE(fs::is_directory(folder));
    int files = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().extension() != ".osm") continue;
        ++files;
        // Count building ways and multipolygon relations independently.
        pugi::xml_document doc;
        ASSERT_TRUE(doc.load_file(entry.path().c_str()));
        auto isBuilding = [](const pugi::xml_node& n) {
            bool b = false, multipolygon = false;
            for (const auto& t : n.children("tag")) {
                const std::string k = t.attribute("k").as_string(), v = t.attribute("v").as_string();
                if ((k == "building" || k == "building:part") && v != "no") b = true;
                if (k == "type" && v == "multipolygon") multipolygon = true;
            }
            return std::pair{b, multipolygon};
        };
        int expected = 0;
        for (const auto& w : doc.child("osm").children("way")) expected += isBuilding(w).first ? 1 : 0;
        for (const auto& r : doc.child("osm").children("relation")) {
            auto [b, mp] = isBuilding(r);
            expected += b && mp ? 1 : 0;
        }
        const LoadedModel m = loadOsm(entry.path().string(), {});
        EXPECT_EQ(m.format, "OSM");
        EXPECT_GT(m.mesh.buildings.size(), 0u);
        EXPECT_EQ(m.objectNames.size(), m.mesh.buildings.size());
        EXPECT_EQ(static_cast<int>(m.mesh.buildings.size()) + skippedInWarnings(m), expected) << entry.path();
        // The origin is the data's lon/lat; positions are local metres.
        EXPECT_GT(std::abs(m.origin.x) + std::abs(m.origin.y), 1.0);
        EXPECT_LT(glm::length(m.mesh.boundsMax - m.mesh.boundsMin), 5000.0f);
        EXPECT_GE(m.mesh.boundsMin.z, 0.0f);
        // Closed solids, but for the (reported) self-intersecting outlines.
        std::set<std::string> reportedOpen;
        for (const auto& w : m.warnings)
            if (w.find("drawn with gaps") != std::string::npos)
                for (size_t k = 0; k < m.objectNames.size(); ++k)
                    if (w.find(m.objectNames[k] + ",") != std::string::npos || w.find(m.objectNames[k] + ")") != std::string::npos)
                        reportedOpen.insert(m.objectNames[k]);
        for (size_t o = 0; o < m.mesh.buildings.size(); ++o)
            EXPECT_EQ(watertight(m, o), !reportedOpen.count(m.objectNames[o])) << entry.path() << " " << m.objectNames[o];
        EXPECT_LE(reportedOpen.size(), 1u);  // osmnx way/275490781 crosses itself
    }
    EXPECT_EQ(files, 3);
}

TEST(Osm, HamburgHeightsAndRoofs) {
    auto dir = vedute::test::testDataDir();
    if (!dir) GTEST_SKIP() << "test data not found (set VEDUTE_TEST_DATA)";
    const LoadedModel m = loadOsm((fs::path(*dir) / "osm-buildings" / "hamburg_hagenbeck.osm").string(), {});
    // Sloped roofs (gabled/hipped/pyramidal on rectangles) make ridges and hips.
    std::map<EdgeClass, int> cls;
    for (const auto& e : m.mesh.edges) ++cls[e.cls];
    EXPECT_GT(cls[EdgeClass::Ridge], 0);
    EXPECT_GT(cls[EdgeClass::Eave], 0);
    EXPECT_GT(cls[EdgeClass::GroundOutline], 0);
    EXPECT_GT(cls[EdgeClass::RoofOutline], 0);
    // Unsupported shapes listed in one warning.
    bool listed = false;
    for (const auto& w : m.warnings)
        if (w.find("roof shapes not supported, drawn flat:") != std::string::npos &&
            w.find("quadruple_saltbox") != std::string::npos)
            listed = true;
    EXPECT_TRUE(listed);
    EXPECT_NEAR(m.origin.y, 53.5965, 0.01);  // lat
    EXPECT_NEAR(m.origin.x, 9.9394, 0.01);   // lon
}

TEST(Osm, TagsAreHonoured) {
    OsmWriter w;
    // Gable, 10 m x 20 m, height 20 with a 4 m roof.
    const int64_t gable = w.way({{0, 0}, {20, 0}, {20, 10}, {0, 10}},
                                {{"building", "house"}, {"height", "20"}, {"roof:shape", "gabled"}, {"roof:height", "4"}});
    const int64_t levels = w.way({{40, 0}, {50, 0}, {50, 10}, {40, 10}}, {{"building", "yes"}, {"building:levels", "4"}});
    const int64_t lifted = w.way({{60, 0}, {70, 0}, {70, 10}, {60, 10}},
                                 {{"building:part", "yes"}, {"height", "15 m"}, {"min_height", "5"}});
    const int64_t feet = w.way({{80, 0}, {90, 0}, {90, 10}, {80, 10}}, {{"building", "yes"}, {"height", "40 ft"}});
    const int64_t minLevel = w.way({{100, 0}, {110, 0}, {110, 10}, {100, 10}},
                                   {{"building", "yes"}, {"building:levels", "5"}, {"building:min_level", "2"}});
    const int64_t plain = w.way({{120, 0}, {130, 0}, {130, 10}, {120, 10}}, {{"building", "yes"}});
    const int64_t pyramid = w.way({{140, 0}, {150, 0}, {150, 10}, {140, 10}},
                                  {{"building", "yes"}, {"building:levels", "2"}, {"roof:shape", "pyramidal"}});
    const int64_t hip = w.way({{160, 0}, {180, 0}, {180, 12}, {160, 12}},
                              {{"building", "yes"}, {"height", "12"}, {"min_height", "3"}, {"roof:shape", "hipped"},
                               {"roof:height", "3"}});
    const int64_t lGable = w.way({{0, 30}, {20, 30}, {20, 40}, {10, 40}, {10, 50}, {0, 50}},
                                 {{"building", "yes"}, {"roof:shape", "gabled"}});
    const int64_t dome = w.way({{40, 30}, {50, 30}, {50, 40}, {40, 40}}, {{"building", "yes"}, {"roof:shape", "dome"}});
    const int64_t onion = w.way({{60, 30}, {70, 30}, {70, 40}, {60, 40}}, {{"building", "yes"}, {"roof:shape", "onion"}});
    w.way({{80, 30}, {90, 30}, {90, 40}, {80, 40}}, {{"building", "no"}});  // not a building
    w.way({{100, 30}, {110, 30}, {110, 40}}, {{"building", "yes"}}, false);  // unclosed: skipped
    w.wayOf({1, 2, 999999, 1}, {{"building", "yes"}});                       // a missing node: skipped
    // A courtyard block from a multipolygon: outer split over two ways, one inner ring.
    const int64_t n0 = w.node(0, 100), n1 = w.node(30, 100), n2 = w.node(30, 130), n3 = w.node(0, 130);
    const int64_t outerA = w.wayOf({n0, n1, n2}, {});
    const int64_t outerB = w.wayOf({n0, n3, n2}, {});  // runs the other way: reversed when joined
    const int64_t inner = w.way({{10, 110}, {20, 110}, {20, 120}, {10, 120}}, {});
    const int64_t court = w.relation({{outerA, "outer"}, {outerB, "outer"}, {inner, "inner"}},
                                     {{"type", "multipolygon"}, {"building", "apartments"}, {"height", "10"}});

    const LoadedModel m = loadOsm(writeTemp("tags.osm", w.xml()), {});
    EXPECT_EQ(m.mesh.buildings.size(), 12u);
    EXPECT_EQ(skippedInWarnings(m), 2);

    {
        const size_t o = objectIndex(m, wayName(gable));
        const Box b = objectBox(m, o);
        EXPECT_NEAR(b.hi.z, 20.0f, 1e-3f);
        EXPECT_NEAR(b.lo.z, 0.0f, 1e-4f);
        EXPECT_NEAR(b.hi.x - b.lo.x, 20.0f, 0.02f);
        EXPECT_NEAR(b.hi.y - b.lo.y, 10.0f, 0.01f);
        // Walls up to the eave at 16 m; the gable ends reach the ridge.
        bool eave = false;
        for (uint32_t k = m.mesh.buildings[o].firstIndex; k < m.mesh.buildings[o].firstIndex + m.mesh.buildings[o].indexCount; ++k)
            eave = eave || std::abs(m.mesh.vertices[m.mesh.indices[k]].pos.z - 16.0f) < 1e-3f;
        EXPECT_TRUE(eave);
        int ridges = 0;
        const auto& r = m.mesh.buildings[o];
        for (uint32_t k = r.firstEdge; k < r.firstEdge + r.edgeCount; ++k) ridges += m.mesh.edges[k].cls == EdgeClass::Ridge;
        EXPECT_EQ(ridges, 1);
        // The ridge runs along the long (x) side.
        for (uint32_t k = r.firstEdge; k < r.firstEdge + r.edgeCount; ++k) {
            if (m.mesh.edges[k].cls == EdgeClass::Ridge) {
                EXPECT_NEAR(std::abs(m.mesh.edges[k].p1.x - m.mesh.edges[k].p0.x), 20.0f, 0.02f);
            }
        }
    }
    EXPECT_NEAR(objectBox(m, objectIndex(m, wayName(levels))).hi.z, 12.0f, 1e-4f);
    {
        const Box b = objectBox(m, objectIndex(m, wayName(lifted)));
        EXPECT_NEAR(b.lo.z, 5.0f, 1e-4f);
        EXPECT_NEAR(b.hi.z, 15.0f, 1e-4f);
    }
    EXPECT_NEAR(objectBox(m, objectIndex(m, wayName(feet))).hi.z, 40.0f * 0.3048f, 1e-3f);
    {
        const Box b = objectBox(m, objectIndex(m, wayName(minLevel)));
        EXPECT_NEAR(b.lo.z, 6.0f, 1e-4f);
        EXPECT_NEAR(b.hi.z, 15.0f, 1e-4f);
    }
    EXPECT_NEAR(objectBox(m, objectIndex(m, wayName(plain))).hi.z, 9.0f, 1e-4f);  // the default
    {
        // Walls 6 m, then a 30 degree pyramid over the 10 m square: apex 6 + 5 tan 30.
        const Box b = objectBox(m, objectIndex(m, wayName(pyramid)));
        EXPECT_NEAR(b.hi.z, 6.0f + 5.0f * std::tan(30.0f * 3.14159265f / 180.0f), 0.01f);
    }
    {
        const size_t o = objectIndex(m, wayName(hip));
        const Box b = objectBox(m, o);
        EXPECT_NEAR(b.lo.z, 3.0f, 1e-4f);
        EXPECT_NEAR(b.hi.z, 12.0f, 1e-3f);
        int hips = 0;
        const auto& r = m.mesh.buildings[o];
        for (uint32_t k = r.firstEdge; k < r.firstEdge + r.edgeCount; ++k) hips += m.mesh.edges[k].cls == EdgeClass::Hip;
        EXPECT_EQ(hips, 4);
    }
    for (int64_t flat : {lGable, dome, onion}) {
        const size_t o = objectIndex(m, wayName(flat));
        EXPECT_NEAR(objectBox(m, o).hi.z, 9.0f, 1e-4f);
        EXPECT_NEAR(classArea(m, o, SurfaceClass::Roof), flat == lGable ? 300.0 : 100.0, 0.5);
    }
    {
        const size_t o = objectIndex(m, "relation/" + std::to_string(court));
        EXPECT_NEAR(objectBox(m, o).hi.z, 10.0f, 1e-4f);
        EXPECT_NEAR(classArea(m, o, SurfaceClass::Roof), 900.0 - 100.0, 0.5);
        EXPECT_NEAR(classArea(m, o, SurfaceClass::Ground), 900.0 - 100.0, 0.5);
        EXPECT_NEAR(classArea(m, o, SurfaceClass::Wall), (120.0 + 40.0) * 10.0, 1.0);
        // Every wall faces away from the solid: outward on the outer ring, into the courtyard inside.
        const auto& r = m.mesh.buildings[o];
        const Box b = objectBox(m, o);
        const glm::vec2 centre = 0.5f * (glm::vec2(b.lo) + glm::vec2(b.hi));
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; k += 3) {
            const auto& v = m.mesh.vertices[m.mesh.indices[k]];
            if (v.surface != SurfaceClass::Wall) continue;
            const glm::vec2 p = glm::vec2(m.mesh.vertices[m.mesh.indices[k]].pos + m.mesh.vertices[m.mesh.indices[k + 1]].pos +
                                          m.mesh.vertices[m.mesh.indices[k + 2]].pos) /
                                3.0f;
            const bool courtyard = glm::length(p - centre) < 8.0f;
            const float out = glm::dot(glm::vec2(v.normal), p - centre);
            EXPECT_TRUE(courtyard ? out < 0.0f : out > 0.0f);
        }
        int outlines = 0;
        for (uint32_t k = r.firstEdge; k < r.firstEdge + r.edgeCount; ++k)
            outlines += m.mesh.edges[k].cls == EdgeClass::RoofOutline;
        EXPECT_EQ(outlines, 8);
    }
    for (size_t o = 0; o < m.mesh.buildings.size(); ++o) EXPECT_TRUE(watertight(m, o)) << m.objectNames[o];

    // Warnings: roof shapes, the L-shaped gable, the skipped ways.
    auto has = [&](const std::string& s) {
        for (const auto& x : m.warnings)
            if (x.find(s) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(has("2 roof shapes not supported, drawn flat: dome, onion"));
    EXPECT_TRUE(has("1 sloped roofs drawn flat"));
    EXPECT_TRUE(has("1 building skipped: unclosed ring"));
    EXPECT_TRUE(has("1 building skipped: nodes or member ways missing"));
}

TEST(Osm, BuildingPartsReplaceTheirOutline) {
    OsmWriter w;
    const int64_t outline = w.way({{0, 0}, {30, 0}, {30, 20}, {0, 20}}, {{"building", "yes"}, {"height", "5"}});
    const int64_t tower = w.way({{10, 5}, {20, 5}, {20, 15}, {10, 15}}, {{"building:part", "yes"}, {"height", "40"}});
    const int64_t other = w.way({{50, 0}, {60, 0}, {60, 10}, {50, 10}}, {{"building", "yes"}});
    const LoadedModel m = loadOsm(writeTemp("parts.osm", w.xml()), {});
    ASSERT_EQ(m.mesh.buildings.size(), 2u);
    EXPECT_EQ(m.objectNames[0], wayName(tower));
    EXPECT_EQ(m.objectNames[1], wayName(other));
    EXPECT_EQ(skippedInWarnings(m), 1);
    EXPECT_NE(m.warnings[0].find(wayName(outline)), std::string::npos) << m.warnings[0];
}

TEST(Osm, BadInputsFailWithTheFileName) {
    const std::string broken = writeTemp("broken.osm", "<osm><node id='1' lat='1' lon='2'><way></osm>");
    std::string e = errorOf([&] { loadOsm(broken, {}); });
    EXPECT_NE(e.find("broken.osm"), std::string::npos) << e;
    EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
    EXPECT_NE(e.find("line 1"), std::string::npos) << e;

    const std::string notOsm = writeTemp("other.osm", "<gpx><trk/></gpx>");
    e = errorOf([&] { loadOsm(notOsm, {}); });
    EXPECT_NE(e.find("other.osm: not an OSM XML file"), std::string::npos) << e;

    OsmWriter roads;
    roads.way({{0, 0}, {100, 0}}, {{"highway", "residential"}}, false);
    const std::string none = writeTemp("roads.osm", roads.xml());
    e = errorOf([&] { loadOsm(none, {}); });
    EXPECT_NE(e.find("roads.osm: no buildings"), std::string::npos) << e;

    OsmWriter open;
    open.way({{0, 0}, {10, 0}, {10, 10}}, {{"building", "yes"}}, false);
    const std::string allSkipped = writeTemp("open.osm", open.xml());
    e = errorOf([&] { loadOsm(allSkipped, {}); });
    EXPECT_NE(e.find("open.osm: no buildings could be drawn"), std::string::npos) << e;
    EXPECT_NE(e.find("unclosed"), std::string::npos) << e;

    const std::string empty = writeTemp("empty.osm", "");
    e = errorOf([&] { loadOsm(empty, {}); });
    EXPECT_NE(e.find("empty.osm"), std::string::npos) << e;

    for (const std::string& err : {e}) EXPECT_EQ(err.find('\n'), std::string::npos);
    EXPECT_NE(errorOf([] { loadOsm("/nonexistent/x.osm", {}); }).find("cannot open"), std::string::npos);
}

TEST(Osm, UnreadableTagsFallBack) {
    OsmWriter w;
    const int64_t a = w.way({{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                            {{"building", "yes"}, {"height", "tall"}, {"building:levels", "2"}});
    const int64_t b = w.way({{20, 0}, {30, 0}, {30, 10}, {20, 10}}, {{"building", "yes"}, {"height", "12,5"}});
    const int64_t c = w.way({{40, 0}, {50, 0}, {50, 10}, {40, 10}}, {{"building", "yes"}, {"height", "10'6&quot;"}});
    const LoadedModel m = loadOsm(writeTemp("tags.osm", w.xml()), {});
    EXPECT_NEAR(objectBox(m, objectIndex(m, wayName(a))).hi.z, 6.0f, 1e-4f);  // from the levels
    EXPECT_NEAR(objectBox(m, objectIndex(m, wayName(b))).hi.z, 12.5f, 1e-4f);
    EXPECT_NEAR(objectBox(m, objectIndex(m, wayName(c))).hi.z, 10.5f * 0.3048f, 1e-3f);
    bool warned = false;
    for (const auto& x : m.warnings) warned = warned || x.find("1 unreadable height or level tags ignored") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(Osm, GableRidgeAcrossTheLongSide) {
    OsmWriter w;
    const int64_t along = w.way({{0, 0}, {20, 0}, {20, 10}, {0, 10}},
                                {{"building", "yes"}, {"building:levels", "2"}, {"roof:shape", "gabled"}, {"roof:height", "5"}});
    const int64_t across = w.way({{40, 0}, {60, 0}, {60, 10}, {40, 10}},
                                 {{"building", "yes"}, {"building:levels", "2"}, {"roof:shape", "gabled"},
                                  {"roof:height", "5"}, {"roof:orientation", "across"}});
    const LoadedModel m = loadOsm(writeTemp("across.osm", w.xml()), {});
    ASSERT_EQ(m.mesh.buildings.size(), 2u);
    auto ridge = [&](int64_t id) {
        const auto& r = m.mesh.buildings[objectIndex(m, wayName(id))];
        for (uint32_t k = r.firstEdge; k < r.firstEdge + r.edgeCount; ++k)
            if (m.mesh.edges[k].cls == EdgeClass::Ridge) return m.mesh.edges[k];
        ADD_FAILURE() << "no ridge";
        return vedute::city::MeshEdge{};
    };
    const auto a = ridge(along), c = ridge(across);
    EXPECT_NEAR(std::abs(a.p1.x - a.p0.x), 20.0f, 0.02f);  // along x
    EXPECT_NEAR(std::abs(c.p1.y - c.p0.y), 10.0f, 0.02f);  // along y
    EXPECT_NEAR(std::abs(c.p1.x - c.p0.x), 0.0f, 0.02f);
    // Walls 6 m (2 levels) and a 5 m rise either way.
    EXPECT_NEAR(a.p0.z, 11.0f, 1e-3f);
    EXPECT_NEAR(c.p0.z, 11.0f, 1e-3f);
    for (size_t o = 0; o < 2; ++o) EXPECT_TRUE(watertight(m, o));
}

TEST(Osm, AnEmptyFileSaysSo) {
    for (const char* text : {"", "  \n"}) {
        const std::string empty = writeTemp("empty.osm", text);
        const std::string e = errorOf([&] { loadOsm(empty, {}); });
        EXPECT_NE(e.find("empty.osm: empty file"), std::string::npos) << e;
    }
}

TEST(Osm, AFolderGivenAsAModelIsNamedAsOne) {
    const std::string dir = std::filesystem::path(writeTemp("x.osm", "")).parent_path().string();
    const std::string e = errorOf([&] { vedute::models::loadModel(dir); });
    EXPECT_NE(e.find(dir + ": is a directory"), std::string::npos) << e;
}
