// What the loaders keep of each object (LoadedModel::attributes): the
// store itself, CityJSON attributes and OSM tags, checked against the files
// read here independently (nlohmann-json, pugixml), and malformed values.
// glTF: test_gltf_properties.cpp.
#include "models/model.hpp"
#include "models/object_attributes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using vedute::models::LoadedModel;
using vedute::models::ObjectAttributes;
using Json = nlohmann::ordered_json;

namespace {

#define REQUIRE_DATA(rel) VEDUTE_REQUIRE_DATA(rel)

std::string writeTemp(const std::string& name, const std::string& text) {
    return vedute::test::writeTestFile("vedute_attrs_", name, text);
}

using Entries = std::vector<std::pair<std::string, std::string>>;

Entries entriesOf(const ObjectAttributes& a, size_t object) {
    Entries out;
    for (const auto& e : a.of(object)) out.emplace_back(std::string(e.key), std::string(e.value));
    return out;
}

// A stored value against the file's: strings as they are, anything else
// parsed back (so the test does not depend on how the loader prints JSON).
void expectSameValue(const std::string& stored, const Json& file, const std::string& what) {
    if (file.is_string()) {
        EXPECT_EQ(stored, file.get<std::string>()) << what;
        return;
    }
    Json back;
    ASSERT_NO_THROW(back = Json::parse(stored)) << what << ": " << stored;
    EXPECT_EQ(back, file) << what;
}

std::string joined(const Json& ids) {
    std::string s;
    for (const Json& id : ids) s += (s.empty() ? "" : ", ") + id.get<std::string>();
    return s;
}

// Every object's entries against its CityObject in `objects`: type,
// parents, children, then each attribute in the file's order.
void expectCityObjects(const LoadedModel& m, const Json& objects) {
    ASSERT_EQ(m.attributes.objects(), m.mesh.buildings.size());
    size_t withAttributes = 0;
    for (size_t o = 0; o < m.objectNames.size(); ++o) {
        const std::string& id = m.objectNames[o];
        ASSERT_TRUE(objects.contains(id)) << id;
        const Json& obj = objects[id];
        const Entries got = entriesOf(m.attributes, o);
        size_t k = 0;
        auto next = [&](const std::string& key) -> const std::string& {
            static const std::string none = "(missing)";
            if (k >= got.size()) return none;
            EXPECT_EQ(got[k].first, key) << id;
            return got[k++].second;
        };
        EXPECT_EQ(next("type"), obj["type"].get<std::string>()) << id;
        for (const char* key : {"parents", "children"}) {
            if (obj.contains(key)) {
                EXPECT_EQ(next(key), joined(obj[key])) << id;
            }
        }
        if (obj.contains("attributes")) {
            ++withAttributes;
            for (auto it = obj["attributes"].begin(); it != obj["attributes"].end(); ++it)
                expectSameValue(next(it.key()), it.value(), id + " " + it.key());
        }
        EXPECT_EQ(k, got.size()) << id << ": no other entries";
    }
    EXPECT_GT(withAttributes, 0u);
}

const char* kTriangle = R"("geometry":[{"type":"MultiSurface","lod":"1","boundaries":[[[0,1,2]]]}])";

std::string cityJsonDoc(const std::string& objects) {
    return R"({"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},"CityObjects":)" +
           objects + R"(,"vertices":[[0,0,0],[10,0,0],[0,10,0]]})";
}

}  // namespace

TEST(ObjectAttributes, KeepsEntriesPerObjectWithKeysInterned) {
    ObjectAttributes a;
    a.beginObject();
    a.add("height", "12.5");
    a.add("roof", "gabled");
    a.beginObject();  // an object without entries
    a.beginObject();
    a.add("roof", "flat");
    a.add("name", "");
    ASSERT_EQ(a.objects(), 3u);
    EXPECT_EQ(entriesOf(a, 0), (Entries{{"height", "12.5"}, {"roof", "gabled"}}));
    EXPECT_TRUE(a.of(1).empty());
    EXPECT_EQ(entriesOf(a, 2), (Entries{{"roof", "flat"}, {"name", ""}}));
    EXPECT_TRUE(a.of(3).empty()) << "past the objects";
    EXPECT_EQ(a.find(2, "roof"), "flat");
    EXPECT_EQ(a.find(0, "name"), "");
    // "roof" and "flat" are stored once: a thousand more objects with the
    // same entry cost 8 bytes an entry and 8 an object, not the text again.
    a.shrink();
    const size_t before = a.bytes();
    ObjectAttributes b = a;
    for (int i = 0; i < 1000; ++i) {
        b.beginObject();
        b.add("roof", "flat");
    }
    b.shrink();
    EXPECT_LE(b.bytes() - before, 1000u * (8 + 8) + 64);
}

