// The OSM loader's limits: nesting depth found by one scan before pugixml
// parses (xml_checks), the file size, and the ring corners all buildings
// together may ask for; each a one-line error naming the file, found before
// the work it bounds is done.
#include "core/error.hpp"
#include "core/xml_checks.hpp"
#include "models/model.hpp"
#include "models/osm_document.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;
using vedute::models::loadOsm;
using vedute::test::errorOf;
using vedute::xml_checks::findXmlDepthExcess;

namespace {

constexpr size_t kNone = std::string::npos;

std::string writeTemp(const std::string& name, const std::string& text) {
    return vedute::test::writeTestFile("vedute_osm_limits_", name, text);
}

std::string repeat(const std::string& s, size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (size_t i = 0; i < n; ++i) out += s;
    return out;
}

// n nodes on a circle of about 60 m around (10, 48) and one closed way
// (id 1) through them.
std::string circleAndWay(int n) {
    std::string xml;
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * i / n;
        xml += "<node id=\"" + std::to_string(i + 1) + "\" lat=\"" + std::to_string(48.0 + 0.0005 * std::sin(a)) +
               "\" lon=\"" + std::to_string(10.0 + 0.0008 * std::cos(a)) + "\"/>\n";
    }
    xml += "<way id=\"1\">";
    for (int i = 0; i <= n; ++i) xml += "<nd ref=\"" + std::to_string(i % n + 1) + "\"/>";
    return xml + "</way>\n";
}

std::string buildingRelation(int id, const std::string& members) {
    return "<relation id=\"" + std::to_string(id) + "\">" + members +
           "<tag k=\"building\" v=\"yes\"/><tag k=\"type\" v=\"multipolygon\"/></relation>\n";
}

}  // namespace

TEST(XmlDepth, FindsTheFirstElementTooDeep) {
    const std::string deep = repeat("<a>", 65) + repeat("</a>", 65);
    EXPECT_EQ(findXmlDepthExcess(deep, 64), 64u * 3u);
    EXPECT_EQ(findXmlDepthExcess(deep, 65), kNone);
    EXPECT_EQ(findXmlDepthExcess("<osm><way><nd ref='1'/></way></osm>", 3), kNone);
    EXPECT_EQ(findXmlDepthExcess("<osm><way><nd ref='1'/></way></osm>", 2), 10u);
}

TEST(XmlDepth, EmptyElementsAndEndTagsCloseTheirLevel) {
    EXPECT_EQ(findXmlDepthExcess("<osm>" + repeat("<nd ref=\"1\"/>", 1000) + repeat("<a></a>", 1000) + "</osm>", 2),
              kNone);
    EXPECT_EQ(findXmlDepthExcess("<osm>" + repeat("<a>", 3), 4), kNone);  // unterminated: pugixml's to report
    EXPECT_EQ(findXmlDepthExcess(repeat("</a>", 10) + "<a><b>", 1), 43u);  // stray end tags count nothing
}

TEST(XmlDepth, SkipsWhatIsNotAnElement) {
    // Comments, CDATA, processing instructions, a DOCTYPE with an internal
    // subset, and quoted attribute values may all hold '<' and '>'.
    const std::string text =
        "<?xml version='1.0'?><?pi <a><a> ?>"
        "<!DOCTYPE osm [<!ELEMENT osm ANY><!ATTLIST osm a CDATA \"<x><y>\">]>"
        "<osm><!-- <a><a><a> --><![CDATA[<a><a><a>]]>"
        "<tag k=\"a>b\" v='/>'/><tag k=\"<\" v=\"></>\"></tag></osm>";
    EXPECT_EQ(findXmlDepthExcess(text, 2), kNone);
    EXPECT_NE(findXmlDepthExcess(text, 1), kNone);
    EXPECT_EQ(text.substr(findXmlDepthExcess(text, 1), 5), "<tag ");
}

TEST(XmlDepth, MessageNamesTheFileTheLimitAndWhere) {
    const std::string e =
        errorOf([] { vedute::xml_checks::checkXmlDepth("<osm>\n  <a><b><c/></b></a>\n</osm>", "f.osm", 2); });
    EXPECT_EQ(e, "f.osm: XML nested deeper than 2 levels (line 2, column 6)");
}

// 200,000 nested elements (1.4 MB) fail at once with the reason, before
// pugixml builds a tree of them.
TEST(OsmLimits, DeepNestingFailsFastWithAMessage) {
    const std::string path =
        writeTemp("deep.osm", "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">" + repeat("<a>", 200000) +
                                  repeat("</a>", 200000) + "</osm>\n");
    int code = 0;
    std::string e;
    try {
        loadOsm(path, {});
    } catch (const vedute::Error& err) {
        e = err.what();
        code = err.exitCode();
    }
    EXPECT_EQ(e.rfind(path + ": XML nested deeper than 64 levels (line 2, column ", 0), 0u) << e;
    EXPECT_EQ(code, vedute::kExitUsage);
}