TEST(ObjectAttributes, CutsOverlongValuesOnACharacterBoundary) {
    ObjectAttributes a;
    std::string v = "a";
    while (v.size() < ObjectAttributes::kMaxValueBytes + 100) v += "\xc3\xa9";  // e acute, 2 bytes
    a.add("long", v);
    const std::string got(a.find(0, "long"));
    ASSERT_LE(got.size(), ObjectAttributes::kMaxValueBytes + 3);
    EXPECT_EQ(got.substr(got.size() - 3), "...");
    EXPECT_EQ(got.substr(0, got.size() - 3), v.substr(0, got.size() - 3));
    EXPECT_EQ((got.size() - 3 - 1) % 2, 0u) << "not inside a 2-byte character";
}

// 3D BAG / cjio's Delft: every object's type, parents, children and
// attributes as the file has them.
TEST(CityJsonAttributes, DelftObjectsKeepWhatTheFileSays) {
    REQUIRE_DATA("cityjson-cjio-testdata/delft.json");
    const LoadedModel m = vedute::models::loadModel(file);
    std::ifstream in(file);
    const Json doc = Json::parse(in);
    expectCityObjects(m, doc["CityObjects"]);
    std::cout << "delft.json: " << m.attributes.objects() << " objects, attributes " << m.attributes.bytes()
              << " bytes (" << m.attributes.bytes() / std::max<size_t>(1, m.attributes.objects())
              << " a object), file " << fs::file_size(file) << " bytes\n";
}

// A CityJSONSeq: the features' objects, BuildingParts with their parents.
TEST(CityJsonAttributes, SequenceFeaturesKeepParentsAndAttributes) {
    REQUIRE_DATA("cityjson-3dbag-samples/cjseq/3dbag_b2.city.jsonl");
    const LoadedModel m = vedute::models::loadModel(file);
    std::ifstream in(file);
    Json all = Json::object();
    std::string line;
    while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const Json v = Json::parse(line);
        if (v.contains("CityObjects"))
            for (auto it = v["CityObjects"].begin(); it != v["CityObjects"].end(); ++it) all[it.key()] = it.value();
    }
    expectCityObjects(m, all);
    bool parent = false;
    for (size_t o = 0; o < m.attributes.objects(); ++o) parent = parent || !m.attributes.find(o, "parents").empty();
    EXPECT_TRUE(parent) << "the BuildingParts name their Building";
}

// Nested values as compact JSON text; malformed attributes, parents and
// children are skipped with a warning, the model loads.
TEST(CityJsonAttributes, NestedValuesAsJsonMalformedOnesSkipped) {
    const std::string objects = R"({"a":{"type":"Building","attributes":{"h":12.5,"name":"Huis \"Ter Weg\"",)"
                                R"("tags":["x",{"y":[1,2]}],"none":null,"ok":true},)" +
                                std::string(kTriangle) + R"(},"b":{"type":"Building","attributes":5,"parents":[1,2],)" +
                                kTriangle + R"(},"c":{"type":"Building","children":"d",)" + kTriangle + "}}";
    const std::string text = cityJsonDoc(objects);
    const LoadedModel m = vedute::models::loadModel(writeTemp("attrs.json", text));
    ASSERT_EQ(m.objectNames, (std::vector<std::string>{"a", "b", "c"}));
    const Json doc = Json::parse(text);
    const Json& a = doc["CityObjects"]["a"]["attributes"];
    const Entries ea = entriesOf(m.attributes, 0);
    ASSERT_EQ(ea.size(), 1 + a.size());
    EXPECT_EQ(ea[0], (std::pair<std::string, std::string>{"type", "Building"}));
    size_t k = 1;
    for (auto it = a.begin(); it != a.end(); ++it, ++k) {
        EXPECT_EQ(ea[k].first, it.key());
        expectSameValue(ea[k].second, it.value(), it.key());
    }
    EXPECT_EQ(m.attributes.find(0, "tags"), R"(["x",{"y":[1,2]}])") << "compact";
    EXPECT_EQ(entriesOf(m.attributes, 1), (Entries{{"type", "Building"}}));
    EXPECT_EQ(entriesOf(m.attributes, 2), (Entries{{"type", "Building"}}));
    bool warned = false;
    for (const auto& w : m.warnings) warned = warned || w.rfind("3 malformed CityObject attributes", 0) == 0;
    EXPECT_TRUE(warned) << (m.warnings.empty() ? "no warnings" : m.warnings.back());
}