TEST(OsmLimits, FilesOverTheSizeLimitAreRefusedBeforeReading) {
    namespace osm = vedute::models::osm;
    const std::string path = writeTemp("big.osm", "<osm>" + std::string(200, ' ') + "</osm>");
    EXPECT_EQ(osm::readText(path, 1000).size(), 211u);
    std::string e = errorOf([&] { osm::readText(path, 100); });
    EXPECT_EQ(e.rfind(path + ": file too large for an OSM extract (211 bytes; at most 100", 0), 0u) << e;
    // No size to check first (a device): refused once more than the limit is read.
    if (fs::exists("/dev/zero")) {
        e = errorOf([] { osm::readText("/dev/zero", 1 << 20); });
        EXPECT_EQ(e.rfind("/dev/zero: file too large for an OSM extract (more than 1048576 bytes", 0), 0u) << e;
    }
    const std::string dir = fs::path(path).parent_path().string();
    e = errorOf([&] { loadOsm(dir, {}); });
    EXPECT_EQ(e, dir + ": is a directory, not an OSM file");
    EXPECT_EQ(osm::kMaxFileBytes, uint64_t(1) << 30);
}

// One closed 2000-corner way listed by 60 building relations asks for
// 120,060 corners from a file of about 170 KB (budget: the 100,000 floor):
// refused before any is triangulated.
// Two relations sharing it load.
TEST(OsmLimits, RingCornersOfAllBuildingsAreBounded) {
    const std::string way = circleAndWay(2000);
    const std::string member = "<member type=\"way\" ref=\"1\" role=\"outer\"/>";
    std::string many, two;
    for (int r = 0; r < 60; ++r) many += buildingRelation(r + 1, member);
    for (int r = 0; r < 2; ++r) two += buildingRelation(r + 1, member);
    const std::string path = writeTemp("shared.osm", "<osm version=\"0.6\">\n" + way + many + "</osm>\n");
    const std::string e = errorOf([&] { loadOsm(path, {}); });
    EXPECT_EQ(e.rfind(path + ": building outlines with more than 100000 corners in all, too many for a file of ", 0), 0u)
        << e;
    const auto m = loadOsm(writeTemp("two.osm", "<osm version=\"0.6\">\n" + way + two + "</osm>\n"), {});
    EXPECT_EQ(m.mesh.buildings.size(), 2u);
}

// A ring split into 5000 two-node member ways, listed in shuffled order and
// directions, is joined into one building (the ways found through an index
// of their end nodes, not by scanning all of them at every step): the same
// building as the ring given as one way.
TEST(OsmLimits, ManyMemberWaysJoinIntoOneRing) {
    const int n = 5000;
    std::string xml = "<osm version=\"0.6\">\n" + circleAndWay(n);  // way 1 is not a building: its nodes are used
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[size_t(i)] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    std::string members;
    for (int i : order) {
        const int a = i + 1, b = (i + 1) % n + 1;
        const bool reversed = i % 3 == 0;
        xml += "<way id=\"" + std::to_string(100 + i) + "\"><nd ref=\"" + std::to_string(reversed ? b : a) +
               "\"/><nd ref=\"" + std::to_string(reversed ? a : b) + "\"/></way>\n";
        members += "<member type=\"way\" ref=\"" + std::to_string(100 + i) + "\" role=\"outer\"/>";
    }
    xml += buildingRelation(1, members) + "</osm>\n";
    const auto m = loadOsm(writeTemp("members.osm", xml), {});
    ASSERT_EQ(m.mesh.buildings.size(), 1u);
    EXPECT_EQ(m.objectNames[0], "relation/1");
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    std::string single = "<osm version=\"0.6\">\n" + circleAndWay(n) + "</osm>\n";
    single.replace(single.find("</way>"), 6, "<tag k=\"building\" v=\"yes\"/></way>");
    const auto one = loadOsm(writeTemp("one.osm", single), {});
    ASSERT_EQ(one.mesh.buildings.size(), 1u);
    EXPECT_EQ(m.mesh.buildings[0].indexCount, one.mesh.buildings[0].indexCount);
    EXPECT_EQ(m.mesh.vertices.size(), one.mesh.vertices.size());
    EXPECT_EQ(m.mesh.boundsMin, one.mesh.boundsMin);
    EXPECT_EQ(m.mesh.boundsMax, one.mesh.boundsMax);
}