namespace {

// The tags of every way and relation of an OSM file, read with pugixml.
std::map<std::string, std::map<std::string, std::string>> osmTags(const std::string& file) {
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_file(file.c_str()));
    std::map<std::string, std::map<std::string, std::string>> out;
    for (const pugi::xml_node& e : doc.child("osm").children()) {
        const std::string kind = e.name();
        if (kind != "way" && kind != "relation") continue;
        auto& tags = out[kind + "/" + e.attribute("id").as_string()];
        for (const pugi::xml_node& t : e.children("tag")) tags[t.attribute("k").as_string()] = t.attribute("v").as_string();
    }
    return out;
}

void expectOsmTags(const std::string& file) {
    const LoadedModel m = vedute::models::loadModel(file);
    const auto tags = osmTags(file);
    ASSERT_EQ(m.attributes.objects(), m.mesh.buildings.size());
    size_t entries = 0;
    for (size_t o = 0; o < m.objectNames.size(); ++o) {
        ASSERT_TRUE(tags.count(m.objectNames[o])) << m.objectNames[o];
        std::map<std::string, std::string> got;
        for (const auto& e : m.attributes.of(o)) got[std::string(e.key)] = std::string(e.value);
        EXPECT_EQ(got, tags.at(m.objectNames[o])) << m.objectNames[o];
        EXPECT_EQ(m.attributes.of(o).size(), got.size()) << "each tag once";
        entries += got.size();
    }
    EXPECT_GT(entries, m.objectNames.size()) << "buildings have tags besides building=*";
    std::cout << fs::path(file).filename().string() << ": " << m.attributes.objects() << " objects, " << entries
              << " tags, attributes " << m.attributes.bytes() << " bytes ("
              << m.attributes.bytes() / std::max<size_t>(1, m.attributes.objects()) << " a object), file "
              << fs::file_size(file) << " bytes\n";
}

}  // namespace

TEST(OsmAttributes, EveryBuildingKeepsItsTags) {
    REQUIRE_DATA("osm-buildings/hamburg_hagenbeck.osm");
    expectOsmTags(file);
    expectOsmTags(vedute::test::testDataFile("osm-buildings/singapore_sample-buildings.osm"));
}

// Odd tag text (entities, non-ASCII, empty values, a long value) is kept as it is.
TEST(OsmAttributes, OddTagValuesKeptAsText) {
    const std::string longValue(5000, 'x');
    const std::string text = R"(<?xml version="1.0"?><osm version="0.6">)"
                             R"(<node id="1" lat="53.0" lon="10.0"/><node id="2" lat="53.0" lon="10.0002"/>)"
                             R"(<node id="3" lat="53.0002" lon="10.0002"/><node id="4" lat="53.0002" lon="10.0"/>)"
                             R"(<way id="7"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>)"
                             R"(<tag k="building" v="yes"/><tag k="name" v="K&amp;K &#8364; &lt;Haus&gt;"/>)"
                             R"(<tag k="note" v=""/><tag k="height" v="many"/><tag k="long" v=")" +
                             longValue + R"("/></way></osm>)";
    const LoadedModel m = vedute::models::loadModel(writeTemp("odd.osm", text));
    ASSERT_EQ(m.attributes.objects(), 1u);
    EXPECT_EQ(m.attributes.find(0, "name"), "K&K \xe2\x82\xac <Haus>");
    EXPECT_EQ(m.attributes.find(0, "height"), "many") << "unreadable as a height, kept as text";
    EXPECT_EQ(m.attributes.of(0).size(), 5u);
    EXPECT_EQ(m.attributes.find(0, "long"), longValue.substr(0, ObjectAttributes::kMaxValueBytes) + "...");
}
